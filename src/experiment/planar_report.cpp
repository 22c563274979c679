#include "freefloat/experiment/planar_report.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "figure_script.hpp"
#include "freefloat/experiment/envelope.hpp"
#include "limit_warnings.hpp"
#include "text_file.hpp"

extern char** environ;

namespace freefloat {

const std::array<double, 6> kThesisHilMtMean{1.68e-2, 1.10e-2, 9.16e-3, 4.92e-3, 6.60e-2, 1.05e+0};
const std::array<double, 6> kThesisFfMean{7.97e-4, 2.44e-3, 2.28e-3, 4.53e-4, 2.43e-3, 2.40e-3};

using experiment_detail::scientific;

namespace {

// A set by its own number: a campaign run with --only keeps the numbers of the sets file.
std::size_t setIndex(const PlanarCampaign& c, int number) {
  for (std::size_t i = 0; i < c.sets.size(); ++i)
    if (c.sets[i].number == number) return i;
  throw std::runtime_error("report: the campaign has no set " + std::to_string(number));
}

namespace fs = std::filesystem;
using experiment_detail::replaceDirectory;
using experiment_detail::SetWarnings;
using experiment_detail::TextFile;

constexpr auto kCompared = kComparedRuns;
constexpr std::size_t kHilAt = comparedIndex(PlanarRun::HilAt), kHilMt = comparedIndex(PlanarRun::HilMt),
                      kHilMt2 = comparedIndex(PlanarRun::HilMt2), kFf = comparedIndex(PlanarRun::Ff),
                      kFfCom = comparedIndex(PlanarRun::FfCom), kFf2 = comparedIndex(PlanarRun::Ff2);
constexpr std::array<const char*, 7> kQualityTitles{
    "Δr/AT's", "Δψ/AT's", "Δθ/AT's", "net energy (J)", "|energy| (J)", "added mass (kg)", "added mass/m"};
constexpr std::array<const char*, 6> kMetricTitles{"Δp_x (kg m/s)", "Δp_y (kg m/s)", "Δh_z (kg m²/s)",
                                                   "Δr (m)",        "Δψ (rad)",      "Δθ (rad)"};

struct Stats {
  std::array<double, 6> mean{}, stddev{};
};

Stats stats(const CampaignOutcome& o, std::size_t scenario) {
  Stats s;
  const auto n = static_cast<double>(o.sets.size());
  for (const SetOutcome& set : o.sets) {
    const auto v = values(set.metrics[scenario]);
    for (std::size_t k = 0; k < 6; ++k) s.mean[k] += v[k] / n;
  }
  for (const SetOutcome& set : o.sets) {
    const auto v = values(set.metrics[scenario]);
    for (std::size_t k = 0; k < 6; ++k) s.stddev[k] += (v[k] - s.mean[k]) * (v[k] - s.mean[k]);
  }
  // The sample standard deviation over the sets, as the thesis's table gives it.
  for (double& x : s.stddev) x = o.sets.size() > 1 ? std::sqrt(x / (n - 1.0)) : 0.0;
  return s;
}

// The mean and sample standard deviation of one quality metric over the sets that define it.
struct QualityStats {
  double mean = 0.0, stddev = 0.0;
  int sets = 0;  ///< how many sets the metric is defined on (0: no mean)
};

std::array<QualityStats, 7> qualityStats(const CampaignOutcome& o, std::size_t scenario) {
  std::array<QualityStats, 7> s;
  for (std::size_t k = 0; k < s.size(); ++k) {
    std::vector<double> v;
    for (const SetOutcome& set : o.sets)
      if (const auto x = values(set.quality[scenario])[k]) v.push_back(*x);
    s[k].sets = static_cast<int>(v.size());
    if (v.empty()) continue;
    for (double x : v) s[k].mean += x / static_cast<double>(v.size());
    for (double x : v) s[k].stddev += (x - s[k].mean) * (x - s[k].mean);
    s[k].stddev = v.size() > 1 ? std::sqrt(s[k].stddev / static_cast<double>(v.size() - 1)) : 0.0;
  }
  return s;
}

std::string num(double x) {
  std::ostringstream out;
  out << std::setprecision(9) << x + 0.0;
  return out.str();
}

double reduction(double against, double value) {
  return against > 0.0 ? 100.0 * (1.0 - value / against) : 0.0;
}

void writeTables(const PlanarCampaign& c, const CampaignOutcome& o, const fs::path& dir) {
  {
    TextFile csv(dir / "sets.csv");
    csv << "set,name,group,scenario" << experiment_detail::unitColumns(kMetricKeys, kMetricUnits)
        << experiment_detail::unitColumns(kQualityKeys, kQualityUnits) << "\n";
    for (std::size_t i = 0; i < o.sets.size(); ++i)
      for (std::size_t s = 0; s < kCompared.size(); ++s) {
        const ExcitationSet& set = c.sets[i];
        csv << set.number << "," << set.name << "," << set.group << "," << runKey(kCompared[s]);
        for (double v : values(o.sets[i].metrics[s])) csv << "," << num(v);
        for (const auto& v : values(o.sets[i].quality[s]))
          csv << "," << (v ? num(*v) : "");  // empty: undefined
        csv << "\n";
      }
    csv.close();
  }
  // Table 4.1 (HIL) and Table 4.2 (FF): one row per set, each scenario's six errors.
  const auto table = [&](const std::string& name, const std::string& title, std::size_t a, std::size_t b) {
    TextFile md(dir / (name + ".md"));
    md << "# " << title << "\n\nRMS errors against AT, " << c.duration << " s per run.\n\n| set | name |";
    for (std::size_t s : {a, b})
      for (const char* t : kMetricTitles) md << " " << runKey(kCompared[s]) << " " << t << " |";
    md << "\n|---|---|";
    for (int k = 0; k < 12; ++k) md << "---|";
    md << "\n";
    for (std::size_t i = 0; i < o.sets.size(); ++i) {
      md << "| " << c.sets[i].number << " | " << c.sets[i].name << " |";
      for (std::size_t s : {a, b})
        for (double v : values(o.sets[i].metrics[s])) md << " " << scientific(v, 2) << " |";
      md << "\n";
    }
    md.close();
  };
  table("table_hil", "HIL simulated-trajectory tracking (Table 4.1)", kHilAt, kHilMt);
  table("table_hil2", "HIL tracking the uniform (MT) and the non-uniform (MT2) model error", kHilMt, kHilMt2);
  table("table_ff", "Force feedback (Table 4.2)", kFf, kFfCom);
  table("table_ff2", "Force feedback, III.35 against type 2 (ours)", kFf, kFf2);
}

std::vector<SetWarnings> setWarnings(const PlanarCampaign& c, const CampaignOutcome& o) {
  std::vector<SetWarnings> out;
  out.reserve(o.sets.size());
  for (std::size_t i = 0; i < o.sets.size(); ++i)
    out.push_back({c.sets[i].number, c.sets[i].name, &o.sets[i].warnings});
  return out;
}

void writeSummary(const PlanarCampaign& c, const CampaignOutcome& o, const fs::path& dir) {
  std::array<Stats, kCompared.size()> s;
  for (std::size_t k = 0; k < s.size(); ++k) s[k] = stats(o, k);
  nlohmann::ordered_json j;
  j["campaign"] = c.file.string();
  j["sets"] = o.sets.size();
  j["duration_per_run"] = c.duration;
  j["simulated_seconds"] = o.simulated;  // the JSON keys: docs/campaign.md
  j["wall_seconds"] = o.wall;
  for (std::size_t k = 0; k < s.size(); ++k) {
    nlohmann::ordered_json m;
    for (std::size_t q = 0; q < 6; ++q) m[kMetricKeys[q]] = {{"mean", s[k].mean[q]}, {"std", s[k].stddev[q]}};
    // The quality metrics over the sets that define them, and how many those are (no mean if none).
    const auto quality = qualityStats(o, k);
    for (std::size_t q = 0; q < quality.size(); ++q) {
      nlohmann::ordered_json e;
      if (quality[q].sets > 0) e = {{"mean", quality[q].mean}, {"std", quality[q].stddev}};
      e["sets"] = quality[q].sets;
      m[kQualityKeys[q]] = e;
    }
    j[runKey(kCompared[k])] = m;
  }
  nlohmann::ordered_json red, red_at, red_ff2, red_thesis, red_mt2, red_ff2_mt2;
  for (std::size_t q = 0; q < 6; ++q) {
    red[kMetricKeys[q]] = reduction(s[kHilMt].mean[q], s[kFf].mean[q]);
    red_at[kMetricKeys[q]] = reduction(s[kHilMt].mean[q], s[kHilAt].mean[q]);
    red_ff2[kMetricKeys[q]] = reduction(s[kHilMt].mean[q], s[kFf2].mean[q]);
    red_mt2[kMetricKeys[q]] = reduction(s[kHilMt2].mean[q], s[kFf].mean[q]);
    red_ff2_mt2[kMetricKeys[q]] = reduction(s[kHilMt2].mean[q], s[kFf2].mean[q]);
    red_thesis[kMetricKeys[q]] = reduction(kThesisHilMtMean[q], kThesisFfMean[q]);
  }
  j["reduction_pct"] = red;
  j["hil_at_reduction_pct"] = red_at;
  j["ff2_reduction_pct"] = red_ff2;
  j["mt2_reduction_pct"] = red_mt2;  // FF-ASR against HIL-ASR-MT2
  j["ff2_mt2_reduction_pct"] = red_ff2_mt2;
  j["thesis_reduction_pct"] = red_thesis;
  j["warnings"] = experiment_detail::warningsJson(setWarnings(c, o));
  TextFile json(dir / "summary.json");
  json << j.dump(2) << "\n";
  json.close();

  TextFile md(dir / "summary.md");
  md << "# Planar campaign: summary\n\n"
     << o.sets.size() << " sets, " << c.duration << " s per run, " << num(o.simulated) << " simulated s in "
     << std::setprecision(3) << o.wall << " s wall.\n\n";
  md << "Averages and sample standard deviations over the sets of the RMS errors against AT.\n\n| scenario |";
  for (const char* t : kMetricTitles) md << " " << t << " |";
  md << "\n|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < s.size(); ++k) {
    for (const auto& [label, v] : {std::pair{"average", s[k].mean}, std::pair{"std", s[k].stddev}}) {
      md << "| " << runKey(kCompared[k]) << ", " << label << " |";
      for (double x : v) md << " " << scientific(x, 2) << " |";
      md << "\n";
    }
  }
  md << "| thesis HIL-ASR-MT, average |";
  for (double x : kThesisHilMtMean) md << " " << scientific(x, 2) << " |";
  md << "\n| thesis FF-ASR, average |";
  for (double x : kThesisFfMean) md << " " << scientific(x, 2) << " |";
  md << "\n\nReduction of the average against HIL-ASR-MT (%; negative: larger).\n\n| |";
  for (const char* t : kMetricTitles) md << " " << t << " |";
  md << "\n|---|---|---|---|---|---|---|\n";
  const auto row = [&](const char* label, const std::array<double, 6>& base, const std::array<double, 6>& v) {
    md << "| " << label << " |";
    for (std::size_t q = 0; q < 6; ++q)
      md << " " << std::fixed << std::setprecision(2) << reduction(base[q], v[q]) << " |";
    md << "\n";
  };
  row("HIL-ASR-AT", s[kHilMt].mean, s[kHilAt].mean);
  row("HIL-ASR-MT2", s[kHilMt].mean, s[kHilMt2].mean);
  row("FF-ASR", s[kHilMt].mean, s[kFf].mean);
  row("FF-COM-ASR", s[kHilMt].mean, s[kFfCom].mean);
  row("FF2-ASR", s[kHilMt].mean, s[kFf2].mean);
  row("thesis FF-ASR", kThesisHilMtMean, kThesisFfMean);
  md << "\nReduction of the average against HIL-ASR-MT2, the non-uniform model error (%; negative: "
        "larger).\n\n| |";
  for (const char* t : kMetricTitles) md << " " << t << " |";
  md << "\n|---|---|---|---|---|---|---|\n";
  row("HIL-ASR-AT", s[kHilMt2].mean, s[kHilAt].mean);
  row("FF-ASR", s[kHilMt2].mean, s[kFf].mean);
  row("FF-COM-ASR", s[kHilMt2].mean, s[kFfCom].mean);
  row("FF2-ASR", s[kHilMt2].mean, s[kFf2].mean);
  // How good each emulation is (docs/campaign.md, "Emulation quality"): averages over the sets
  // that define each, their number in parentheses.
  md << "\nEmulation quality: errors over AT's own excursion, the interface's energy, the added "
        "mass (average over the sets that define it, their number).\n\n| scenario |";
  for (const char* t : kQualityTitles) md << " " << t << " |";
  md << "\n|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < s.size(); ++k) {
    md << "| " << runKey(kCompared[k]) << " |";
    for (const QualityStats& q : qualityStats(o, k))
      md << " "
         << (q.sets > 0 ? scientific(q.mean, 2) + " (" + std::to_string(q.sets) + ")" : std::string("–"))
         << " |";
    md << "\n";
  }
  experiment_detail::writeWarnings(md, setWarnings(c, o));
  md.close();
}

