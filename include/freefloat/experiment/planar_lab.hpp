#pragma once
// The thesis's planar experiment in simulation (Chapter IV's hardware table): one lab scenario
// (noise, bias, quantisation, latency, misalignment) run under several controller variants,
// each reported as RMS interface forces and torque (as the sensor read them), RMS CoM speed,
// and how far the SR's centre of mass drifted. The long-run drift study is the same at 600 s.
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "freefloat/experiment/planar_report.hpp"
#include "freefloat/spatial/fwd.hpp"

namespace freefloat {

struct LabVariant {
  std::string name;
  std::vector<std::string> overrides;  ///< applied to the scenario ("key.path=value")
};

/// experiments/planar_lab.yaml (docs/campaign.md).
struct PlanarLab {
  std::filesystem::path file, scenario;
  double duration = 20.0;  ///< s
  std::vector<LabVariant> variants;
};

PlanarLab loadPlanarLab(const std::filesystem::path& file, std::span<const std::string> overrides = {});

struct LabRun {
  std::string name;
  /// N, N, N m: the sensor's reading less its tare (its mean over the force controller's
  /// tare window, as the controller subtracts it), RMS over the ticks after that window.
  double rms_fx = 0, rms_fy = 0, rms_tz = 0;
  double tare_seconds = 0;                        ///< s: the tare window (0: none, the reading as is)
  double rms_com_speed = 0;                       ///< m/s, the SR's true CoM
  double com_drift_final = 0, com_drift_max = 0;  ///< m from where it started
  double platform_travel_max = 0;                 ///< m, |(x, y)| of the platform
  MatrixX series;  ///< every 10 ms: t, Fx, Fy, τz (measured, tared), CoM x, y, CoM speed
  /// LimitEvent::summary() of every limit the run crossed (the report's WARNING lines).
  std::vector<std::string> warnings;
};

/// Runs every variant (one thread each, up to `jobs`). `progress(done, total)`, in simulated
/// seconds summed over the variants, is called from the workers at every control tick.
std::vector<LabRun> runPlanarLab(const PlanarLab& lab, int jobs,
                                 const std::function<void(double, double)>& progress = {});

/// lab.md, lab.json, lab_series_K.csv and a gnuplot figure (like Figures 4.7-4.10) drawn from
/// lab_figure_K.csv (the series' min/max envelopes), written to DIR.partial and moved to DIR
/// when whole.
void writePlanarLabReport(const PlanarLab& lab, const std::vector<LabRun>& runs,
                          const std::filesystem::path& dir, const ReportOptions& options = {});

}  // namespace freefloat
