#!/usr/bin/env bash
# Builds the `fuzz` preset (libFuzzer + ASan + UBSan, clang) and runs every fuzz target, all at
# once, for a bounded time on a copy of its seed corpus. Fails on any crash, sanitizer report, leak,
# timeout (a hang) or out-of-memory, and prints the reproducer.
#
#   FREEFLOAT_FUZZ_SECONDS   seconds per target (default 60)
#   FREEFLOAT_FUZZ_JOBS      parallel fuzzing processes per target (default 1)
#   FREEFLOAT_FUZZ_TARGETS   space-separated target names to run (default: every one built)
#
# Target NAME_fuzz reads seeds from fuzz/corpus/NAME/ (never written to: the run works on
# build/fuzz/corpus/NAME/, and findings go to build/fuzz/findings/NAME/).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${FREEFLOAT_FUZZ_SECONDS:-60}"
jobs="${FREEFLOAT_FUZZ_JOBS:-1}"
build=build/fuzz

cmake --preset fuzz
cmake --build --preset fuzz

if [ -n "${FREEFLOAT_FUZZ_TARGETS:-}" ]; then
  read -r -a targets <<<"$FREEFLOAT_FUZZ_TARGETS"
else
  targets=()
  for exe in "$build"/fuzz/*_fuzz; do
    [ -x "$exe" ] && targets+=("$(basename "$exe")")
  done
fi
if [ ${#targets[@]} -eq 0 ]; then
  echo "run-fuzzers: no fuzz target was built in $build/fuzz" >&2
  exit 1
fi

# A report aborts the input that caused it; leaks are findings too.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

# Every target at once, one process each (the machine's cores share them), then their verdicts.
pids=()
for target in "${targets[@]}"; do
  name="${target%_fuzz}"
  seeds="fuzz/corpus/$name"
  corpus="$build/corpus/$name"
  findings="$build/findings/$name"
  log="$build/logs/$name.log"
  if [ ! -d "$seeds" ]; then
    echo "run-fuzzers: $target has no seed directory $seeds" >&2
    exit 1
  fi
  rm -rf "$findings"
  mkdir -p "$corpus" "$findings" "$(dirname "$log")"
  cp -r "$seeds"/. "$corpus"/   # the working corpus keeps what earlier runs found, on top of the seeds

  printf -- '--- %s: %s s on %s (seeds %s)\n' "$target" "$seconds" "$corpus" "$seeds"
  # -timeout: an input that takes 5 s is a hang; -rss_limit_mb: runaway memory is a finding.
  # -max_len: the largest seed (the spatial testbed, 13 kB) with room to grow.
  options=(-max_total_time="$seconds" -max_len=32768 -timeout=5 -rss_limit_mb=2048 -print_final_stats=1
           -artifact_prefix="$findings/")
  if [ "$jobs" -gt 1 ]; then
    options+=(-fork="$jobs")  # each worker a process; a crash in one stops the run
  fi
  "$build/fuzz/$target" "$corpus" "${options[@]}" >"$log" 2>&1 &
  pids+=($!)
done

failed=()
for i in "${!targets[@]}"; do
  target="${targets[$i]}"
  name="${target%_fuzz}"
  findings="$build/findings/$name"
  log="$build/logs/$name.log"
  status=0
  wait "${pids[$i]}" || status=$?
  printf '\n--- %s\n' "$target"
  grep -E '^#[0-9]+.*DONE|^stat::|^Done [0-9]+ runs|INFO: fuzzed for' "$log" | tail -n 8 || true

  artifacts=("$findings"/*)
  if [ "$status" -ne 0 ] || [ -e "${artifacts[0]}" ]; then
    echo "run-fuzzers: $target FAILED (exit $status); the report:" >&2
    grep -E -A 30 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|ALARM|out-of-memory' "$log" \
      | head -n 60 >&2 || tail -n 40 "$log" >&2
    for a in "${artifacts[@]}"; do
      [ -e "$a" ] && echo "run-fuzzers: reproduce with: $build/fuzz/$target $a" >&2
    done
    echo "run-fuzzers: full log: $log" >&2
    failed+=("$target")
  fi
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "run-fuzzers: findings in ${failed[*]}" >&2
  exit 1
fi
echo "run-fuzzers: ${#targets[@]} target(s), $seconds s each, no findings"