// Time series of one set every 10 ms: errors against AT (Figures 4.1-4.3), momenta (4.4), per
// run of kPlanarRuns the columns of kSeriesColumns.
constexpr std::array<std::pair<const char*, const char*>, 7> kSeriesColumns{{{"dx", "m"},
                                                                             {"dy", "m"},
                                                                             {"dpsi", "rad"},
                                                                             {"dtheta", "rad"},
                                                                             {"px", "kg m/s"},
                                                                             {"py", "kg m/s"},
                                                                             {"hz", "kg m^2/s"}}};

std::size_t runIndex(PlanarRun run) {
  std::size_t r = 0;
  while (kPlanarRuns[r] != run) ++r;
  return r;
}

// The series' column (0-based, time first) of one run's quantity.
Eigen::Index seriesIndex(PlanarRun run, const char* col) {
  std::size_t c = 0;
  while (std::string_view(kSeriesColumns[c].first) != col) ++c;
  return static_cast<Eigen::Index>(1 + runIndex(run) * kSeriesColumns.size() + c);
}

MatrixX series(const CampaignOutcome& o, const PlanarCampaign& c, int number) {
  const SetOutcome& set = o.sets[setIndex(c, number)];
  const SrTrajectory& at = set.runs[0];
  const auto stride = static_cast<Eigen::Index>(std::max(1L, std::lround(0.01 / c.control_period)));
  const Eigen::Index n = at.pose.rows();
  const auto per_run = static_cast<Eigen::Index>(kSeriesColumns.size());
  MatrixX out((n + stride - 1) / stride, 1 + per_run * static_cast<Eigen::Index>(set.runs.size()));
  for (Eigen::Index k = 0, row = 0; k < n; k += stride, ++row) {
    out(row, 0) = at.t[static_cast<std::size_t>(k)];
    for (std::size_t r = 0; r < set.runs.size(); ++r) {
      const SrTrajectory& run = set.runs[r];
      const Eigen::Index i = std::min(k, run.pose.rows() - 1);
      out.block(row, 1 + static_cast<Eigen::Index>(r) * per_run, 1, per_run)
          << run.pose(i, 0) - at.pose(k, 0),
          run.pose(i, 1) - at.pose(k, 1), run.pose(i, 2) - at.pose(k, 2),
          (run.joints.row(i) - at.joints.row(k)).norm(), run.momentum(i, 0), run.momentum(i, 1),
          run.momentum(i, 2);
    }
  }
  return out;
}

