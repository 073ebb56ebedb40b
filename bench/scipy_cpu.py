#!/usr/bin/python3
"""SciPy's cases of the shared harness (../shared/bench/bench_scipy.py) timed by CPU time.

The harness times with time.perf_counter (wall clock); on a machine shared with other jobs
the process's CPU time (time.process_time: every thread) is the steadier figure, and the one
splinekit's lines report as "cpu". This runs the harness's own case functions with that clock
and adds "clock":"process_time" to each line. Usage (docs/benchmarks.md, "Issue 18 targets"):
    bench/scipy_cpu.py [--only SUBSTR]... [--reps R] [--shared DIR]
"""
import contextlib
import io
import json
import os
import sys
import time
import types

args = sys.argv[1:]
only, reps = [], 7
# the shared harness beside the project root (as scripts/bench.sh finds it), or --shared
shared = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "bench")
while args:
    a = args.pop(0)
    if a == "--only":
        only.append(args.pop(0))
    elif a == "--reps":
        reps = int(args.pop(0))
    elif a == "--shared":
        shared = args.pop(0)
    else:
        sys.exit(f"scipy_cpu.py: unknown argument {a}")
sys.path.insert(0, shared)
import bench_scipy as B  # noqa: E402  (the harness's module, from --shared)

B.time = types.SimpleNamespace(perf_counter=time.process_time)
B.ONLY, B.REPS = only, reps
buf = io.StringIO()
with contextlib.redirect_stdout(buf):
    B.w12()
    B.w3(False)
    B.w3(True)
    B.w5()
for line in buf.getvalue().splitlines():
    d = json.loads(line)
    d["clock"] = "process_time"
    print(json.dumps(d), flush=True)
