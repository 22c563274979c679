#pragma once
// What `freefloat campaign montecarlo` writes (docs/montecarlo.md): runs.csv, one row per run
// with its draws and every emulation's metrics, and for a whole campaign its statistics
// (mean, std, 95 % confidence interval of the mean, percentiles), the reductions against the
// baseline emulation, histograms and CDFs. A part (a shard, or --run) writes runs.csv and
// part.json; `freefloat campaign merge` joins parts into the same files as one whole run.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "freefloat/experiment/monte_carlo.hpp"
#include "freefloat/experiment/planar_report.hpp"

namespace freefloat {

/// Which runs a part holds, and how it was made.
struct MonteCarloPart {
  int shard = 0, shards = 0;  ///< 0/0: runs chosen with --run
  std::vector<int> runs;
};

/// Statistics of one value (a metric of an emulation) over the runs that define it.
struct ValueStats {
  int n = 0;
  double mean = 0, std = 0, ci95 = 0, min = 0, p05 = 0, p50 = 0, p95 = 0, max = 0;
};
/// Sample statistics; ci95 is the half-width t_{0.975, n-1} s/√n (0 for n < 2); percentiles
/// interpolate linearly between order statistics (Hyndman-Fan type 7, as numpy and R do).
ValueStats valueStats(std::vector<double> x);

/// Writes DIR through DIR.partial (DIR holds a whole report or the previous one). `runs` are
/// in run order; a whole campaign (all of 1..runs) gets the statistics and figures, a part its
/// part.json. `overrides` are the command line's, recorded for `merge` to reload the file with.
void writeMonteCarloReport(const MonteCarlo& mc, std::span<const MonteCarloRun> runs,
                           std::span<const std::string> overrides, const std::filesystem::path& dir,
                           const ReportOptions& options = {}, const MonteCarloPart* part = nullptr);

/// Reads runs.csv of a report or part (the draws and results to the bit, as written). Throws
/// std::runtime_error naming the file and line for a file that is not this campaign's.
std::vector<MonteCarloRun> readMonteCarloRuns(const MonteCarlo& mc, const std::filesystem::path& csv);

/// `freefloat campaign merge DIR... --out OUT`: reloads the Monte Carlo file the parts name
/// (with their overrides), checks that they are parts of it (same fingerprint) that hold every
/// run exactly once, and writes the whole report to `out`. Returns the number of runs.
int mergeMonteCarloParts(std::span<const std::filesystem::path> parts, const std::filesystem::path& out,
                         const ReportOptions& options = {});

}  // namespace freefloat
