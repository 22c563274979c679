// `freefloat campaign montecarlo` and `merge` as a user runs them (docs/montecarlo.md): a run
// re-run alone gives its row of the whole campaign, shards merge into the whole campaign's
// very files, the Slurm job splits its arrays, and a bad file or part is refused clearly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "campaign_files.hpp"
#include "command_runner.hpp"

namespace freefloat {
namespace {

using test::CommandResult;
using test::csvCells;
using test::fileLines;
using test::fileText;
using test::runFreefloat;
using ::testing::HasSubstr;

namespace fs = std::filesystem;

// A small campaign over the shipped planar one: short runs, two sets, draws of every kind.
fs::path writeMonteCarlo(const fs::path& dir, const std::string& extra = "") {
  fs::create_directories(dir);
  const fs::path file = dir / "mc.yaml";
  std::ofstream(file)
      << "name: test\ncampaign: " << test::campaign() << "\n"
      << "overrides:\n  duration: 0.3\n  excitation_start: 0.05\n  ff: {tare: 20}\n"
      << "  sensor: {noise: [0.01, 0.01, 0.02, 0.00025, 0.00025, 0.00025], bias: [0, 0, 0, 0, 0, 0]}\n"
      << "runs: 5\nseed: 11\nsets: [1, 33]\nemulations: [HIL-ASR-MT2, FF-ASR]\n"
      << "variables:\n"
      << "  mass: {keys: [msr2.sr_base.mass, msr2.sr_link1.mass], normal: {mean: 1, std: 0.05}, "
         "min: 0.9, max: 1.1}\n"
      << "  inertia: {keys: [msr2.sr_link2.inertia], lognormal: {median: 1, sigma: 0.1}, shared: true}\n"
      << "  bias: {keys: [\"sensor.bias[0]\"], uniform: {min: -0.05, max: 0.05}}\n"
      << extra;
  return file;
}

// --run K gives run K's row of the whole campaign, to the last digit; shards merged give the
// whole campaign's files byte for byte (the CSVs, summary.json and .md, the figures' data).
TEST(MonteCarloCommand, RunAloneAndMergedShardsMatchTheWholeCampaign) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_mc_parts";
  fs::remove_all(dir);
  const fs::path file = writeMonteCarlo(dir);
  const CommandResult whole =
      runFreefloat("campaign montecarlo " + file.string() + " --no-figures --quiet --jobs 2 --out " +
                   (dir / "whole").string());
  ASSERT_EQ(whole.status, 0) << whole.out;
  EXPECT_THAT(whole.out, HasSubstr("Against HIL-ASR-MT2"));
  const std::vector<std::string> rows = fileLines(dir / "whole" / "runs.csv");
  ASSERT_EQ(rows.size(), 6U);  // header and 5 runs
  for (const char* f :
       {"statistics.csv", "summary.md", "summary.json", "figures/cdf.csv", "figures/hist_dr.csv",
        "figures/montecarlo_cdf.gp", "figures/montecarlo_histograms.gp"})
    EXPECT_TRUE(fs::exists(dir / "whole" / f)) << f;

  const CommandResult alone = runFreefloat("campaign montecarlo " + file.string() +
                                           " --run 4 --quiet --out " + (dir / "run4").string());
  ASSERT_EQ(alone.status, 0) << alone.out;
  EXPECT_THAT(alone.out, HasSubstr("run 4 (set "));
  const std::vector<std::string> row = fileLines(dir / "run4" / "runs.csv");
  ASSERT_EQ(row.size(), 2U);
  EXPECT_EQ(row[1], rows[4]);

  std::string parts;
  for (int i = 1; i <= 3; ++i) {
    const fs::path part = dir / ("shard" + std::to_string(i));
    const CommandResult r = runFreefloat("campaign montecarlo " + file.string() + " --shard " +
                                         std::to_string(i) + "/3 --jobs 1 --quiet --out " + part.string());
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(fs::exists(part / "part.json"));
    EXPECT_FALSE(fs::exists(part / "summary.json"));  // a part is not a campaign's report
    parts += " " + part.string();
  }
  // A part missing, or one twice: refused, naming the runs.
  const CommandResult short_merge =
      runFreefloat("campaign merge " + (dir / "shard1").string() + " " + (dir / "shard2").string() +
                   " --no-figures --out " + (dir / "bad").string());
  EXPECT_EQ(short_merge.status, 1);
  EXPECT_THAT(short_merge.out, HasSubstr("runs are in no part: 3"));
  const CommandResult twice = runFreefloat("campaign merge" + parts + " " + (dir / "run4").string() +
                                           " --no-figures --out " + (dir / "bad").string());
  EXPECT_EQ(twice.status, 1);
  EXPECT_THAT(twice.out, HasSubstr("run 4 is in two parts"));
  EXPECT_FALSE(fs::exists(dir / "bad"));

