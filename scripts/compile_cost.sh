#!/usr/bin/env bash
# Compile cost of each public header and of the umbrella: the CPU time (user + system) of
# `$CXX -O2 -c` on a translation unit that includes the header and nothing else (plus, for the
# umbrella, the same with one B-spline evaluated, as a user's program would). CPU time rather
# than wall time, as other jobs on a shared machine stretch the wall clock; each figure is the
# best of REPS runs. With the preprocessed size in lines, a load-independent measure of the
# fan-out.
# Usage: scripts/compile_cost.sh [header ...]   (default: every public header + the umbrella)
#   CXX=clang++ REPS=5 FLAGS="-O2 -march=native" scripts/compile_cost.sh
# Output: a Markdown table on stdout.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cxx=${CXX:-g++}
reps=${REPS:-3}
flags=${FLAGS:--O2}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

if [ "$#" -gt 0 ]; then
  headers=("$@")
else
  mapfile -t headers < <(cd "$root/include/splinekit" && ls ./*.hpp | sed 's|^\./||' | grep -v '^splinekit\.hpp$')
  headers+=(splinekit.hpp "splinekit.hpp+bspline")
fi

best_time() { # best CPU time in seconds of compiling $1, over $reps runs
  local src=$1 best="" t
  for _ in $(seq "$reps"); do
    # shellcheck disable=SC2086
    /usr/bin/time -f "%U %S" -o "$tmp/time" "$cxx" -std=c++20 $flags -I"$root/include" -c "$src" \
      -o "$tmp/out.o"
    t=$(awk '{print $1 + $2}' "$tmp/time")
    if [ -z "$best" ] || [ "$(echo "$t < $best" | bc)" = 1 ]; then best=$t; fi
  done
  printf '%.2f' "$best"
}

echo "| header | -O2 compile, CPU s | preprocessed lines |"
echo "|---|---:|---:|"
for h in "${headers[@]}"; do
  src="$tmp/tu.cpp"
  if [ "$h" = "splinekit.hpp+bspline" ]; then
    cat > "$src" <<'CPP'
#include <splinekit/splinekit.hpp>
#include <vector>
int main() {
  const splinekit::bspline<double> s(3, std::vector<double>{0, 0, 0, 0, 1, 1, 1, 1},
                                     std::vector<double>{0, 1, 2, 3}, 1);
  return s(0.5)[0] > 1.0 ? 0 : 1;
}
CPP
    name="splinekit.hpp + one B-spline evaluated"
  else
    printf '#include <splinekit/%s>\nint main() { return 0; }\n' "$h" > "$src"
    name=$h
  fi
  t=$(best_time "$src")
  # shellcheck disable=SC2086
  lines=$("$cxx" -std=c++20 $flags -I"$root/include" -E -P "$src" | wc -l)
  echo "| $name | $t | $lines |"
done
