# SPDX-License-Identifier: MIT
"""make_smoothing_spline: SciPy 1.10 and splinekit on the same data in one run, lam given and
chosen by GCV, N = 10^4, 10^5, 10^6 (build times; best of `repeat` for splinekit, SciPy's
GCV at 10^6 once: it is Python loops, ~40 min on a loaded machine). Prints a table with the
ratio, the largest difference of the values at the data (relative to max|y|), the two lams.
Run with the installed package: python smoothing_bench.py [--sizes 4,5,6] [--repeat 3]."""

import argparse
import os
import platform
import time

import numpy as np
import scipy
import scipy.interpolate as si
import scipy.interpolate._bsplines as scipy_bsplines

import splinekit as sk


def timed(f, repeat=1):
    best, r = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        r = f()
        best = min(best, time.perf_counter() - t0)
    return best, r


def scipy_gcv(x, y):
    seen = {}
    original = scipy_bsplines.minimize_scalar

    def capture(*args, **kwargs):
        res = original(*args, **kwargs)
        seen["lam"], seen["nfev"] = res.x, res.nfev
        return res

    scipy_bsplines.minimize_scalar = capture
    try:
        spl = si.make_smoothing_spline(x, y)
    finally:
        scipy_bsplines.minimize_scalar = original
    return spl, seen


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", default="4,5,6")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--skip-scipy-gcv-above", type=int, default=10**6)
    a = ap.parse_args()
    print(f"{platform.processor() or platform.machine()}, load {os.getloadavg()}, "
          f"scipy {scipy.__version__}, splinekit {sk.__version__}", flush=True)
    rows = []
    for e in (int(v) for v in a.sizes.split(",")):
        n = 10**e
        rng = np.random.default_rng(15 + e)
        # unit spacing: the GCV search's (0, n) stays well-conditioned (docs/smoothing.md)
        x = np.cumsum(rng.uniform(0.5, 1.5, n))
        y = np.sin(x * 0.2) + rng.normal(0, 0.25, n)  # wiggly enough for a GCV lam inside (0, n)
        lam = 1.0
        t_sk, s_sk = timed(lambda: sk.make_smoothing_spline(x, y, lam=lam), a.repeat)
        t_sp, s_sp = timed(lambda: si.make_smoothing_spline(x, y, lam=lam))
        d = np.max(np.abs(s_sk(x) - s_sp(x))) / np.max(np.abs(y))
        rows.append((f"lam = {lam:g}, N = 10^{e}", t_sp, t_sk, d, lam, lam, 1, 1))
        print(rows[-1], flush=True)
        t_sk, (g_sk, info) = timed(lambda: sk.make_smoothing_spline(x, y, full_output=True),
                                   a.repeat)
        if n <= a.skip_scipy_gcv_above:
            t_sp, (g_sp, seen) = timed(lambda: scipy_gcv(x, y))
            d = np.max(np.abs(g_sk(x) - g_sp(x))) / np.max(np.abs(y))
            rows.append((f"GCV, N = 10^{e}", t_sp, t_sk, d, seen["lam"], info["lam"],
                         seen["nfev"], None))
        else:
            rows.append((f"GCV, N = 10^{e}", float("nan"), t_sk, float("nan"), float("nan"),
                         info["lam"], 0, None))
        print(rows[-1], flush=True)
    print(f"\nload at the end {os.getloadavg()}")
    print("| case | SciPy 1.10 (s) | splinekit (s) | ratio | max diff / max|y| | lam SciPy | "
          "lam splinekit | SciPy GCV evals |")
    print("|---|---|---|---|---|---|---|---|")
    for name, tsp, tsk, d, lsp, lsk, nf, _ in rows:
        print(f"| {name} | {tsp:.3g} | {tsk:.3g} | {tsp / tsk:.0f}x | {d:.1e} | {lsp:.6g} | "
              f"{lsk:.6g} | {nf} |")


if __name__ == "__main__":
    main()
