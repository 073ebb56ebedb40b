#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""splrep at N = 10^5: splinekit.splrep (fit_auto.hpp through the Python module) against
scipy.interpolate.splrep (FITPACK) in one process, interleaved: each repetition times both on
the same data, so that the ratio is measured under the same load. Prints one JSON line per
case and a summary; docs/benchmarks.md ("Smoothing fit with automatic knots") records a run.

  build/python-venv/bin/python bench/fit_auto_splrep.py [--reps 7]
"""
import argparse
import json
import platform
import statistics
import time

import numpy as np
import scipy
import scipy.interpolate as si

import splinekit as sk


def cases(rng, m):
    x = np.linspace(0, 10, m)
    for name, sigma, k in [("sin+noise 0.1, k=3", 0.1, 3), ("sin+noise 0.01, k=3", 0.01, 3),
                           ("sin+noise 0.1, k=5", 0.1, 5)]:
        y = np.sin(x) + 0.5 * np.sin(7 * x) + rng.normal(0, sigma, m)
        yield name, x, y, k, m * sigma ** 2


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=7)
    ap.add_argument("-m", type=int, default=100_000)
    a = ap.parse_args()
    rng = np.random.default_rng(20261222)
    print(json.dumps({"cpu": platform.processor() or platform.machine(),
                      "scipy": scipy.__version__, "m": a.m, "reps": a.reps}))
    for name, x, y, k, s in cases(rng, a.m):
        ts, tk = [], []
        for _ in range(a.reps):
            t0 = time.perf_counter()
            ref = si.splrep(x, y, k=k, s=s)
            t1 = time.perf_counter()
            got = sk.splrep(x, y, k=k, s=s)
            t2 = time.perf_counter()
            ts.append(t1 - t0)
            tk.append(t2 - t1)
        same = len(ref[0]) == len(got[0]) and np.array_equal(ref[0], got[0])
        dc = float(np.abs(ref[1] - got[1]).max() / np.abs(ref[1]).max()) if same else None
        ms, mk = statistics.median(ts) * 1e3, statistics.median(tk) * 1e3
        print(json.dumps({"case": name, "knots": len(ref[0]), "same_knots": same,
                          "coef_rel_diff": dc, "scipy_ms": round(ms, 2),
                          "splinekit_ms": round(mk, 2), "ratio_scipy_over_splinekit":
                          round(ms / mk, 3)}))


if __name__ == "__main__":
    main()
