#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""A bicubic on a 100 x 100 grid evaluated at 10^6 random points and on a 1000 x 1000 grid:
splinekit's grid_spline (bench/grid_eval.cpp: eval() and grid()) against SciPy 1.10's
RectBivariateSpline(kx=ky=3, s=0) .ev() and __call__(grid=True) - the same spline (the
reference test checks knots and coefficients). Interleaved: each repetition times SciPy, then
the splinekit program (process CPU time, measured inside each), so the ratios are taken under
the same load. Checksums of both are compared. Prints JSON lines and a summary;
docs/benchmarks.md ("Gridded data") records a run.

  /usr/bin/python3 bench/grid_scipy.py build/ci/bench/splinekit_grid_eval [--reps 5]
"""
import argparse
import json
import os
import platform
import statistics
import subprocess
import tempfile
import time

import numpy as np
import scipy
from scipy.interpolate import RectBivariateSpline


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--points", type=int, default=10**6)
    ap.add_argument("--grid", type=int, default=1000)
    a = ap.parse_args()
    m = 100
    x = np.arange(m) / (m - 1)
    X, Y = np.meshgrid(x, x, indexing="ij")
    z = np.sin(3 * X) * np.cos(2 * Y) + X * Y
    t = time.process_time()
    r = RectBivariateSpline(x, x, z, kx=3, ky=3, s=0)
    build = time.process_time() - t
    rng = np.random.default_rng(16)
    p = rng.uniform(0, 1, (a.points, 2))
    g = np.arange(a.grid) / (a.grid - 1)
    ratios_p, ratios_g = [], []
    with tempfile.TemporaryDirectory() as tmp:
        f = os.path.join(tmp, "points.f64")
        p.astype(np.float64).tofile(f)
        for rep in range(a.reps):
            # warm: the best of 3 consecutive calls on each side, so that neither pays the
            # first touch of its 8 MB output (measured: 10x the contraction itself here)
            sp_, sg_ = [], []
            for _ in range(3):
                t0 = time.process_time()
                vp = r.ev(p[:, 0], p[:, 1])
                t1 = time.process_time()
                vg = r(g, g, grid=True)
                t2 = time.process_time()
                sp_.append(t1 - t0)
                sg_.append(t2 - t1)
            out = subprocess.run([a.binary, f, str(a.grid), "3"], check=True, capture_output=True,
                                 text=True).stdout
            runs = [json.loads(x) for x in out.strip().split("\n")]
            sk = dict(runs[-1], points=min(x["points"] for x in runs),
                      grid=min(x["grid"] for x in runs))
            t0, t1, t2 = 0.0, min(sp_), min(sp_) + min(sg_)
            assert abs(sk["sum_points"] - vp.sum()) <= 1e-9 * abs(vp).sum(), (sk, vp.sum())
            assert abs(sk["sum_grid"] - vg.sum()) <= 1e-9 * abs(vg).sum(), (sk, vg.sum())
            line = {"rep": rep, "scipy_points": t1 - t0, "scipy_grid": t2 - t1,
                    "splinekit_points": sk["points"], "splinekit_grid": sk["grid"],
                    "scipy_build": build, "splinekit_build": sk["build"]}
            ratios_p.append((t1 - t0) / sk["points"])
            ratios_g.append((t2 - t1) / sk["grid"])
            print(json.dumps(line))
    print(json.dumps({"summary": True, "cpu": platform.processor() or platform.machine(),
                      "load": os.getloadavg(), "scipy": scipy.__version__,
                      "points": a.points, "grid": a.grid,
                      "ratio_points_median": statistics.median(ratios_p),
                      "ratio_grid_median": statistics.median(ratios_g)}))


if __name__ == "__main__":
    main()
