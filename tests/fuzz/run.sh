#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz, each for SECONDS, JOBS at a time, at the lowest
# priority. Seeds and every crash found so far (tests/fuzz/corpus/<target>/, read-only here) are
# run first, so a crash found once stays a regression test; inputs the fuzzer finds go to
# WORK/corpus/<target>, crashes to WORK/crashes/<target>/. Prints one line per target
# (executions, coverage, features, corpus, crashes) and exits 1 if any target crashed.
#
#   tests/fuzz/run.sh FUZZ_BIN_DIR SECONDS [WORK] [TARGET...]     (JOBS=2 by default)
# e.g. tests/fuzz/run.sh build-fuzz/fuzz 1800 /tmp/rk-fuzz      (the 30-minute run)
#      tests/fuzz/run.sh build-asan/fuzz 60                      (CI: tools/test.sh, in its ASan tree)
set -uo pipefail
bin=${1:?usage: run.sh FUZZ_BIN_DIR SECONDS [WORK] [TARGET...]}
seconds=${2:?usage: run.sh FUZZ_BIN_DIR SECONDS [WORK] [TARGET...]}
work=${3:-$(mktemp -d /tmp/rk-fuzz.XXXXXX)}
shift $(($# < 3 ? $# : 3))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(gltf obj image raster cli env env_cache)
jobs=${JOBS:-2}
seeds=$(cd "$(dirname "$0")" && pwd)/corpus
mkdir -p "$work"

run_one() {
  local t=$1
  mkdir -p "$work/corpus/$t" "$work/crashes/$t"
  # -timeout: an input taking longer is a hang; -rss_limit_mb: above it is a memory bug.
  nice -n 19 "$bin/fuzz_$t" -max_total_time="$seconds" -print_final_stats=1 -timeout=20 -rss_limit_mb=2560 \
    -artifact_prefix="$work/crashes/$t/" "$work/corpus/$t" "$seeds/$t" >"$work/$t.log" 2>&1
}

running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
done
wait

status=0
for t in "${targets[@]}"; do
  log=$work/$t.log
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' <<<"$last" | grep -o '[0-9]*')
  ft=$(grep -o 'ft: [0-9]*' <<<"$last" | grep -o '[0-9]*')
  corp=$(grep -o 'corp: [0-9]*' <<<"$last" | grep -o '[0-9]*')
  # crash-, leak-, timeout- and oom- files are failures; slow-unit- files only name the slowest
  # inputs (on a loaded machine, any input can be slow once).
  crashes=$(find "$work/crashes/$t" -type f ! -name 'slow-unit-*' | wc -l)
  slow=$(find "$work/crashes/$t" -type f -name 'slow-unit-*' | wc -l)
  echo "fuzz_$t: ${execs:-?} executions in ${seconds} s, cov ${cov:-?}, ft ${ft:-?}, corpus ${corp:-?}, crashes $crashes, slow units $slow (log $log)"
  if [ "$crashes" -gt 0 ] || grep -qE 'ERROR: (AddressSanitizer|libFuzzer|LeakSanitizer)|runtime error:' "$log"; then
    status=1
    echo "  FAILED: see $log and $work/crashes/$t/"
  fi
done
exit $status
