#include "slurm_script.hpp"

#include <fstream>
#include <stdexcept>

namespace freefloat::apps {

namespace fs = std::filesystem;

std::vector<std::pair<int, int>> slurmArrays(int shards, int array_max) {
  if (shards < 1 || array_max < 1)
    throw std::invalid_argument("slurmArrays: needs shards and array_max >= 1");
  std::vector<std::pair<int, int>> out;
  for (int first = 1; first <= shards; first += array_max)
    out.emplace_back(first, std::min(array_max, shards - first + 1));
  return out;
}

std::string shellQuoted(const std::string& text) {
  std::string out = "'";
  for (const char ch : text) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

namespace {

void writeScript(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file.string());
  fs::permissions(file, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

// The #SBATCH lines every job of the campaign has.
std::string head(const SlurmJob& job, const std::string& name, const std::string& log,
                 const std::string& time, int cpus) {
  std::string s = "#!/bin/bash\n#SBATCH --job-name=" + name +
                  "\n#SBATCH --output=" + (job.dir / "slurm" / "logs" / log).string() +
                  "\n#SBATCH --time=" + time +
                  "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=" + std::to_string(cpus) + "\n";
  if (!job.partition.empty()) s += "#SBATCH --partition=" + job.partition + "\n";
  return s;
}

}  // namespace

std::string writeSlurmJob(const SlurmJob& job) {
  if (job.shards < 1) throw std::invalid_argument("--shards: expected at least 1");
  const fs::path slurm = job.dir / "slurm";
  fs::create_directories(slurm / "logs");
  fs::create_directories(job.dir / "shards");
  std::string overrides;
  for (const std::string& o : job.overrides) overrides += " --set " + shellQuoted(o);
  const std::string total = std::to_string(job.shards);

  // Shard = SHARD_OFFSET + task index + 1: indices start at 0 in every array, so that none
  // exceeds array_max - 1 (Slurm's MaxArraySize bounds the index, not the count).
  writeScript(slurm / "shard.sbatch",
              head(job, "freefloat-mc-shard", "shard-%A_%a.out", job.time, job.cpus_per_task) +
                  "# One shard of the Monte Carlo campaign per array task (docs/cluster.md).\n"
                  "set -euo pipefail\n"
                  "shard=$(( ${SHARD_OFFSET:?submit.sh sets it} + SLURM_ARRAY_TASK_ID + 1 ))\n"
                  "exec " +
                  shellQuoted(job.freefloat.string()) + " campaign montecarlo " +
                  shellQuoted(job.file.string()) + overrides + " --shard \"$shard/" + total +
                  "\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\" --quiet --out " +
                  shellQuoted((job.dir / "shards").string()) + "/\"$(printf '%05d' \"$shard\")\"\n");
  writeScript(slurm / "merge.sbatch",
              head(job, "freefloat-mc-merge", "merge-%j.out", "00:30:00", 1) +
                  "# Joins the shards into the campaign's report once every array ended well (afterok).\n"
                  "set -euo pipefail\n"
                  "exec " +
                  shellQuoted(job.freefloat.string()) + " campaign merge " +
                  shellQuoted((job.dir / "shards").string()) + "/*" + job.merge_options + " --out " +
                  shellQuoted((job.dir / "report").string()) + "\n");
  std::string submit = head(job, "freefloat-mc-submit", "submit-%j.out", "00:05:00", 1) +
                       "# Submits the shards' job arrays and the merge that waits for them: run as\n"
                       "# `sbatch submit.sh`, or `bash submit.sh` on a login node.\n"
                       "set -euo pipefail\n"
                       "cd " +
                       shellQuoted(slurm.string()) + "\nids=()\n";
  for (const auto& [first, count] : slurmArrays(job.shards, job.array_max)) {
    std::string array = "0-" + std::to_string(count - 1);
    if (job.throttle > 0) array += "%" + std::to_string(job.throttle);
    submit += "id=$(sbatch --parsable --array=" + array +
              " --export=ALL,SHARD_OFFSET=" + std::to_string(first - 1) +
              " shard.sbatch)\nids+=(\"${id%%;*}\")\n";
  }
  submit +=
      "dependency=$(IFS=:; echo \"${ids[*]}\")\n"
      "merge=$(sbatch --parsable --dependency=afterok:\"$dependency\" --kill-on-invalid-dep=yes "
      "merge.sbatch)\n"
      "echo \"shard arrays ${ids[*]}, merge ${merge%%;*}: the report will be in " +
      (job.dir / "report").string() + "\"\n";
  writeScript(slurm / "submit.sh", submit);
  return "sbatch " + shellQuoted((slurm / "submit.sh").string());
}

}  // namespace freefloat::apps
