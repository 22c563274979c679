#pragma once
// The spatial campaign (III.62-III.87, Figure 4.11): for each excitation set, the SR alone in
// zero g (FREE, the reference), and on the 19-coordinate testbed under gravity-compensated force
// feedback realised by the transpose Jacobian (FF-TJ, the thesis's) and in operational space
// (FF-OS, ours); both emulations compared with FREE.
#include <array>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "freefloat/control/spatial_force_feedback.hpp"
#include "freefloat/experiment/excitation_sets.hpp"
#include "freefloat/integrate/integrator.hpp"
#include "freefloat/io/config_tree.hpp"
#include "freefloat/sim/limit_monitor.hpp"

namespace freefloat {

/// Everything a spatial campaign file (experiments/spatial_campaign.yaml, docs/campaign.md) says.
struct SpatialCampaign {
  std::filesystem::path file;
  PlantDescription testbed;      ///< RP, 6-axis sensor, SR, under gravity
  PlantDescription space_robot;  ///< the SR alone on a free-flyer root, zero g
  std::filesystem::path sets_file;
  std::vector<ExcitationSet> sets;
  double duration = 5.0;         ///< s per run
  double control_period = 1e-3;  ///< s
  IntegratorOptions integrator;
  std::string base_body = "sr_base";
  std::vector<std::string> sr_joints;        ///< the SR arm's joints (metrics, start, servo)
  std::vector<std::string> platform_joints;  ///< the RP's joints, base to flange
  std::vector<double> platform_start;        ///< rad, the RP's starting posture
  std::vector<double> sr_start;              ///< rad, the SR arm's starting angles
  bool joint_gravity_compensation = true;    ///< III.75-81 on the SR's joints
  SpatialForceFeedbackConfig ff_tj, ff_os;
  /// What the lab believes of the SR (its controllers' model): the testbed with these bodies'
  /// mass moments scaled (withScaledBodies), the plant unchanged. Empty: the lab knows them.
  std::vector<std::string> lab_error_bodies;
  double lab_error_scale = 1.0;
  /// Weigh the SR on the sensor at rest before each run and give both laws the wrench their
  /// model misses there (calibrationBias): what a lab does before it trusts its mass model.
  bool calibrate_at_rest = false;
  double servo_kp = 0.0, servo_kd = 0.0;  ///< the SR's joint servo for tracking sets
  int figure_set = 1;                     ///< the set whose time series are plotted
};

/// Reads a spatial campaign file and the files it names, "key.path=value" overrides first.
/// Throws ConfigError (file, line, key, expected) for anything wrong.
SpatialCampaign loadSpatialCampaign(const std::filesystem::path& file,
                                    std::span<const std::string> overrides = {});
/// The same for a campaign file already read (and overridden): the Monte Carlo campaign's runs.
SpatialCampaign interpretSpatialCampaign(const ConfigNode& root, const std::filesystem::path& file);

enum class SpatialRun { Free, FfTj, FfOs };
inline constexpr std::array<SpatialRun, 3> kSpatialRuns{SpatialRun::Free, SpatialRun::FfTj, SpatialRun::FfOs};
/// "FREE", "FF-TJ", "FF-OS".
const char* runKey(SpatialRun run);

/// The SR as the metrics see it, one row per control tick.
struct SpatialTrajectory {
  std::vector<double> t;
  MatrixX position;  ///< the base frame's origin less its start, world, m
  MatrixX euler;     ///< φ θ ψ of ᴵT_b = R_z(ψ) R_y(θ) R_x(φ) (III.64), rad, unwrapped
  MatrixX joints;    ///< the sr_joints' angles, rad
  MatrixX momentum;  ///< p (kg m/s) and h about the world origin (kg m²/s) of the SR
  /// Testbed runs, over the RP's joints: the largest |q̇|/velocity limit, |τ|/effort limit, and
  /// distance from the middle of the range / half the range (1: at a position limit).
  double peak_speed_ratio = 0.0, peak_torque_ratio = 0.0, peak_position_ratio = 0.0;
  std::vector<LimitEvent> limit_events;  ///< limits the run crossed (it runs on: on_limit warn)
};

/// RMS error norms against the reference: √Σ RMS² over the axes (Section IV's spatial numbers).
struct SpatialMetrics {
  double pos_rms = 0, euler_rms = 0, joint_rms = 0, dp_rms = 0, dh_rms = 0;
};
inline constexpr std::array<const char*, 5> kSpatialMetricKeys{"pos_rms", "euler_rms", "joint_rms", "dp_rms",
                                                               "dh_rms"};
/// Their SI units, as CSV headers write them (`pos_rms[m]`).
inline constexpr std::array<const char*, 5> kSpatialMetricUnits{"m", "rad", "rad", "kg.m/s", "kg.m^2/s"};
[[nodiscard]] std::array<double, 5> values(const SpatialMetrics& m);
SpatialMetrics compare(const SpatialTrajectory& run, const SpatialTrajectory& reference);
/// The same norms of a run's own motion from its first sample: the scale the errors are read on.
SpatialMetrics motion(const SpatialTrajectory& run);

/// The testbed's starting state: the campaign's postures, the sensor deflected to its static
/// equilibrium under the SR's weight, at rest.
VectorX spatialStart(const SpatialCampaign& campaign);

/// The error a lab's model `lab` leaves at the testbed's starting state: the true sensor
/// reading at rest (the plant's) less the wrench `lab` expects there, inertial frame [F; τ].
Vector6 calibrationBias(const SpatialCampaign& campaign, const PlantDescription& lab);

/// One run of one set. `joint_compensation` off drops III.81 on the SR's joints (the test
/// that shows it matters); FREE ignores it.
SpatialTrajectory runSpatial(const SpatialCampaign& campaign, const ExcitationSet& set, SpatialRun run,
                             bool joint_compensation = true);

struct SpatialSetOutcome {
  std::array<SpatialMetrics, 2> metrics;  ///< FF-TJ, FF-OS
  SpatialMetrics free_motion;             ///< FREE's own motion (motion())
  std::array<double, 2> peak_speed_ratio{}, peak_torque_ratio{}, peak_position_ratio{};
  std::vector<SpatialTrajectory> runs;  ///< FREE, FF-TJ, FF-OS, for the figure set
  double simulated = 0.0;
  /// "RUN: " + LimitEvent::summary() of every limit a run of the set crossed.
  std::vector<std::string> warnings;
};

struct SpatialOutcome {
  std::vector<SpatialSetOutcome> sets;  ///< in file order
  double wall = 0.0, simulated = 0.0;
};

/// Runs every set on `jobs` threads; `progress(done, total)` from the workers, serialised.
SpatialOutcome runSpatialCampaign(const SpatialCampaign& campaign, int jobs,
                                  const std::function<void(int, int)>& progress = {});

}  // namespace freefloat