// The figures' data: the series every 10 ms, or its min/max envelope when a figure cannot show
// that many points (a long run).
MatrixX writeSeries(const CampaignOutcome& o, const PlanarCampaign& c, int number, const fs::path& dir) {
  const MatrixX data = minMaxEnvelope(series(o, c, number));
  TextFile f(dir / ("set" + std::to_string(number) + "_series.csv"));
  f << "time[s]";
  for (PlanarRun run : kPlanarRuns)
    for (const auto& [col, unit] : kSeriesColumns) {
      std::string u = unit;
      std::replace(u.begin(), u.end(), ' ', '.');
      f << ",/" << runKey(run) << "/" << col << "[" << u << "]";
    }
  f << "\n";
  for (Eigen::Index k = 0; k < data.rows(); ++k) {
    for (Eigen::Index j = 0; j < data.cols(); ++j) f << (j ? "," : "") << num(data(k, j));
    f << "\n";
  }
  f.close();
  return data;
}

// Relative frequencies over the sets of log10 of each metric, in bins of a quarter decade,
// one file per metric: the bin's centre, then one column per compared scenario. The metrics
// drawn together (the momenta; the trajectory and joints) share their bins, so their panels
// share an x range.
constexpr double kBin = 0.25;
constexpr std::array<std::size_t, 2> kHistogramGroups{0, 3};  // first metric of each figure

