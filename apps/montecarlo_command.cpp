// `freefloat campaign montecarlo` and `freefloat campaign merge` (docs/montecarlo.md,
// docs/cluster.md): a Monte Carlo campaign whole, in parts (--run, --shard), as Slurm job
// arrays (--slurm), and the parts joined.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "command_line.hpp"
#include "data_directory.hpp"
#include "freefloat/experiment/monte_carlo_report.hpp"
#include "montecarlo_commands.hpp"
#include "progress.hpp"
#include "slurm_script.hpp"

namespace freefloat::apps {

namespace {

constexpr const char* kHelp = R"(Usage: freefloat campaign montecarlo [FILE] [OPTIONS]

Runs a Monte Carlo campaign (docs/montecarlo.md): N runs of a campaign's emulations (the
planar one's, or the spatial one's), each under values drawn from the file's distributions
(model errors per body, sensor noise, bias, misalignment, latency, the platform's tilt and
friction, gains, the excitation), each compared with the SR's free-floating motion (AT, FREE). A run's draws depend on (seed, run number) only: --run K and
any shard give the numbers of the whole campaign. Writes to DIR: runs.csv (one row per run:
its set, its draws, every emulation's metrics), statistics.csv, summary.md, summary.json
(mean, std, 95 % confidence interval of the mean, percentiles; reductions against the first
emulation), figures/ (CDFs and histograms). A part (--run, --shard) writes runs.csv and
part.json only: `freefloat campaign merge` joins parts into the whole campaign's files.
Exit 0, 1 on an error (a bad file is reported before anything runs), 2 on a bad command line.

Options:
  FILE                   The Monte Carlo file (default: the shipped experiments/planar_montecarlo.yaml)
  --set KEY.PATH=VALUE   Override a value of the Monte Carlo file (repeatable), e.g. --set runs=20,
                         --set overrides.duration=2
  --run LIST             Only these runs (e.g. 7 or 3,9): a part; prints each run's metrics
  --shard I/N            Runs I, I+N, I+2N, ...: a part (1 <= I <= N)
  --jobs N               Threads (default: the number of cores)
  --out DIR              Where to write (default: campaign-montecarlo)
  --figures FORMAT       svg (default), pdf or both: what gnuplot draws each figure as
  --no-figures           Write the figures' data and scripts but do not run gnuplot
  --quiet                No progress line
  -h, --help             Show this help

On a cluster (docs/cluster.md): with --slurm nothing runs; DIR/slurm/ gets a job array of
shards (one per task) and a merge job that waits for them, and the one sbatch command that
submits everything is printed. The merged report goes to DIR/report/.
  --slurm                Write the Slurm job instead of running
  --shards N             Tasks: the runs split into N shards (default: one per 10 runs)
  --array-max M          No job array of more than M tasks (default 1000, Slurm's MaxArraySize)
  --throttle K           At most K tasks of an array at once (%K; default: no limit)
  --cpus-per-task C      Each task's cores, its --jobs (default 1)
  --partition P          The partition (default: the cluster's)
  --time T               Each task's time limit (default 01:00:00)
)";

constexpr const char* kMergeHelp = R"(Usage: freefloat campaign merge DIR... [OPTIONS]

Joins the parts of a Monte Carlo campaign (the DIRs that --shard or --run wrote) into the
files one whole run writes: the same bytes (docs/montecarlo.md). The parts must hold every run
of the campaign exactly once, and its files must not have changed since they were run.
Exit 0, 1 on an error, 2 on a bad command line.

Options:
  --out DIR              Where to write (default: campaign-montecarlo)
  --figures FORMAT       svg (default), pdf or both
  --no-figures           Write the figures' data and scripts but do not run gnuplot
  -h, --help             Show this help
)";

void printRun(const MonteCarlo& mc, const MonteCarloRun& r) {
  std::cout << "run " << r.draw.run << " (set " << r.draw.set << "):" << std::defaultfloat
            << std::setprecision(6);
  const std::vector<std::string> columns = drawnColumns(mc);
  for (std::size_t k = 0; k < columns.size(); ++k) std::cout << " " << columns[k] << "=" << r.draw.values[k];
  std::cout << "\n";
  for (std::size_t e = 0; e < mc.emulations.size(); ++e) {
    std::cout << "  " << std::left << std::setw(12) << mc.emulations[e] << std::right;
    for (std::size_t q = 0; q < mc.errors; ++q)
      std::cout << " " << mc.value_keys[q] << " " << std::scientific << std::setprecision(3)
                << r.results[e].values[q].value_or(0.0);
    std::cout << std::defaultfloat << "\n";
  }
  if (r.limits > 0) std::cout << "  WARNING: " << r.limits << " limit crossings\n";
}

}  // namespace

MonteCarloOptions parseMonteCarloArguments(ArgumentCursor& cursor) {
  MonteCarloOptions o;
  bool slurm_option = false;
  while (cursor.next()) {
    const std::string& n = cursor.name();
    if (n == "-h" || n == "--help") {
      o.help = true;
      return o;
    }
    if (!cursor.isOption()) {
      if (!o.file.empty()) throw UsageError("one Monte Carlo file, got '" + o.file + "' and '" + n + "'");
      o.file = n;
    } else if (n == "--set") {
      o.overrides.push_back(overrideValue(cursor));
    } else if (n == "--run") {
      o.runs = parseNumberList("--run", "run", cursor.value());
    } else if (n == "--shard") {
      const std::string text = cursor.value();
      const auto slash = text.find('/');
      if (slash == std::string::npos) throw UsageError("--shard: expected I/N, got '" + text + "'");
      o.shards = parseWholeNumber("--shard", text.substr(slash + 1), 1, 10000000);
      o.shard = parseWholeNumber("--shard", text.substr(0, slash), 1, o.shards);
    } else if (n == "--jobs") {
      o.jobs = parseWholeNumber("--jobs", cursor.value(), 1, kMaxJobs);
    } else if (n == "--out") {
      o.out = cursor.value();
    } else if (parseReportOption(cursor, o.report)) {
    } else if (n == "--quiet") {
      o.quiet = true;
    } else if (n == "--slurm") {
      o.slurm = true;
    } else if (n == "--shards") {
      o.slurm_shards = parseWholeNumber("--shards", cursor.value(), 1, 10000000);
      slurm_option = true;
    } else if (n == "--array-max") {
      o.array_max = parseWholeNumber("--array-max", cursor.value(), 1, 10000000);
      slurm_option = true;
    } else if (n == "--throttle") {
      o.throttle = parseWholeNumber("--throttle", cursor.value(), 1, 10000000);
      slurm_option = true;
    } else if (n == "--cpus-per-task") {
      o.cpus_per_task = parseWholeNumber("--cpus-per-task", cursor.value(), 1, kMaxJobs);
      slurm_option = true;
    } else if (n == "--partition") {
      o.partition = cursor.value();
      slurm_option = true;
    } else if (n == "--time") {
      o.time = cursor.value();
      slurm_option = true;
    } else {
      throw UsageError("unknown option '" + n + "' (see freefloat campaign montecarlo --help)");
    }
  }
  if (!o.runs.empty() && o.shards > 0) throw UsageError("--run and --shard: give one of them");
  if (o.slurm && (!o.runs.empty() || o.shards > 0))
    throw UsageError("--slurm writes the shards' jobs itself: no --run or --shard with it");
  if (slurm_option && !o.slurm)
    throw UsageError(
        "--shards, --array-max, --throttle, --cpus-per-task, "
        "--partition and --time go with --slurm");
  for (const char ch : o.partition + o.time)
    if (ch == '\n' || ch == '\'' || ch == ' ')
      throw UsageError("--partition and --time: no spaces, quotes or newlines");
  if (o.file.empty()) o.file = (dataDirectory() / "experiments" / "planar_montecarlo.yaml").string();
  return o;
}

MergeOptions parseMergeArguments(ArgumentCursor& cursor) {
  MergeOptions o;
  while (cursor.next()) {
    const std::string& n = cursor.name();
    if (n == "-h" || n == "--help") {
      o.help = true;
      return o;
    }
    if (!cursor.isOption())
      o.parts.push_back(n);
    else if (n == "--out")
      o.out = cursor.value();
    else if (!parseReportOption(cursor, o.report))
      throw UsageError("unknown option '" + n + "' (see freefloat campaign merge --help)");
  }
  if (o.parts.empty()) throw UsageError("merge: name the parts' directories (see --help)");
  return o;
}

int monteCarloCommand(ArgumentCursor& cursor) {
  const MonteCarloOptions o = parseMonteCarloArguments(cursor);
  if (o.help) {
    std::cout << kHelp;
    return static_cast<int>(kOk);
  }
  const MonteCarlo mc = loadMonteCarlo(o.file, o.overrides);
  if (o.slurm) {
    SlurmJob job{.freefloat = executablePath(),
                 .file = std::filesystem::absolute(o.file),
                 .overrides = o.overrides,
                 .dir = std::filesystem::absolute(o.out),
                 .shards = o.slurm_shards > 0 ? std::min(o.slurm_shards, mc.runs) : (mc.runs + 9) / 10,
                 .array_max = o.array_max,
                 .throttle = o.throttle,
                 .cpus_per_task = o.cpus_per_task,
                 .partition = o.partition,
                 .time = o.time,
                 .merge_options = !o.report.figures                       ? " --no-figures"
                                  : o.report.format == FigureFormat::Pdf  ? " --figures pdf"
                                  : o.report.format == FigureFormat::Both ? " --figures both"
                                                                          : ""};
    const std::string command = writeSlurmJob(job);
    std::cout << "Slurm job for " << mc.runs << " runs in " << job.shards << " shards ("
              << slurmArrays(job.shards, job.array_max).size() << " job arrays of at most " << job.array_max
              << " tasks) and a merge, written to " << (job.dir / "slurm").string() << "/. Submit it with:\n"
              << command << "\n";
    return static_cast<int>(kOk);
  }
  const bool part = !o.runs.empty() || o.shards > 0;
  if (!part) requireGnuplot(o.report);
  std::vector<int> runs = o.shards > 0 ? shardRuns(mc.runs, o.shard, o.shards) : o.runs;
  for (int k : runs)
    if (k > mc.runs)
      throw UsageError("--run: run " + std::to_string(k) + " is past the last (" + std::to_string(mc.runs) +
                       ")");
  if (!part)
    for (int k = 1; k <= mc.runs; ++k) runs.push_back(k);
  if (runs.empty()) throw UsageError("--shard: shard " + std::to_string(o.shard) + " holds no run");
  std::sort(runs.begin(), runs.end());

  const auto start = std::chrono::steady_clock::now();
  std::vector<MonteCarloRun> results;
  {
    ProgressLine progress("campaign montecarlo", "runs", o.quiet);
    results = runMonteCarlo(mc, runs, o.jobs, [&progress](int done, int total) { progress(done, total); });
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const MonteCarloPart info{.shard = o.shard, .shards = o.shards, .runs = runs};
  writeMonteCarloReport(mc, results, o.overrides, o.out, o.report, part ? &info : nullptr);
  if (!o.runs.empty())
    for (const MonteCarloRun& r : results) printRun(mc, r);
  if (!part) {
    std::ifstream summary(std::filesystem::path(o.out) / "summary.md");
    std::cout << summary.rdbuf() << "\n";
  }
  const double simulated = mc.simulations_per_run * mc.duration * static_cast<double>(runs.size());
  std::cout << "written to " << o.out << "/ (" << runs.size() << " runs"
            << (o.shards > 0 ? ", shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) : "")
            << ", " << std::setprecision(4) << simulated << " simulated s in " << wall << " s wall, "
            << simulated / wall << " simulated s per wall s, " << o.jobs << " jobs)\n";
  return static_cast<int>(kOk);
}

int mergeCommand(ArgumentCursor& cursor) {
  const MergeOptions o = parseMergeArguments(cursor);
  if (o.help) {
    std::cout << kMergeHelp;
    return static_cast<int>(kOk);
  }
  requireGnuplot(o.report);
  std::vector<std::filesystem::path> parts(o.parts.begin(), o.parts.end());
  const int runs = mergeMonteCarloParts(parts, o.out, o.report);
  std::cout << "merged " << parts.size() << " parts (" << runs << " runs) into " << o.out << "/\n";
  return static_cast<int>(kOk);
}

}  // namespace freefloat::apps