  const CommandResult merged =
      runFreefloat("campaign merge" + parts + " --no-figures --out " + (dir / "merged").string());
  ASSERT_EQ(merged.status, 0) << merged.out;
  EXPECT_THAT(merged.out, HasSubstr("merged 3 parts (5 runs)"));
  for (const auto& entry : fs::recursive_directory_iterator(dir / "whole")) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), dir / "whole");
    EXPECT_EQ(fileText(dir / "merged" / relative), fileText(entry.path())) << relative;
  }

  // A part of another campaign (another seed) is refused.
  const CommandResult other =
      runFreefloat("campaign montecarlo " + file.string() + " --set seed=12 --shard 3/3 --quiet --out " +
                   (dir / "other").string());
  ASSERT_EQ(other.status, 0) << other.out;
  const CommandResult mixed =
      runFreefloat("campaign merge " + (dir / "shard1").string() + " " + (dir / "shard2").string() + " " +
                   (dir / "other").string() + " --no-figures --out " + (dir / "bad").string());
  EXPECT_EQ(mixed.status, 1);
  EXPECT_THAT(mixed.out, HasSubstr("is a part of another campaign"));
  fs::remove_all(dir);
}

// With nothing drawn, a Monte Carlo run is the campaign's own run of that set: the metrics of
// both paths agree to the digits the campaign's sets.csv prints (9 planar, 4 spatial).
TEST(MonteCarloCommand, UndrawnRunsAreTheCampaignsRuns) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_mc_agree";
  fs::remove_all(dir);
  fs::create_directories(dir);
  struct Case {
    std::string campaign, emulations, set, duration;
    std::size_t metrics, first;  // metric columns, and the first in sets.csv
    double tolerance;
  };
  const std::string source = FREEFLOAT_SOURCE_DIR;
  for (const Case& c : {Case{"planar", "[HIL-ASR-MT2, FF-ASR, FF2-ASR]", "33", "0.5", 6, 4, 1e-8},
                        Case{"spatial", "[FF-TJ, FF-OS]", "2", "0.3", 5, 3, 1e-3}}) {
    const fs::path file = dir / (c.campaign + ".yaml");
    std::ofstream(file) << "campaign: " << source << "/experiments/" << c.campaign << "_campaign.yaml\n"
                        << "overrides: {duration: " << c.duration << "}\nruns: 1\nsets: [" << c.set
                        << "]\nemulations: " << c.emulations << "\n";
    const CommandResult mc =
        runFreefloat("campaign montecarlo " + file.string() + " --no-figures --quiet --out " +
                     (dir / (c.campaign + "-mc")).string());
    ASSERT_EQ(mc.status, 0) << mc.out;
    const std::string only = c.campaign == "planar" ? " --only " + c.set : "";
    const CommandResult campaign =
        runFreefloat("campaign " + c.campaign + only + " --set duration=" + c.duration +
                     " --no-figures --quiet --out " + (dir / c.campaign).string());
    ASSERT_EQ(campaign.status, 0) << campaign.out;
    const std::vector<std::string> mc_header =
        csvCells(fileLines(dir / (c.campaign + "-mc") / "runs.csv")[0]);
    const std::vector<std::string> mc_row = csvCells(fileLines(dir / (c.campaign + "-mc") / "runs.csv")[1]);
    int compared = 0;
    for (const std::string& line : fileLines(dir / c.campaign / "sets.csv")) {
      const std::vector<std::string> row = csvCells(line);
      if (row[0] != c.set) continue;
      const std::string& run = row[c.campaign == "planar" ? 3 : 2];
      const auto at = std::find_if(mc_header.begin(), mc_header.end(),
                                   [&](const std::string& h) { return h.rfind(run + ".", 0) == 0; });
      if (at == mc_header.end()) continue;
      const auto k = static_cast<std::size_t>(at - mc_header.begin());
      for (std::size_t q = 0; q < c.metrics; ++q) {
        const double expected = std::stod(row[c.first + q]), got = std::stod(mc_row[k + q]);
        EXPECT_NEAR(got, expected, c.tolerance * std::abs(expected)) << run << " " << mc_header[k + q];
      }
      ++compared;
    }
    EXPECT_EQ(compared, c.campaign == "planar" ? 3 : 2);
  }
  fs::remove_all(dir);
}