std::pair<int, int> histogramBins(const CampaignOutcome& o, std::size_t first) {
  int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
  for (std::size_t q = first; q < first + 3; ++q)
    for (const SetOutcome& set : o.sets)
      for (const PlanarMetrics& m : set.metrics)
        if (const double v = values(m)[q]; v > 0.0) {
          const auto b = static_cast<int>(std::floor(std::log10(v) / kBin));
          lo = std::min(lo, b), hi = std::max(hi, b);
        }
  return {lo, hi};
}

void writeHistograms(const CampaignOutcome& o, const fs::path& dir) {
  const auto n = static_cast<double>(o.sets.size());
  for (std::size_t first : kHistogramGroups) {
    const auto [lo, hi] = histogramBins(o, first);
    for (std::size_t q = first; q < first + 3; ++q) {
      const auto bin = [&](double v) { return static_cast<int>(std::floor(std::log10(v) / kBin)); };
      TextFile f(dir / ("hist_" + std::string(kMetricKeys[q]) + ".csv"));
      // Dimensionless columns ([1]): the bin's centre in decades of the metric's SI unit, and
      // the fraction of the sets in it.
      f << "log10_" << kMetricKeys[q] << "_center[1]";
      for (PlanarRun r : kCompared) f << "," << runKey(r) << "[1]";
      f << "\n";
      for (int b = lo; b <= hi; ++b) {
        f << num((b + 0.5) * kBin);
        for (std::size_t s = 0; s < kCompared.size(); ++s) {
          int count = 0;
          for (const SetOutcome& set : o.sets)
            if (const double v = values(set.metrics[s])[q]; v > 0.0 && bin(v) == b) ++count;
          f << "," << num(count / n);
        }
        f << "\n";
      }
      f.close();
    }
  }
}

