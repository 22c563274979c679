#pragma once
// The Monte Carlo campaign (docs/montecarlo.md): N runs of a campaign's emulations (planar or
// spatial) of one excitation set, each under values of the campaign's keys drawn from
// distributions (model errors per body, sensor noise, bias, misalignment, latency, the
// platform's tilt and friction, gains, the excitation), each compared with the SR's free motion
// (AT, or FREE) by the campaign's metrics.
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
#include "freefloat/experiment/spatial_campaign.hpp"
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
  bool whole = false;      ///< rounded to a whole number (a latency in samples)
  std::string unit = "1";  ///< its keys' unit, as runs.csv's header writes it (`sensor.bias[0][N]`)
};

/// Which campaign the runs vary: found from the campaign file (a spatial one has `ff_tj`).
enum class MonteCarloKind { Planar, Spatial };

struct MonteCarlo {
  std::filesystem::path file, campaign_file;
  std::string name;
  MonteCarloKind kind = MonteCarloKind::Planar;
  /// The campaign file as the runs start from it: read, with the Monte Carlo file's `overrides`
  /// merged over it. Each run sets its drawn keys in a copy.
  ConfigNode campaign_root;
  double duration = 0.0;  ///< s per simulation
  int runs = 0;
  std::uint64_t seed = 1;
  std::vector<int> sets;  ///< set numbers a run's set is drawn from (one: that set)
  /// The reference ("AT", "FREE") and the emulations compared with it (the planar campaign's
  /// runKey()s, or FF-TJ, FF-OS); the first emulation is the baseline of the reductions.
  std::string reference;
  std::vector<std::string> emulations;
  /// Each emulation's values, their units, and how many of the first are errors (the metrics
  /// the reductions and figures compare; the rest are the errors over the reference's motion).
  std::vector<std::string> value_keys, value_units;
  std::size_t errors = 0;
  int simulations_per_run = 0;  ///< the reference, the emulations, a HIL run's model run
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
/// The campaign file of one run: the nominal one with the draw's values set.
ConfigNode runCampaignRoot(const MonteCarlo& mc, const MonteCarloDraw& draw);
/// That file interpreted (throws what the campaign's reader throws): the load-time check.
void checkRunCampaign(const MonteCarlo& mc, const MonteCarloDraw& draw);

/// One emulation's values in one run, in MonteCarlo::value_keys order: the errors (always
/// there), then the errors over the reference's own motion (empty where it does not move).
struct EmulationResult {
  std::vector<std::optional<double>> values;
};

struct MonteCarloRun {
  MonteCarloDraw draw;
  std::vector<EmulationResult> results;  ///< in MonteCarlo::emulations order
  int limits = 0;                        ///< limit crossings over the run's simulations
};

/// The planar run a name (runKey) names, of those compared with AT.
std::optional<PlanarRun> planarRun(const std::string& name);

/// One run: the reference and each emulation (a HIL run with its model's free run first).
MonteCarloRun runMonteCarloRun(const MonteCarlo& mc, int run);

/// Runs `runs` (numbers 1..mc.runs) on `jobs` threads; the result in `runs`' order, whatever
/// `jobs`. `progress(done, total)` from the workers, serialised.
std::vector<MonteCarloRun> runMonteCarlo(const MonteCarlo& mc, std::span<const int> runs, int jobs,
                                         const std::function<void(int, int)>& progress = {});

/// `--shard i/N`: the runs i, i + N, i + 2N, ... (i in 1..N).
std::vector<int> shardRuns(int runs, int shard, int shards);

}  // namespace freefloat
