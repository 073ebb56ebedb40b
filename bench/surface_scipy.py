#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""SciPy's side of the surface benchmark (docs/benchmarks.md, "Surfaces").

  surface_scipy.py SURFACE.json [REPS]

SURFACE.json: written by `splinekit_surface_compare --dump FILE` (a bicubic 100 x 100 net,
its knots and three coordinate nets). SciPy's tensor splines are scalar, so each coordinate
is one RectBivariateSpline (tck set to the coordinate's coefficients; its __call__ on the
1000 x 1000 grid and .ev at 10^6 random pairs) and the 3-D point costs three calls: the time
reported is the sum of the three (process CPU time). Prints JSON lines like the C++ side,
the best of REPS.
"""
import json
import sys
import time

import numpy as np
from scipy.interpolate import RectBivariateSpline


def spline(knots, coef, k):
    s = RectBivariateSpline.__new__(RectBivariateSpline)
    s.tck = (knots, knots, coef)
    s.degrees = (k, k)
    return s


def main():
    doc = json.load(open(sys.argv[1]))
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    k, n = doc["degree"], doc["n"]
    t = np.array(doc["knots"])
    cp = np.array(doc["control_points"]).reshape(n, n, 3)
    coords = [spline(t, np.ascontiguousarray(cp[:, :, c]).ravel(), k) for c in range(3)]
    u0, v0 = doc["check"][0], doc["check"][1]
    got = [float(s.ev(u0, v0)) for s in coords]
    assert np.allclose(got, doc["check"][2:], rtol=1e-12, atol=1e-12), (got, doc["check"])
    rng = np.random.default_rng(16)
    u, v = rng.random(10**6), rng.random(10**6)
    g = np.linspace(0, 1, 1000)
    best_ev, best_grid = 1e300, 1e300
    for _ in range(reps):
        t0 = time.process_time()
        for s in coords:
            s.ev(u, v)
        best_ev = min(best_ev, time.process_time() - t0)
        t0 = time.process_time()
        for s in coords:
            s(g, g)
        best_grid = min(best_grid, time.process_time() - t0)
    print(json.dumps({"case": "scattered 1e6", "scipy_ev_3_coordinates_s": round(best_ev, 4)}))
    print(json.dumps({"case": "grid 1000x1000", "scipy_call_3_coordinates_s": round(best_grid, 4)}))


if __name__ == "__main__":
    main()