using experiment_detail::axisUnit;
using experiment_detail::figureHead;
using experiment_detail::keyAbove;
using experiment_detail::lineStyle;
using experiment_detail::PanelGrid;
using experiment_detail::quoted;
using experiment_detail::RunStyle;
using experiment_detail::yTics;

// One style per run in every planar figure; FF2-ASR, the best, drawn last (on top) and dashed.
RunStyle runStyle(PlanarRun run) {
  switch (run) {
    case PlanarRun::AT:  // the reference, dotted over the runs that lie close to it
      return {"#000000", 1.5, 3};
    case PlanarRun::HilAt:
      return {"#CC79A7", 1.5, 1};
    case PlanarRun::HilMt:
      return {"#D55E00", 1.5, 1};
    case PlanarRun::Ff:
      return {"#0072B2", 1.5, 1};
    case PlanarRun::Ff2:
      return {"#009E73", 2.0, 2};
    default:
      return {"#E69F00", 1.5, 1};
  }
}

// Panels of one quantity each, stacked over a shared time axis, each run's trace of `data` (a
// set's series), scaled to a unit that keeps the axis's tick labels in one format.
void stackedTimePlot(TextFile& gp, const MatrixX& data, const std::string& file,
                     const std::vector<PlanarRun>& runs,
                     const std::vector<std::tuple<const char*, const char*, const char*>>& panels) {
  const PanelGrid grid{.rows = static_cast<int>(panels.size())};
  gp << keyAbove() << "set format y '%g'\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const auto& [col, label, unit] = panels[p];
    double lo = 0.0, hi = 0.0;
    for (PlanarRun r : runs)
      if (data.cols() > seriesIndex(r, col) && data.rows() > 0) {
        lo = std::min(lo, data.col(seriesIndex(r, col)).minCoeff());
        hi = std::max(hi, data.col(seriesIndex(r, col)).maxCoeff());
      }
    const auto axis = axisUnit(std::max(-lo, hi), unit);
    const bool last = p + 1 == panels.size();
    gp << grid.margins(static_cast<int>(p), 0) << yTics(lo * axis.factor, hi * axis.factor) << "set ylabel "
       << quoted(std::string(label) + " (" + axis.unit + ")") << "\n"
       << (last ? "set xlabel 't (s)'\nset format x '%g'\n" : "unset xlabel\nset format x ''\n")
       << (p == 0 ? "" : "unset key\n") << "plot ";
    for (std::size_t k = 0; k < runs.size(); ++k)
      gp << (k ? ", " : "") << "'" << (k ? "" : file) << "' using 1:($" << seriesIndex(runs[k], col) + 1
         << "*" << axis.factor << ") " << lineStyle(runStyle(runs[k])) << " title '" << runKey(runs[k])
         << "'";
    gp << "\n";
  }
  gp << "unset multiplot\n";
}

