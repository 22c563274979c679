#pragma once
// `freefloat campaign montecarlo ... --slurm` (docs/cluster.md): the sbatch scripts of a job
// array running one shard per task, split into arrays of at most `array_max` tasks (a
// cluster's MaxArraySize), and a merge job that waits for all of them (afterok). submit.sh
// submits them all, as a job itself (`sbatch submit.sh`) or from a login node (`bash submit.sh`).
#include <filesystem>
#include <string>
#include <vector>

namespace freefloat::apps {

struct SlurmJob {
  std::filesystem::path freefloat;  ///< the binary the tasks run (absolute)
  std::filesystem::path file;       ///< the Monte Carlo file (absolute)
  std::vector<std::string> overrides;
  std::filesystem::path dir;  ///< absolute: slurm/, shards/NNN/ and the merged report/ go here
  int shards = 1;
  int array_max = 1000;
  int throttle = 0;  ///< %K on each array; 0: none
  int cpus_per_task = 1;
  std::string partition, time = "01:00:00";
  std::string merge_options;  ///< the merge's report options (" --no-figures", " --figures pdf")
};

/// Task ranges of the arrays: {first shard, count}, each count <= array_max, covering 1..shards.
std::vector<std::pair<int, int>> slurmArrays(int shards, int array_max);

/// `text` in single quotes for a POSIX shell ('\'' for a quote inside).
std::string shellQuoted(const std::string& text);

/// Writes DIR/slurm/{shard.sbatch, merge.sbatch, submit.sh} and DIR/slurm/logs/; returns the
/// command that submits everything ("sbatch DIR/slurm/submit.sh").
std::string writeSlurmJob(const SlurmJob& job);

}  // namespace freefloat::apps
