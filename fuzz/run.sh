#!/usr/bin/env bash
# Runs every libFuzzer target for a bounded time on its committed seed corpus (copied to a
# scratch directory first, so the committed corpus only changes when someone merges on
# purpose). Fails on any crash, hang (-timeout), out-of-memory, sanitizer report or contract
# violation (a target abort()s when accepted input gives a non-finite value or a wrong
# exception type escapes). Prints one line per target: executions and corpus sizes.
#   FUZZ_SECONDS   seconds per target (default 30; 8 targets on 2 cores: about 2 minutes)
#   FUZZ_JOBS      targets run at once (default 2)
#   FUZZ_SEED      libFuzzer's -seed for every target (default 1: a run is reproducible, and a
#                  clean run of a commit predicts CI's; 0 draws a random seed, for runs by hand
#                  that explore: `FUZZ_SEED=0 FUZZ_SECONDS=600 fuzz/run.sh`)
#   SPLINEKIT_FUZZ_TOLERATE  known-bug ids to skip (docs/robustness.md); unset in CI
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/build/fuzz/bin
seconds=${FUZZ_SECONDS:-30}
jobs=${FUZZ_JOBS:-2}
seed=${FUZZ_SEED:-1}
(cd "$root" && cmake --preset fuzz >/dev/null && cmake --build --preset fuzz) || exit 1
work=$(mktemp -d /tmp/splinekit-fuzz.XXXXXX)
targets=(fuzz_document fuzz_points fuzz_construct fuzz_eval fuzz_gltf fuzz_step fuzz_iges fuzz_dxf
  fuzz_svg)
run_one() {
  local t=$1
  mkdir -p "$work/$t/corpus" "$work/$t/artifacts"
  cp "$root/fuzz/corpus/$t"/* "$work/$t/corpus/" 2>/dev/null || true
  local seeds
  seeds=$(ls "$root/fuzz/corpus/$t" | wc -l)
  "$out/$t" -seed="$seed" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
    -print_final_stats=1 -artifact_prefix="$work/$t/artifacts/" "$work/$t/corpus" \
    >"$work/$t/log" 2>&1
  local rc=$?
  local execs
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$t/log" | grep -o '[0-9]*$')
  local found
  found=$(ls "$work/$t/artifacts" | wc -l)
  echo "fuzz: $t: exit $rc, ${execs:-0} executions in ${seconds}s (-seed=$seed), seed corpus $seeds," \
       "corpus now $(ls "$work/$t/corpus" | wc -l), findings $found" >"$work/$t/summary"
  if [[ $rc -ne 0 || $found -ne 0 ]]; then
    {
      echo "---- $t failed; last lines of its log ($work/$t/log):"
      grep -E 'VIOLATION|ERROR|SUMMARY|runtime error|unexpected|Test unit written' "$work/$t/log" | head -20
      echo "---- reproduce: $out/$t $work/$t/artifacts/<file>"
    } >>"$work/$t/summary"
    return 1
  fi
}
status=0
pids=()
running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  running=$((running + 1))
  if [[ $running -ge $jobs ]]; then
    wait -n || status=1
    running=$((running - 1))
  fi
done
while [[ $running -gt 0 ]]; do
  wait -n || status=1
  running=$((running - 1))
done
for t in "${targets[@]}"; do cat "$work/$t/summary"; done
if [[ $status -ne 0 ]]; then
  echo "fuzz: FAILED (logs and inputs kept in $work)"
  exit 1
fi
rm -rf "$work"
echo "fuzz: all ${#targets[@]} targets clean"
