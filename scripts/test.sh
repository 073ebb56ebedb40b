#!/usr/bin/env bash
# The whole test suite, one timed phase after another; fails on the first failure and prints
# the phase table (wall and CPU seconds) at the end of every run, failed or not:
#   setup        scripts/setup.sh (Debian packages, only what is missing)
#   format       clang-format --check over every C++ file
#   ci           GCC 12 release build, warnings are errors: every test, the CLI tests, the
#                package consumers (ctest label "package"), the benchmarks and examples built
#   asan         Clang 14 debug build with ASan + UBSan, warnings are errors: every test again
#                (this is also the CI's Clang build)
#   tsan         ThreadSanitizer run of concurrent const evaluation (GCC, the tsan preset)
#   fuzz         every libFuzzer target for FUZZ_SECONDS (default 30) on its seed corpus
#   python, web  scripts/test-python.sh and scripts/test-web.sh, when they exist
# JOBS (default: nproc) sets the parallelism; SPLINEKIT_PHASES="ci tsan" runs only those
# phases (setup always runs). docs/ci.md has the measured times.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-$(nproc)}
export JOBS=$jobs

phase_rows=()
phase_name=
phase_t0=0
phase_c0=0
run_t0=$(date +%s.%N)
times_file=$(mktemp)
cpu_now=0
cpu_seconds() {  # cpu_now = user + sys of this shell's finished children (`times`, not forked)
  times >"$times_file"
  cpu_now=$(sed -n 2p "$times_file" | sed -E 's/([0-9]+)m([0-9.]+)s/\1 \2/g' |
    awk '{printf "%.1f", $1 * 60 + $2 + $3 * 60 + $4}')
}
phase_end() {  # status
  [[ -n $phase_name ]] || return 0
  local t1 c1
  t1=$(date +%s.%N)
  cpu_seconds
  c1=$cpu_now
  phase_rows+=("$(awk -v n="$phase_name" -v s="$1" -v a="$t1" -v b="$phase_t0" -v c="$c1" \
    -v d="$phase_c0" \
    'BEGIN { printf "%-11s %7.0f %8.0f  %s", n, a - b, c - d, s }')")
  phase_name=
}
phase() {  # name: starts a phase (ending the previous one)
  phase_end ok
  phase_name=$1
  phase_t0=$(date +%s.%N)
  cpu_seconds
  phase_c0=$cpu_now
  echo "== $1"
}
summary() {
  local rc=$?
  phase_end "$([[ $rc -eq 0 ]] && echo ok || echo "FAILED (exit $rc)")"
  echo
  local cpu
  cpu="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), family $(grep -m1 \
    'cpu family' /proc/cpuinfo | cut -d: -f2 | tr -d ' '), $(nproc) cores"
  echo "phase        wall s    CPU s  status   ($cpu)"
  local r
  for r in "${phase_rows[@]}"; do echo "$r"; done
  awk -v a="$(date +%s.%N)" -v b="$run_t0" 'BEGIN { printf "%-11s %7.0f\n", "total", a - b }'
  rm -f "$times_file"
  if [[ $rc -eq 0 ]]; then echo "all tests passed"; fi
}
trap summary EXIT
wanted() { [[ -z ${SPLINEKIT_PHASES:-} || " $SPLINEKIT_PHASES " == *" $1 "* ]]; }

phase setup
bash scripts/setup.sh
# ccache keys on relative paths below the checkout, so a clone in another folder hits the
# cache that an earlier run on this machine filled
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}

if wanted format; then
  phase format
  bash scripts/format.sh --check
fi

for preset in ci asan; do
  wanted $preset || continue
  phase $preset:build
  cmake --preset $preset >/dev/null
  cmake --build --preset $preset -j "$jobs"
  phase $preset:test
  ctest --preset $preset -j "$jobs"
done

if wanted tsan; then
  phase tsan
  bash scripts/setup-fuzz.sh
  bash scripts/tsan.sh
fi

if wanted fuzz; then
  phase fuzz
  bash scripts/setup-fuzz.sh
  bash fuzz/run.sh
fi

# Other suites plug in here: each script runs its own build and tests, as one phase.
for suite in python web; do
  if [[ -f scripts/test-$suite.sh ]] && wanted $suite; then
    phase $suite
    bash scripts/test-$suite.sh
  fi
done
phase_end ok
