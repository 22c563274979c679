#pragma once
// What `freefloat campaign planar` writes (docs/campaign.md): per-set tables laid out like
// Tables 4.1 and 4.2 (CSV and Markdown), a summary beside the thesis's numbers, summary.json,
// and figures like Figures 4.1-4.6, drawn by gnuplot from data files kept beside them.
#include <filesystem>
#include <string>
#include <vector>

#include "freefloat/experiment/planar_campaign.hpp"

namespace freefloat {

/// What gnuplot draws each figure as: SVG (for a screen), PDF (for a paper; gnuplot's pdfcairo), or both.
enum class FigureFormat { Svg, Pdf, Both };

/// "svg", "pdf" or "both"; std::invalid_argument naming what was given otherwise.
FigureFormat parseFigureFormat(const std::string& text);

/// The file extensions (gnuplot's `figure_format`) that `format` draws, in order.
std::vector<std::string> figureFormats(FigureFormat format);

struct ReportOptions {
  bool figures = true;              ///< run gnuplot (the data and scripts are written anyway)
  std::string gnuplot = "gnuplot";  ///< the program
  FigureFormat format = FigureFormat::Svg;
};

/// Writes everything into DIR.partial, then replaces DIR with it, so that DIR holds a whole
/// report or the previous one. Throws std::runtime_error naming the file that failed.
void writePlanarReport(const PlanarCampaign& campaign, const CampaignOutcome& outcome,
                       const std::filesystem::path& dir, const ReportOptions& options = {});

/// The thesis's averages (AVG rows of its Tables 4.1, 4.2) of HIL-ASR-MT and FF-ASR, in kMetricKeys order.
extern const std::array<double, 6> kThesisHilMtMean, kThesisFfMean;

/// Whether `program` runs (`program --version` exits 0).
bool programAvailable(const std::string& program);

/// Runs `program -e "figure_format='FORMAT'" script` in `dir`; true when it exits 0.
bool runGnuplot(const std::string& program, const std::string& script, const std::filesystem::path& dir,
                const std::string& format = "svg");

/// Runs every gnuplot script (*.gp) in `dir`, there, once per format of `options`; throws
/// std::runtime_error naming the one that failed.
void runFigureScripts(const std::filesystem::path& dir, const ReportOptions& options);

}  // namespace freefloat
