#!/usr/bin/env bash
# The cluster round trip (docs/cluster.md): a small Monte Carlo campaign run locally, then the
# same campaign written as a Slurm job (`--slurm`: shards in job arrays split at --array-max,
# and a merge after them) and submitted to a real single-node Slurm (scripts/slurm-local.sh),
# waited for, and its merged report compared with the local one, file by file.
#
#   scripts/check-slurm-roundtrip.sh [BUILD_DIR]     # default build/release
#
# Exit 0 when the reports are equal, or when Slurm cannot run on this machine (the reason is
# printed: `slurm-local.sh start` exits 77); 1 otherwise, with the jobs' logs.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
freefloat=$PWD/$build/apps/freefloat
work=$(mktemp -d /tmp/freefloat-slurm-check.XXXXXX)
chmod 755 "$work"   # munged wants every directory above its socket searchable
export FREEFLOAT_SLURM_DIR=$work/slurm-state

if ! started=$(bash scripts/slurm-local.sh start); then
  status=$?
  if [ "$status" -eq 77 ]; then
    echo "check-slurm-roundtrip: SKIPPED: ${started##*SKIP: }"
    rm -rf "$work"
    exit 0
  fi
  echo "$started"
  exit "$status"
fi
eval "$(grep '^export SLURM_CONF=' <<<"$started")"
cleanup() {
  bash scripts/slurm-local.sh stop >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

# 7 runs of 0.3 s in 4 shards, arrays of at most 3 tasks (two arrays), 2 tasks at a time.
campaign=(campaign montecarlo experiments/planar_montecarlo.yaml --set runs=7 --set overrides.duration=0.3)
"$freefloat" "${campaign[@]}" --quiet --jobs 2 --out "$work/local" >/dev/null
submit=$("$freefloat" "${campaign[@]}" --slurm --shards 4 --array-max 3 --throttle 2 --partition debug \
  --time 00:10:00 --out "$work/job" | tail -n 1)
echo "check-slurm-roundtrip: $submit"
grep -q -- '--array=0-2%2' "$work/job/slurm/submit.sh"
grep -q -- '--array=0-0%2' "$work/job/slurm/submit.sh"
submit_job=$(eval "${submit/sbatch/sbatch --parsable}")
submit_job=${submit_job%%;*}

# Wait for the submit job's log to name the merge job, then for the merge job to end.
state_of() { squeue -h -j "$1" -t all -o %T 2>/dev/null | head -n 1; }
deadline=$((SECONDS + 300))
merge=""
while :; do
  log=$(cat "$work"/job/slurm/logs/submit-*.out 2>/dev/null || true)
  if [ -z "$merge" ] && [[ $log =~ merge\ ([0-9]+) ]]; then merge=${BASH_REMATCH[1]}; fi
  if [ -n "$merge" ]; then
    case $(state_of "$merge") in
      COMPLETED) break ;;
      FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE)
        echo "check-slurm-roundtrip: the merge job $merge ended $(state_of "$merge")"
        tail -n 20 "$work"/job/slurm/logs/*.out
        exit 1
        ;;
    esac
  elif [[ $(state_of "$submit_job") =~ FAILED|CANCELLED ]]; then
    echo "check-slurm-roundtrip: the submit job failed"
    tail -n 20 "$work"/job/slurm/logs/*.out
    exit 1
  fi
  if [ $SECONDS -ge $deadline ]; then
    echo "check-slurm-roundtrip: timed out; jobs:"
    squeue -t all
    tail -n 20 "$work"/job/slurm/logs/*.out
    exit 1
  fi
  sleep 0.5
done

# The merged report is the local one: every file the same bytes (figures drawn by the same
# gnuplot from the same data; both reports hold them).
diff -r "$work/local" "$work/job/report"
echo "check-slurm-roundtrip: the Slurm job's merged report equals the local run ($(ls "$work"/job/shards | wc -l) shards, $(find "$work/local" -type f | wc -l) files)"
