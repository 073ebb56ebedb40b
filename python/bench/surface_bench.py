# SPDX-License-Identifier: MIT
"""Surfaces and gridded data from Python, SciPy and splinekit in one run (interleaved, best of
`repeat`): a bicubic spline on a 100 x 100 grid of values (RectBivariateSpline, s = 0)
evaluated at 10^6 random points (ev) and on a 1000 x 1000 grid; RegularGridInterpolator
cubic at 10^4 points in 3-D. Prints times, ratios and the largest difference.
Run with the installed package: python surface_bench.py [--repeat N]."""

import argparse
import os
import platform
import time

import numpy as np
import scipy.interpolate as si

import splinekit as sk


def best(f, repeat):
    t, r = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        r = f()
        t.append(time.perf_counter() - t0)
    return min(t), r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--points", type=int, default=10**6)
    ap.add_argument("--grid", type=int, default=1000)
    a = ap.parse_args()
    rng = np.random.default_rng(7)
    print(f"# {platform.processor() or platform.machine()}, load {os.getloadavg()}")
    x, y = np.sort(rng.uniform(0, 10, 100)), np.sort(rng.uniform(0, 5, 100))
    z = np.sin(x)[:, None] * np.cos(y)[None, :] + rng.uniform(-0.1, 0.1, (100, 100))
    rows = []

    def pair(name, f_sp, f_sk):
        ts, tk = [], []
        for _ in range(a.repeat):  # interleaved: the load changes both alike
            ts.append(best(f_sp, 1)[0])
            tk.append(best(f_sk, 1)[0])
        a_, b_ = f_sp(), f_sk()
        if hasattr(a_, "get_coeffs"):  # a build: compare the coefficients
            a_, b_ = a_.get_coeffs(), b_.get_coeffs()
        diff = np.abs(np.asarray(a_) - np.asarray(b_)).max()
        rows.append((name, min(ts), min(tk), min(ts) / min(tk), diff))

    pair("RectBivariateSpline build 100x100",
         lambda: si.RectBivariateSpline(x, y, z), lambda: sk.RectBivariateSpline(x, y, z))
    pair_sp, pair_sk = si.RectBivariateSpline(x, y, z), sk.RectBivariateSpline(x, y, z)
    px, py = rng.uniform(0, 10, a.points), rng.uniform(0, 5, a.points)
    px, py = np.clip(px, x[0], x[-1]), np.clip(py, y[0], y[-1])
    pair(f"ev at {a.points} random points", lambda: pair_sp.ev(px, py),
         lambda: pair_sk.ev(px, py))
    gx, gy = np.linspace(x[0], x[-1], a.grid), np.linspace(y[0], y[-1], a.grid)
    pair(f"grid {a.grid}x{a.grid}", lambda: pair_sp(gx, gy), lambda: pair_sk(gx, gy))
    surf = pair_sk.to_grid_spline().to_surface()
    pair(f"surface (x, y, z) at {a.points} points vs ev",
         lambda: pair_sp.ev(px, py), lambda: surf(px, py)[:, 2])
    g3 = [np.linspace(0, 1, 20)] * 3
    v3 = rng.uniform(-1, 1, (20, 20, 20))
    xi = rng.uniform(0, 1, (10**4, 3))
    r_sp = si.RegularGridInterpolator(g3, v3, method="cubic")
    r_sk = sk.RegularGridInterpolator(g3, v3, method="cubic")
    pair("RegularGridInterpolator cubic 20^3 at 1e4 points (incl. build)",
         lambda: si.RegularGridInterpolator(g3, v3, method="cubic")(xi),
         lambda: sk.RegularGridInterpolator(g3, v3, method="cubic")(xi))
    pair("RegularGridInterpolator cubic 20^3 at 1e4 points (built)", lambda: r_sp(xi),
         lambda: r_sk(xi))
    print(f"{'case':62s} {'scipy s':>10s} {'splinekit s':>12s} {'ratio':>7s} {'max diff':>9s}")
    for name, ts, tk, ratio, d in rows:
        print(f"{name:62s} {ts:10.4f} {tk:12.4f} {ratio:7.1f} {d:9.1e}")


if __name__ == "__main__":
    main()
