#pragma once
// The planar campaign (Chapter IV, Tables 4.1-4.2): for each excitation set, the ASR and the
// MSR free-floating (AT, MT), HIL tracking of each on the testbed carrying the ASR
// (HIL-ASR-AT, HIL-ASR-MT), force feedback (FF-ASR), force feedback with the centre-of-mass
// regulator (FF-COM-ASR), and our type-2 force feedback (FF2-ASR); every run compared with AT
// (IV.1, IV.2).
#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "freefloat/control/computed_torque.hpp"
#include "freefloat/control/force_feedback.hpp"
#include "freefloat/experiment/excitation_sets.hpp"
#include "freefloat/integrate/integrator.hpp"
#include "freefloat/plant/plant.hpp"
#include "freefloat/sim/limit_monitor.hpp"

namespace freefloat {

/// Everything a campaign file (experiments/planar_campaign.yaml, docs/campaign.md) says.
struct PlanarCampaign {
  std::filesystem::path file;
  PlantDescription testbed;             ///< the platform carrying the ASR
  PlantDescription space_robot;         ///< the ASR alone on its planar root
  std::vector<std::string> msr_bodies;  ///< the MSR: these bodies' mass moments scaled
  double msr_scale = 1.1;
  std::filesystem::path sets_file;
  std::vector<ExcitationSet> sets;
  double duration = 10.0;        ///< s per run
  double control_period = 1e-3;  ///< s
  IntegratorOptions integrator;
  std::string base_body = "sr_base";
  std::vector<std::string> sr_joints;          ///< wheel and arm: Δθ's joints
  std::array<std::string, 3> platform_joints;  ///< x, y, ψ axes of the platform
  ComputedTorqueConfig hil;
  ForceFeedbackConfig ff;  ///< FF-ASR; FF-COM-ASR adds `com`
  ComRegulatorConfig com;
  ForceFeedbackConfig ff2;                ///< FF2-ASR: with the double integrals (force_kii, torque_kii)
  double servo_kp = 0.0, servo_kd = 0.0;  ///< the SR's joint servo, V/rad and V s/rad
  int figure_low = 1, figure_high = 1;    ///< the sets whose time series are plotted
};

/// Reads a campaign file and the files it names, applying "key.path=value" overrides first.
/// Throws ConfigError (file, line, key, expected) for anything wrong, the sets file included.
PlanarCampaign loadPlanarCampaign(const std::filesystem::path& file,
                                  std::span<const std::string> overrides = {});

enum class PlanarRun { AT, MT, HilAt, HilMt, Ff, FfCom, Ff2 };
inline constexpr std::array<PlanarRun, 7> kPlanarRuns{PlanarRun::AT,    PlanarRun::MT, PlanarRun::HilAt,
                                                      PlanarRun::HilMt, PlanarRun::Ff, PlanarRun::FfCom,
                                                      PlanarRun::Ff2};
/// The runs compared with AT, in SetOutcome::metrics order.
inline constexpr std::array<PlanarRun, 5> kComparedRuns{PlanarRun::HilAt, PlanarRun::HilMt, PlanarRun::Ff,
                                                        PlanarRun::FfCom, PlanarRun::Ff2};
/// "AT", "MT", "HIL-ASR-AT", "HIL-ASR-MT", "FF-ASR", "FF-COM-ASR", "FF2-ASR".
const char* runKey(PlanarRun run);

/// The SR's trajectory as the metrics see it, one row per control tick.
struct SrTrajectory {
  std::vector<double> t;
  MatrixX pose;                          ///< x, y (m), ψ (rad, unwrapped) of the base frame b
  MatrixX joints;                        ///< the sr_joints' angles
  MatrixX momentum;                      ///< p_x, p_y (kg m/s), h_z about the lab origin (kg m²/s)
  MatrixX wrench;                        ///< the sensor's true F_x, F_y, τ_z (testbed runs; empty otherwise)
  std::vector<LimitEvent> limit_events;  ///< limits the run crossed (it runs on: on_limit warn)
};

/// RMS errors against AT (Tables 4.1-4.2): Δp_x, Δp_y, Δh_z; Δr = √(Δx² + Δy²) of the RMS
/// base-position errors; Δψ; Δθ = √Σ Δθᵢ² of the joints' RMS errors.
struct PlanarMetrics {
  double dpx = 0, dpy = 0, dhz = 0, dr = 0, dpsi = 0, dtheta = 0;
};
inline constexpr std::array<const char*, 6> kMetricKeys{"dpx", "dpy", "dhz", "dr", "dpsi", "dtheta"};
/// Their SI units, as CSV headers write them (`dpx[kg.m/s]`).
inline constexpr std::array<const char*, 6> kMetricUnits{"kg.m/s", "kg.m/s", "kg.m^2/s", "m", "rad", "rad"};
[[nodiscard]] std::array<double, 6> values(const PlanarMetrics& m);
PlanarMetrics compare(const SrTrajectory& run, const SrTrajectory& reference);

/// One run of one set; a HIL run first makes its reference (AT or MT).
SrTrajectory runPlanar(const PlanarCampaign& campaign, const ExcitationSet& set, PlanarRun run);

struct SetOutcome {
  std::array<PlanarMetrics, kComparedRuns.size()> metrics;  ///< in kComparedRuns order
  std::vector<SrTrajectory> runs;  ///< all of kPlanarRuns, for the sets kept for figures
  double simulated = 0.0;          ///< s, all runs of the set
  /// "RUN: " + LimitEvent::summary() of every limit a run of the set crossed: that run is
  /// not a valid emulation there (the report's WARNING lines).
  std::vector<std::string> warnings;
};

struct CampaignOutcome {
  std::vector<SetOutcome> sets;  ///< in file order, whatever the number of jobs
  double wall = 0.0, simulated = 0.0;
};

/// Runs every set on `jobs` threads (each set's runs on one thread, so results do not depend
/// on jobs). `progress(done, total)` is called from the workers, serialised. The trajectories
/// of the sets numbered in `keep` are returned for figures.
CampaignOutcome runPlanarCampaign(const PlanarCampaign& campaign, int jobs, std::span<const int> keep,
                                  const std::function<void(int, int)>& progress = {});

}  // namespace freefloat
