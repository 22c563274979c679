#pragma once
// What each command's command line says, parsed apart from running it: the commands use these,
// and so does the argument parsers' fuzz target (fuzz/arguments_fuzz.cpp). Each throws
// UsageError (exit 2) for a bad command line.
#include <algorithm>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "arguments.hpp"
#include "freefloat/experiment/planar_report.hpp"
#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/spatial/fwd.hpp"

namespace freefloat::apps {

struct EvalOptions {
  std::string model_path;
  UrdfOptions loader;  ///< --base and the inertia repairs
  std::optional<std::vector<double>> q, v, tau;
  std::optional<Vector3> gravity;
  bool json = false;
  bool bench = false;
};
EvalOptions parseEvalArguments(std::span<const std::string> args);

enum class ScenarioCommand { Run, Validate, ExportUrdf };
struct ScenarioOptions {
  std::string file;
  std::vector<std::string> sets;
  std::optional<std::string> log, output;
  bool json = false;
  bool quiet = false;  ///< run: no progress line
};
ScenarioOptions parseScenarioArguments(std::span<const std::string> args, ScenarioCommand command);

// More threads than any machine a campaign runs on has cores: a typo, not a request.
inline constexpr int kMaxJobs = 4096;

/// `--figures FORMAT` or `--no-figures` at the cursor into `report`; false for any other option.
bool parseReportOption(ArgumentCursor& cursor, ReportOptions& report);
/// Throws if the report is to draw figures and gnuplot does not run. Called after the files are
/// read, so that a bad file is reported first.
void requireGnuplot(const ReportOptions& report);

// What every campaign's command line says. The file option (--campaign, or --lab for
// planar-lab) defaults to the shipped experiments/ file; planar also takes --sets and --only.
struct CampaignOptions {
  std::string file;
  std::vector<std::string> overrides;
  std::vector<int> only;
  std::string out;
  int jobs = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  ReportOptions report;
  bool help = false;
  bool quiet = false;  ///< no progress line
};
/// `campaign` is planar, planar-lab or spatial; the cursor stands after it.
CampaignOptions parseCampaignArguments(ArgumentCursor& cursor, const std::string& campaign);

/// `freefloat campaign montecarlo [FILE] [OPTIONS]` (docs/montecarlo.md).
struct MonteCarloOptions {
  std::string file;                    ///< default: the shipped experiments/planar_montecarlo.yaml
  std::vector<std::string> overrides;  ///< --set, on the Monte Carlo file
  std::vector<int> runs;               ///< --run: only these (a part)
  int shard = 0, shards = 0;           ///< --shard i/N (a part)
  std::string out = "campaign-montecarlo";
  int jobs = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  ReportOptions report;
  bool help = false, quiet = false;
  // --slurm: write the job scripts instead of running.
  bool slurm = false;
  int slurm_shards = 0;           ///< --shards; 0: one per 10 runs
  int array_max = 1000;           ///< --array-max: no job array has more tasks
  int throttle = 0;               ///< --throttle: an array's tasks at once (%K); 0: no limit
  int cpus_per_task = 1;          ///< --cpus-per-task: each shard's --jobs
  std::string partition;          ///< --partition; empty: the cluster's default
  std::string time = "01:00:00";  ///< --time, each shard's limit
};
/// The cursor stands after `montecarlo`.
MonteCarloOptions parseMonteCarloArguments(ArgumentCursor& cursor);

/// `freefloat campaign merge DIR... [--out DIR] [--figures F] [--no-figures]`.
struct MergeOptions {
  std::vector<std::string> parts;
  std::string out = "campaign-montecarlo";
  ReportOptions report;
  bool help = false;
};
MergeOptions parseMergeArguments(ArgumentCursor& cursor);

}  // namespace freefloat::apps