// --slurm writes the job and runs nothing: 5 shards in arrays of at most 2 tasks (3 arrays,
// indices from 0 so none exceeds MaxArraySize), each throttled, and one merge after all.
TEST(MonteCarloCommand, SlurmJobSplitsItsArrays) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_mc_slurm";
  fs::remove_all(dir);
  const fs::path file = writeMonteCarlo(dir);
  const CommandResult r = runFreefloat("campaign montecarlo " + file.string() +
                                       " --set overrides.duration=0.2 --slurm --shards 5 --array-max 2 "
                                       "--throttle 1 --partition debug --time 00:10:00 --no-figures --out " +
                                       (dir / "job").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("5 shards (3 job arrays of at most 2 tasks)"));
  EXPECT_THAT(r.out, HasSubstr("sbatch '" + (dir / "job" / "slurm" / "submit.sh").string() + "'"));
  EXPECT_FALSE(fs::exists(dir / "job" / "runs.csv"));
  const std::string submit = fileText(dir / "job" / "slurm" / "submit.sh");
  EXPECT_THAT(submit, HasSubstr("--array=0-1%1 --export=ALL,SHARD_OFFSET=0 shard.sbatch"));
  EXPECT_THAT(submit, HasSubstr("--array=0-1%1 --export=ALL,SHARD_OFFSET=2 shard.sbatch"));
  EXPECT_THAT(submit, HasSubstr("--array=0-0%1 --export=ALL,SHARD_OFFSET=4 shard.sbatch"));
  EXPECT_THAT(submit, HasSubstr("--dependency=afterok:"));
  const std::string shard = fileText(dir / "job" / "slurm" / "shard.sbatch");
  EXPECT_THAT(shard, HasSubstr("#SBATCH --partition=debug"));
  EXPECT_THAT(shard, HasSubstr("#SBATCH --time=00:10:00"));
  EXPECT_THAT(shard, HasSubstr("--set 'overrides.duration=0.2' --shard \"$shard/5\""));
  // The merge draws what the command line asked for (no gnuplot on the nodes: --no-figures).
  EXPECT_THAT(fileText(dir / "job" / "slurm" / "merge.sbatch"), HasSubstr("/* --no-figures --out "));
  fs::remove_all(dir);
}

// The shipped files (experiments/*_montecarlo.yaml) read, and their runs, shortened, run.
TEST(MonteCarloCommand, ShippedFilesRun) {
  const fs::path out = fs::temp_directory_path() / "freefloat_mc_shipped";
  fs::remove_all(out);
  const CommandResult r = runFreefloat("campaign montecarlo " + std::string(FREEFLOAT_SOURCE_DIR) +
                                       "/experiments/planar_montecarlo.yaml --set overrides.duration=0.4 "
                                       "--run 3 --quiet --out " +
                                       out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("excitation_scale="));
  EXPECT_THAT(r.out, HasSubstr("FF2-ASR"));
  // The spatial one: FF-TJ and FF-OS against FREE, in the spatial campaign's norms.
  const CommandResult s = runFreefloat("campaign montecarlo " + std::string(FREEFLOAT_SOURCE_DIR) +
                                       "/experiments/spatial_montecarlo.yaml --set overrides.duration=0.2 "
                                       "--set runs=2 --no-figures --quiet --out " +
                                       out.string());
  ASSERT_EQ(s.status, 0) << s.out;
  EXPECT_THAT(s.out, HasSubstr("motion (FREE)"));
  EXPECT_THAT(s.out, HasSubstr("| FF-OS | pos_rms | "));
  EXPECT_THAT(fileLines(out / "runs.csv")[0], HasSubstr(",FF-TJ.pos_rms[m],"));
  fs::remove_all(out);
}

TEST(MonteCarloCommand, BadFilesAndArgumentsAreRefusedBeforeAnythingRuns) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_mc_errors";
  fs::remove_all(dir);
  const auto refused = [&](const std::string& extra, const std::string& message) {
    const fs::path file = writeMonteCarlo(dir, extra);
    const CommandResult r =
        runFreefloat("campaign montecarlo " + file.string() + " --out " + (dir / "out").string());
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_THAT(r.out, HasSubstr(message)) << extra;
    EXPECT_FALSE(fs::exists(dir / "out"));
  };
  refused("  typo: {keys: [msr2.sr_bse.mass], normal: {mean: 1, std: 0.1}}\n",
          "mc.yaml:16:17: variables.typo.keys[0]: is not a key of the campaign");
  refused("  wide: {keys: [\"sensor.bias[7]\"], normal: {mean: 0, std: 0.1}}\n",
          "indexes past the list's end");
  refused("  narrow: {keys: [msr2.sr_link3.mass], normal: {mean: 1, std: 0.01}, min: 1.2, max: 1.3}\n",
          "to a probability below 0.1 %");
  refused("  two: {keys: [msr2.sr_link3.mass], normal: {mean: 1, std: 0.01}, uniform: {min: 0, max: 1}}\n",
          "has more than one distribution");
  // A distribution whose extremes the campaign refuses (a mass scale must be in (0, 2]).
  refused("  heavy: {keys: [msr2.sr_link3.mass], uniform: {min: 1, max: 3}}\n",
          "make a campaign that does not read at their upper end");
  const fs::path file = writeMonteCarlo(dir);
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--shard 4/3", "--shard: expected a whole number from 1 to 3"},
           {"--run 2 --shard 1/2", "give one of them"},
           {"--array-max 5", "go with --slurm"},
           {"--slurm --run 3", "no --run or --shard with it"}}) {
    const CommandResult r = runFreefloat("campaign montecarlo " + file.string() + " " + args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_THAT(r.out, HasSubstr(message)) << args;
  }
  const CommandResult past =
      runFreefloat("campaign montecarlo " + file.string() + " --run 9 --out " + (dir / "out").string());
  EXPECT_EQ(past.status, 2);
  EXPECT_THAT(past.out, HasSubstr("run 9 is past the last (5)"));
  const CommandResult no_part =
      runFreefloat("campaign merge " + dir.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(no_part.status, 1);
  EXPECT_THAT(no_part.out, HasSubstr("part.json not found"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace freefloat