void writeGnuplot(const PlanarCampaign& c, const CampaignOutcome& o, const std::map<int, MatrixX>& data,
                  const fs::path& dir) {
  const auto seriesOf = [&](int set) {
    const auto it = data.find(set);
    return it == data.end() ? MatrixX() : it->second;
  };
  const std::vector<std::tuple<const char*, const char*, const char*>> error_panels{
      {"dx", "Δx", "m"}, {"dy", "Δy", "m"}, {"dpsi", "Δψ", "rad"}, {"dtheta", "|Δθ|", "rad"}};
  const auto errors = [&](const std::string& name, int set, const std::vector<PlanarRun>& runs,
                          const std::string& title) {
    TextFile gp(dir / (name + ".gp"));
    gp << figureHead(name, 900, 900) << "set multiplot title "
       << quoted(title + ", set " + std::to_string(set) + " (" + c.sets[setIndex(c, set)].name + ")") << "\n";
    stackedTimePlot(gp, seriesOf(set), "set" + std::to_string(set) + "_series.csv", runs, error_panels);
    gp.close();
  };
  errors("fig4_1_hil_errors_low", c.figure_low, {PlanarRun::HilMt, PlanarRun::HilAt},
         "Errors against AT of HIL tracking MT and AT");
  const std::vector<PlanarRun> ff{PlanarRun::HilMt, PlanarRun::Ff, PlanarRun::Ff2};
  errors("fig4_2_ff_errors_low", c.figure_low, ff, "Errors against AT of HIL and force feedback");
  errors("fig4_3_ff_errors_high", c.figure_high, ff, "Errors against AT of HIL and force feedback");
  {
    TextFile gp(dir / "fig4_4_momentum_low.gp");
    gp << figureHead("fig4_4_momentum_low", 900, 700) << "set multiplot title "
       << quoted("SR momentum, set " + std::to_string(c.figure_low) + " (" +
                 c.sets[setIndex(c, c.figure_low)].name + ")")
       << "\n";
    stackedTimePlot(gp, seriesOf(c.figure_low), "set" + std::to_string(c.figure_low) + "_series.csv",
                    {PlanarRun::HilMt, PlanarRun::Ff, PlanarRun::Ff2, PlanarRun::AT},
                    {{"px", "p_x", "kg m/s"}, {"py", "p_y", "kg m/s"}, {"hz", "h_z", "kg m^2/s"}});
    gp.close();
  }
  // Histograms over the sets of log10 of each RMS error (the errors span decades), from the
  // bin files writeHistograms() wrote: one x range and one y range on the three panels.
  const std::vector<PlanarRun> bars{PlanarRun::HilMt, PlanarRun::Ff, PlanarRun::Ff2};
  const auto histogram = [&](const std::string& name, const std::string& title, std::size_t first) {
    const auto [lo, hi] = histogramBins(o, first);
    double tallest = 0.0;
    for (std::size_t q = first; q < first + 3; ++q)
      for (std::size_t s = 0; s < kCompared.size(); ++s)
        if (std::find(bars.begin(), bars.end(), kCompared[s]) != bars.end()) {
          std::map<int, int> counts;
          for (const SetOutcome& set : o.sets)
            if (const double v = values(set.metrics[s])[q]; v > 0.0)
              tallest = std::max(
                  tallest, static_cast<double>(++counts[static_cast<int>(std::floor(std::log10(v) / kBin))]) /
                               static_cast<double>(o.sets.size()));
        }
    TextFile gp(dir / (name + ".gp"));
    const PanelGrid grid{.rows = 3, .vgap = 0.09};
    gp << figureHead(name, 900, 800) << "set multiplot title '" << title << "'\n"
       << keyAbove() << "set style fill solid 0.85 border lc rgb '#333333'\nset boxwidth " << kBin / 4
       << "\nset ylabel 'fraction of the sets'\nset format y '%g'\nset yrange [0:"
       << std::ceil(tallest * 10.0 + 0.5) / 10.0 << "]\n";
    // Ticks at whole decades, labelled as powers of ten; the bins' quarter decades between.
    if (lo <= hi) gp << "set xrange [" << lo * kBin - 0.05 << ":" << (hi + 1) * kBin + 0.05 << "]\n";
    gp << "set xtics 1\nset mxtics 4\nset format x '10^{%.0f}'\n";
    for (std::size_t q = first; q < first + 3; ++q) {
      gp << grid.margins(static_cast<int>(q - first), 0) << "set xlabel "
         << quoted(std::string("RMS ") + kMetricTitles[q] + ", log scale") << "\n"
         << (q == first ? "" : "unset key\n") << "plot ";
      for (std::size_t k = 0; k < bars.size(); ++k) {
        std::size_t column = 0;
        while (kCompared[column] != bars[k]) ++column;
        gp << (k ? ", " : "") << "'" << (k ? "" : "hist_" + std::string(kMetricKeys[q]) + ".csv")
           << "' using ($1 + " << (static_cast<double>(k) - 1.0) * kBin / 4 << "):" << column + 2
           << " with boxes lc rgb '" << runStyle(bars[k]).color << "' title '" << runKey(bars[k]) << "'";
      }
      gp << "\n";
    }
    gp << "unset multiplot\n";
    gp.close();
  };
  histogram("fig4_5_trajectory_histograms", "RMS trajectory and joint errors over the sets", 3);
  histogram("fig4_6_momentum_histograms", "RMS momentum errors over the sets", 0);
}

