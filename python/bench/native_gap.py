# SPDX-License-Identifier: MIT
"""Portable against -march=native: run once with each build of the package on the path,
label first (python native_gap.py portable|native); docs/python.md has the figures."""
import sys, time, numpy as np
import splinekit as sk
rng = np.random.default_rng(1)
n = 10**6
x = np.cumsum(rng.uniform(0.5, 1.5, n)); y = np.sin(x * 0.01)
u = rng.uniform(x[0], x[-1], n)
us = np.sort(u)
t = np.r_[[0.0] * 6, np.sort(rng.uniform(0, 1, 1000)), [1.0] * 6]
c = rng.normal(size=t.size - 6)
def best(f, r=5):
    m = 1e9
    for _ in range(r):
        t0 = time.perf_counter(); f(); m = min(m, time.perf_counter() - t0)
    return m * 1e3
cs = sk.CubicSpline(x, y); cs(u[:1])
b = sk.BSpline(t, c, 5); b(u[:1] * 0)
ub = (u - x[0]) / (x[-1] - x[0])
res = {
 "CubicSpline 1e6 build": best(lambda: sk.CubicSpline(x, y), 3),
 "CubicSpline eval 1e6 random": best(lambda: cs(u)),
 "CubicSpline eval 1e6 sorted": best(lambda: cs(us)),
 "BSpline k=5 eval 1e6 random": best(lambda: b(ub)),
 "make_interp_spline k=3 1e5 build": best(lambda: sk.make_interp_spline(x[:10**5], y[:10**5]), 3),
}
for k, v in res.items(): print(f"{sys.argv[1]}\t{k}\t{v:.2f} ms", flush=True)
