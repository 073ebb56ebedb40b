#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Roots of a 10^5-piece cubic spline: splinekit's PPoly.roots against SciPy's, in one run.

    build/python-venv/bin/python python/bench/bench_roots.py [--pieces N] [--repeats R]

Both get the same piecewise cubic (SciPy's layout, built once, outside the timing): a cubic
spline through noisy samples of sin, so that about one piece in six holds a root. Each repeat
times SciPy and splinekit back to back (interleaved, so that load on a shared machine hits
both alike) and the medians and their ratio are printed with the machine's load. Both search
the domain only (extrapolate=False) and report a root at a breakpoint once.
"""

import argparse
import os
import platform
import statistics
import time

import numpy as np
import scipy.interpolate as si

import splinekit as sk


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pieces", type=int, default=100_000)
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    rng = np.random.default_rng(20261221)
    x = np.linspace(0.0, 3000.0, args.pieces + 1)
    y = np.sin(x) + 0.3 * rng.standard_normal(x.size)
    theirs = si.CubicSpline(x, y)
    ours = sk.PPoly(theirs.c, theirs.x)
    want = theirs.roots(extrapolate=False)
    got = ours.roots(extrapolate=False)
    # the same roots: both counts and positions (SciPy's eigenvalues to ~1e-10 of a piece)
    agree = got.shape == want.shape and np.max(np.abs(got - want), initial=0.0) < 1e-8
    ts, tk = [], []
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        theirs.roots(extrapolate=False)
        t1 = time.perf_counter()
        ours.roots(extrapolate=False)
        t2 = time.perf_counter()
        ts.append(t1 - t0)
        tk.append(t2 - t1)
    ms, mk = statistics.median(ts), statistics.median(tk)
    print(f"machine: {platform.processor() or platform.machine()}, load {os.getloadavg()}")
    print(f"{args.pieces} pieces, {want.size} roots (SciPy), {got.size} (splinekit), "
          f"same roots: {agree}")
    print(f"SciPy PPoly.roots     median {ms * 1e3:9.2f} ms")
    print(f"splinekit PPoly.roots median {mk * 1e3:9.2f} ms")
    print(f"ratio SciPy / splinekit: {ms / mk:.1f}x")


if __name__ == "__main__":
    main()