int spawn(const std::string& program, const std::vector<std::string>& args, const fs::path& cwd, bool quiet) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

bool programAvailable(const std::string& program) { return spawn(program, {"--version"}, {}, true) == 0; }

bool runGnuplot(const std::string& program, const std::string& script, const fs::path& dir,
                const std::string& format) {
  return spawn(program, {"-e", "figure_format='" + format + "'", script}, dir, false) == 0;
}

std::vector<std::string> figureFormats(FigureFormat f) {
  switch (f) {
    case FigureFormat::Pdf:
      return {"pdf"};
    case FigureFormat::Both:
      return {"svg", "pdf"};
    default:
      return {"svg"};
  }
}

FigureFormat parseFigureFormat(const std::string& text) {
  if (text == "svg") return FigureFormat::Svg;
  if (text == "pdf") return FigureFormat::Pdf;
  if (text == "both") return FigureFormat::Both;
  throw std::invalid_argument("expected svg, pdf or both, got '" + text + "'");
}

void runFigureScripts(const fs::path& dir, const ReportOptions& options) {
  std::vector<fs::path> scripts;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".gp") scripts.push_back(entry.path());
  std::sort(scripts.begin(), scripts.end());
  for (const fs::path& script : scripts)
    for (const std::string& format : figureFormats(options.format))
      if (!runGnuplot(options.gnuplot, script.filename().string(), dir, format))
        throw std::runtime_error("report: " + options.gnuplot + " failed on " + script.string() + " (" +
                                 format + ")");
}

void writePlanarReport(const PlanarCampaign& c, const CampaignOutcome& o, const fs::path& dir,
                       const ReportOptions& options) {
  if (o.sets.size() != c.sets.size())
    throw std::runtime_error("report: the outcome does not match the campaign");
  const fs::path partial = dir.string() + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial / "figures");
  writeTables(c, o, partial);
  writeSummary(c, o, partial);
  std::map<int, MatrixX> data;
  for (int number : {c.figure_low, c.figure_high})
    if (!o.sets[setIndex(c, number)].runs.empty() && !data.contains(number))
      data[number] = writeSeries(o, c, number, partial / "figures");
  writeHistograms(o, partial / "figures");
  writeGnuplot(c, o, data, partial / "figures");
  if (options.figures) runFigureScripts(partial / "figures", options);
  replaceDirectory(partial, dir);
}

}  // namespace freefloat
