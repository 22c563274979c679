#pragma once
// The Monte Carlo campaign (docs/montecarlo.md): N runs of the planar campaign's emulations of
// one excitation set, each under values of the campaign's keys drawn from distributions (model
// errors per body, sensor noise, bias, misalignment, latency, the platform's tilt and friction,
// gains), each compared with the SR's free-floating motion (AT) by Tables 4.1-4.2's metrics.
// A run's draws depend on (seed, run number) only, so a run re-run alone (`--run K`), a shard
// (`--shard i/N`) and the whole campaign agree to the bit.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "freefloat/experiment/distribution.hpp"
#include "freefloat/experiment/planar_campaign.hpp"
#include "freefloat/io/config_tree.hpp"

namespace freefloat {

/// A key of the campaign file drawn per run: `msr2.sr_link1.mass`, `sensor.bias[2]` (an element
/// of a list), `testbed_plant.platform_tilt[0]`.
struct DrawnKey {
  std::string path;                  ///< the dotted key path as written, index included
  std::vector<std::string> keys;     ///< its map keys
  std::optional<std::size_t> index;  ///< the list element, if any
};

/// `variables.NAME` (docs/montecarlo.md): one distribution over one or several keys, each key
/// drawn on its own (per body) or all from one draw (`shared: true`, a group).
struct MonteCarloVariable {
  std::string name;
  std::vector<DrawnKey> keys;
  Distribution distribution;
  bool shared = false;
  bool whole = false;  ///< rounded to a whole number (a latency in samples)
};

struct MonteCarlo {
  std::filesystem::path file, campaign_file;
  std::string name;
  /// The campaign file as the runs start from it: read, with the Monte Carlo file's `overrides`
  /// merged over it. Each run sets its drawn keys in a copy.
  ConfigNode campaign_root;
  PlanarCampaign nominal;  ///< that file interpreted: sets, plants, checks
  int runs = 0;
  std::uint64_t seed = 1;
  std::vector<int> sets;              ///< set numbers a run's set is drawn from (one: that set)
  std::vector<PlanarRun> emulations;  ///< compared with AT; the first is the baseline of the reductions
  std::vector<MonteCarloVariable> variables;
  /// What identifies the campaign when parts are merged: a hash of the files' text and the
  /// command line's overrides (parts of different campaigns are refused).
  std::uint64_t fingerprint = 0;
};

/// Reads FILE.yaml and the campaign it names, applying "key.path=value" overrides to the Monte
/// Carlo file first. Throws ConfigError (file, line, key, expected) for anything wrong: an
/// unknown key, a drawn key the campaign does not have, a truncation with no probability.
MonteCarlo loadMonteCarlo(const std::filesystem::path& file, std::span<const std::string> overrides = {});

/// What run `run` (1..runs) draws: its set and every drawn key's value, in variables' order.
struct MonteCarloDraw {
  int run = 0;
  int set = 0;                    ///< the set's number
  std::uint64_t sensor_seed = 0;  ///< the sensor noise's seed
  std::vector<double> values;     ///< one per DrawnKey, variables and keys in file order
};
MonteCarloDraw drawRun(const MonteCarlo& mc, int run);
/// The draw's columns: each DrawnKey's path, in MonteCarloDraw::values order.
std::vector<std::string> drawnColumns(const MonteCarlo& mc);
/// The campaign of one run: the nominal file with the draw's values set.
PlanarCampaign runCampaign(const MonteCarlo& mc, const MonteCarloDraw& draw);

/// The metrics of one emulation in one run: Tables 4.1-4.2's errors against AT, and the errors
/// as fractions of AT's own excursion (empty where undefined).
struct EmulationResult {
  PlanarMetrics metrics;
  std::optional<double> dr_frac, dpsi_frac, dtheta_frac;
};
inline constexpr std::size_t kRunValues = 9;  ///< kMetricKeys, then the three fractions
[[nodiscard]] std::array<std::optional<double>, kRunValues> values(const EmulationResult& r);
inline constexpr std::array<const char*, kRunValues> kRunValueKeys{
    "dpx", "dpy", "dhz", "dr", "dpsi", "dtheta", "dr_frac", "dpsi_frac", "dtheta_frac"};
inline constexpr std::array<const char*, kRunValues> kRunValueUnits{
    "kg.m/s", "kg.m/s", "kg.m^2/s", "m", "rad", "rad", "1", "1", "1"};

struct MonteCarloRun {
  MonteCarloDraw draw;
  std::vector<EmulationResult> results;  ///< in MonteCarlo::emulations order
  int limits = 0;                        ///< limit crossings over the run's simulations
};

/// One run: AT and each emulation (a HIL run with its model's free run first).
MonteCarloRun runMonteCarloRun(const MonteCarlo& mc, int run);

/// Runs `runs` (numbers 1..mc.runs) on `jobs` threads; the result in `runs`' order, whatever
/// `jobs`. `progress(done, total)` from the workers, serialised.
std::vector<MonteCarloRun> runMonteCarlo(const MonteCarlo& mc, std::span<const int> runs, int jobs,
                                         const std::function<void(int, int)>& progress = {});

/// `--shard i/N`: the runs i, i + N, i + 2N, ... (i in 1..N).
std::vector<int> shardRuns(int runs, int shard, int shards);

}  // namespace freefloat
