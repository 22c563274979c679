#pragma once
// The planar campaign (Chapter IV, Tables 4.1-4.2): for each excitation set, the ASR and the
// MSR free-floating (AT, MT), HIL tracking of each on the testbed carrying the ASR
// (HIL-ASR-AT, HIL-ASR-MT), force feedback (FF-ASR), force feedback with the centre-of-mass
// regulator (FF-COM-ASR), and our type-2 force feedback (FF2-ASR); every run compared with AT
// (IV.1, IV.2).
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "freefloat/control/computed_torque.hpp"
#include "freefloat/control/force_feedback.hpp"
#include "freefloat/experiment/body_errors.hpp"
#include "freefloat/experiment/excitation_sets.hpp"
#include "freefloat/integrate/integrator.hpp"
#include "freefloat/io/config_tree.hpp"
#include "freefloat/plant/plant.hpp"
#include "freefloat/sensing/wrench_sampler.hpp"
#include "freefloat/sim/limit_monitor.hpp"

namespace freefloat {

/// Everything a campaign file (experiments/planar_campaign.yaml, docs/campaign.md) says.
struct PlanarCampaign {
  std::filesystem::path file;
  PlantDescription testbed;             ///< the platform carrying the ASR
  PlantDescription space_robot;         ///< the ASR alone on its planar root
  std::vector<std::string> msr_bodies;  ///< the MSR: these bodies' mass moments scaled
  double msr_scale = 1.1;
  std::vector<BodyError> msr2;  ///< MT2 and HIL-ASR-MT2's model: per-body mass, CoM and inertia errors
  /// The sensor as the testbed runs' controllers read it (`sensor`, docs/campaign.md); perfect
  /// by default, as in the thesis's simulations.
  WrenchImperfections sensor;
  std::uint64_t sensor_seed = 1;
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
/// The same for a campaign file already read (and overridden): the Monte Carlo campaign's runs.
PlanarCampaign interpretPlanarCampaign(const ConfigNode& root, const std::filesystem::path& file);

enum class PlanarRun { AT, MT, HilAt, HilMt, Ff, FfCom, Ff2, MT2, HilMt2 };
/// Every run of a set, in SetOutcome::runs order (MT2 and HIL-ASR-MT2 last: the figures'
/// series keep their columns).
inline constexpr std::array<PlanarRun, 9> kPlanarRuns{PlanarRun::AT,    PlanarRun::MT,  PlanarRun::HilAt,
                                                      PlanarRun::HilMt, PlanarRun::Ff,  PlanarRun::FfCom,
                                                      PlanarRun::Ff2,   PlanarRun::MT2, PlanarRun::HilMt2};
/// The runs compared with AT, in SetOutcome::metrics order.
inline constexpr std::array<PlanarRun, 6> kComparedRuns{PlanarRun::HilAt, PlanarRun::HilMt, PlanarRun::HilMt2,
                                                        PlanarRun::Ff,    PlanarRun::FfCom, PlanarRun::Ff2};
/// A compared run's place in kComparedRuns.
constexpr std::size_t comparedIndex(PlanarRun run) {
  std::size_t k = 0;
  while (k + 1 < kComparedRuns.size() && kComparedRuns[k] != run) ++k;
  return k;
}
/// "AT", "MT", "HIL-ASR-AT", "HIL-ASR-MT", "FF-ASR", "FF-COM-ASR", "FF2-ASR", "MT2", "HIL-ASR-MT2".
const char* runKey(PlanarRun run);

/// The SR's trajectory as the metrics see it, one row per control tick.
struct SrTrajectory {
  std::vector<double> t;
  MatrixX pose;      ///< x, y (m), ψ (rad, unwrapped) of the base frame b
  MatrixX joints;    ///< the sr_joints' angles
  MatrixX momentum;  ///< p_x, p_y (kg m/s), h_z about the lab origin (kg m²/s)
  /// The sensor's true F_x, F_y, τ_z: the SR's load on it, in frame e (testbed runs; else empty).
  MatrixX wrench;
  double mass = 0.0;                     ///< kg: the SR's (its base's subtree)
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

/// How good an emulation is, beside the errors (docs/campaign.md, "Emulation quality"). Each is
/// empty where it is not defined: a fraction of a motion the reference does not make, the
/// interface of a free run, an added mass where no force but the interface's accelerates the SR.
struct EmulationQuality {
  /// Δr, Δψ, Δθ over the RMS of AT's own excursion from its start (same norms): dimensionless.
  std::optional<double> dr_frac, dpsi_frac, dtheta_frac;
  /// ∫ P dt, ∫ |P| dt of the power the platform gives the SR through the sensor, J.
  std::optional<double> energy_net, energy_abs;
  /// m_a minimising Σ|∫F + m_a Δv|² (F the interface force on the SR, v its CoM velocity: F =
  /// −m_a a integrated), kg, and over the SR's mass. FF runs only.
  std::optional<double> added_mass, added_mass_frac;
};
inline constexpr std::array<const char*, 7> kQualityKeys{
    "dr_frac", "dpsi_frac", "dtheta_frac", "energy_net", "energy_abs", "added_mass", "added_mass_frac"};
inline constexpr std::array<const char*, 7> kQualityUnits{"1", "1", "1", "J", "J", "kg", "1"};
[[nodiscard]] std::array<std::optional<double>, 7> values(const EmulationQuality& q);
/// Below these a reference's excursion (m, rad) or its linear momentum's rate (N, RMS) is
/// integration noise: the fraction, or the added mass, is not defined.
inline constexpr double kMinExcursion = 1e-9;
/// error / excursion, an error as a fraction of the reference's own motion in the same norm;
/// none where the reference does not move (excursion below kMinExcursion).
inline std::optional<double> excursionFraction(double error, double excursion) {
  if (!(excursion > kMinExcursion)) return std::nullopt;
  return error / excursion;
}
inline constexpr double kMinExternalForce = 1e-6;
/// `identify_added_mass`: whether the SR's own forces act in `run` (FF; in HIL the platform
/// supplies the reference's thrusts, and the fit would return −m).
EmulationQuality emulationQuality(const SrTrajectory& run, const SrTrajectory& reference,
                                  bool identify_added_mass = true);

/// One run of one set; a HIL run first makes its reference (AT or MT).
SrTrajectory runPlanar(const PlanarCampaign& campaign, const ExcitationSet& set, PlanarRun run);

struct SetOutcome {
  std::array<PlanarMetrics, kComparedRuns.size()> metrics;  ///< in kComparedRuns order
  std::array<EmulationQuality, kComparedRuns.size()> quality;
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
