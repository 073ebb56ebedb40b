#!/usr/bin/env bash
# Runs every benchmark and writes the results to bench/results/ (JSON lines):
#   peers.jsonl    splinekit + Eigen/GSL/Boost/ALGLIB/GLM round-robin in one process
#   scipy.jsonl    SciPy (/usr/bin/python3, the shared harness's bench_scipy.py when present)
#   limits.jsonl   machine limits (the shared harness's limits program when present)
#   scaling.jsonl  splinekit scaling in n, M, N and threads (scaling.md: tables; SVG plot)
#   kernels.json   Google Benchmark kernels
# Usage: scripts/bench.sh [--workload W]...   (REPS=3 for a quicker run; SPLINEKIT_SHARED_BENCH=DIR
# names the shared harness when it is not ../shared/bench)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build/bench}
out=${OUT_DIR:-$root/bench/results}
"$root/scripts/setup-bench.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSPLINEKIT_BUILD_BENCHMARKS=ON \
  -DSPLINEKIT_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j2 --target splinekit_workloads splinekit_peers splinekit_scaling splinekit_kernels
mkdir -p "$out"
bin="$build/bin"
echo "generator check vs the shared harness's workloads.py" >&2
# The shared harness beside the project (../shared/bench); from a git worktree, beside the main
# checkout; or wherever SPLINEKIT_SHARED_BENCH says.
shared=${SPLINEKIT_SHARED_BENCH:-$root/../shared/bench}
if [ ! -d "$shared" ] && common=$(git -C "$root" rev-parse --path-format=absolute --git-common-dir 2>/dev/null); then
  shared="$(dirname "$common")/../shared/bench"
fi
if [ -f "$shared/workloads.py" ]; then
  diff <("$bin/splinekit_workloads" --gencheck) <(cd "$shared" && /usr/bin/python3 workloads.py) >&2
fi
"$bin/splinekit_peers" "$@" | tee "$out/peers.jsonl"
if [ -f "$shared/bench_scipy.py" ]; then
  args=(); for a in "$@"; do [ "$a" = --workload ] && args+=(--only) || args+=("$a"); done
  (cd "$shared" && /usr/bin/python3 bench_scipy.py "${args[@]}") | tee "$out/scipy.jsonl"
fi
if [ "$#" -eq 0 ]; then
  if [ -f "$shared/limits.cpp" ]; then
    g++ -O2 -march=native -o "$build/limits" "$shared/limits.cpp" && "$build/limits" | tee "$out/limits.jsonl"
  fi
  "$bin/splinekit_scaling" | tee "$out/scaling.jsonl"
  # tables (stdout) and the SVG plot of docs/benchmarks.md
  /usr/bin/python3 "$root/bench/plot_scaling.py" "$out/scaling.jsonl" \
    "${SVG_OUT:-$root/docs/benchmarks-scaling.svg}" > "$out/scaling.md"
  "$bin/splinekit_kernels" --benchmark_format=json --benchmark_out="$out/kernels.json" >/dev/null
fi
