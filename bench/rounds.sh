#!/usr/bin/env bash
# Interleaved rounds of benchmark programs on a shared machine (docs/benchmarks.md, "Issue 18
# targets"): each round runs every configuration once, in an order rotated from round to
# round; each JSON line gets "config", "round" and "load" (the 1-minute load average when
# the line was written) added. A configuration is NAME=COMMAND
# (COMMAND may start with VAR=value assignments, e.g. SPLINEKIT_ISA=v3).
#   bench/rounds.sh OUT.jsonl ROUNDS 'v4=build/bench-default/bin/splinekit_peers --reps 5' ...
set -euo pipefail
out=$1 rounds=$2
shift 2
configs=("$@")
: >"$out"
for ((r = 1; r <= rounds; ++r)); do
  n=${#configs[@]}
  for ((j = 0; j < n; ++j)); do
    c=${configs[$(((j + r - 1) % n))]}
    name=${c%%=*} cmd=${c#*=}
    echo "round $r: $name ($(uptime | sed 's/.*load average: //'))" >&2
    env $cmd | /usr/bin/python3 -c '
import json, sys
for line in sys.stdin:
    line = line.strip()
    if line.startswith("{"):
        d = json.loads(line); d["config"] = sys.argv[1]; d["round"] = int(sys.argv[2])
        d["load"] = float(open("/proc/loadavg").read().split()[0])
        print(json.dumps(d), flush=True)' "$name" "$r" >>"$out"
  done
done
