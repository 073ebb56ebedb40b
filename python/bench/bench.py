# SPDX-License-Identifier: MIT
"""SciPy and splinekit on the same inputs in one run: build and evaluation times (best of
`repeat`), their ratio, and the largest difference of the values. Run with the installed
package: python bench.py [--repeat N] [--threads T]."""

import argparse
import platform
import time

import numpy as np
import scipy.interpolate as si

import splinekit as sk


def best(f, repeat):
    t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        r = f()
        t.append(time.perf_counter() - t0)
    return min(t), r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--threads", type=int, default=1)
    a = ap.parse_args()
    rng = np.random.default_rng(12345)
    rows = []

    def case(name, build_sp, build_sk, n_eval, sort=False):
        tb_sp, s_sp = best(build_sp, a.repeat)
        tb_sk, s_sk = best(build_sk, a.repeat)
        lo, hi = s_sk.domain
        u = rng.uniform(lo, hi, n_eval)
        if sort:
            u.sort()
        t0 = time.perf_counter()
        s_sk(u[:1])  # the first call builds the object's batch evaluator (kept for later calls)
        first = time.perf_counter() - t0
        te_sp, v_sp = best(lambda: s_sp(u), a.repeat)
        te_sk, v_sk = best(lambda: s_sk(u, threads=a.threads), a.repeat)
        diff = np.abs(v_sp - v_sk).max() / max(np.abs(v_sp).max(), 1e-300)
        rows.append((name, tb_sp, tb_sk, te_sp, te_sk, diff, first))
        print(f"{name}: done", flush=True)

    n = 10**6
    x = np.cumsum(rng.uniform(0.5, 1.5, n))
    y = np.sin(x * 0.01) + rng.normal(0, 0.01, n)
    case("CubicSpline 1e6 (not-a-knot)", lambda: si.CubicSpline(x, y),
         lambda: sk.CubicSpline(x, y), 10**6)
    case("PchipInterpolator 1e6", lambda: si.PchipInterpolator(x, y),
         lambda: sk.PchipInterpolator(x, y), 10**6)
    m = 10**5
    for k in (3, 5):
        # SciPy's B-spline evaluation walks from the previous interval, so random x over 10^5
        # knots costs it O(n) per point: sorted x (its good case) here.
        case(f"make_interp_spline k={k} 1e5 (eval 1e6 sorted)",
             lambda: si.make_interp_spline(x[:m], y[:m], k=k),
             lambda: sk.make_interp_spline(x[:m], y[:m], k=k), 10**6, sort=True)
    t = np.r_[[0.0] * 5, np.sort(rng.uniform(0, 1, 10**3)), [1.0] * 5]
    t = np.r_[0.0, t, 1.0]
    c = rng.normal(size=t.size - 6)
    case("BSpline k=5, 1e3 non-uniform knots, 1e6 random x", lambda: si.BSpline(t, c, 5),
         lambda: sk.BSpline(t, c, 5), 10**6)

    print(f"# {platform.processor() or platform.machine()}, numpy {np.__version__}, "
          f"threads={a.threads}, best of {a.repeat}")
    print("| workload | SciPy build | splinekit build | ratio | SciPy eval | splinekit eval | "
          "ratio | splinekit first call | max rel. diff |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, bsp, bsk, esp, esk, d, first in rows:
        print(f"| {name} | {bsp * 1e3:.1f} ms | {bsk * 1e3:.1f} ms | {bsp / bsk:.1f}x | "
              f"{esp * 1e3:.1f} ms | {esk * 1e3:.1f} ms | {esp / esk:.1f}x | "
              f"{first * 1e3:.1f} ms | {d:.1e} |")


if __name__ == "__main__":
    main()
