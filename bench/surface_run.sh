#!/bin/sh
# SPDX-License-Identifier: MIT
# The surface benchmark of docs/benchmarks.md ("Surfaces"), the peers interleaved: ROUNDS
# times splinekit_surface_compare (splinekit and OpenCASCADE in one process), then SciPy
# (bench/surface_scipy.py) on the same surface. Extra binaries (an older build, a default
# build without -march=native run with SPLINEKIT_ISA=v3 ...) are given as NAME=COMMAND.
#   sh bench/surface_run.sh BUILD_BIN_DIR [ROUNDS] [NAME=COMMAND ...]
set -e
bin=$1
rounds=${2:-3}
shift 2 || shift $#
here=$(dirname "$0")
dump=$(mktemp)
trap 'rm -f "$dump"' EXIT
uptime
r=1
while [ "$r" -le "$rounds" ]; do
  echo "== round $r"
  "$bin/splinekit_surface_compare" --reps 3 --dump "$dump" | sed 's/^/new /'
  for extra in "$@"; do
    name=${extra%%=*}
    sh -c "${extra#*=} --reps 3" | sed "s/^/$name /"
  done
  /usr/bin/python3 "$here/surface_scipy.py" "$dump" 3 | sed 's/^/scipy /'
  r=$((r + 1))
done
uptime
