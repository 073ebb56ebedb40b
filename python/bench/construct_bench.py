# SPDX-License-Identifier: MIT
"""Issue 13's construction cases and the first call, SciPy and splinekit alternating call by
call in one process, timed in CPU time (time.process_time: a loaded machine's waiting is not
counted; both libraries construct on one thread). Prints, per case, the median CPU time of
each and the median of the per-pair ratios, and the largest difference of the values.

    python bench/construct_bench.py [--reps R] [--only SUBSTRING]
"""

import argparse
import os
import statistics
import time

import numpy as np
import scipy.interpolate as si

import splinekit as sk

from workloads import cpu_name  # noqa: E402  (same directory)


def cpu(f):
    t0 = time.process_time()
    r = f()
    return time.process_time() - t0, r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=9)
    ap.add_argument("--only", default="")
    a = ap.parse_args()
    rng = np.random.default_rng(12345)
    n, m = 10**6, 10**5
    x = np.cumsum(rng.uniform(0.5, 1.5, n))
    y = np.sin(x * 0.01) + rng.normal(0, 0.01, n)
    u = rng.uniform(x[0], x[-1], 10**6)
    cases = [
        ("CubicSpline 1e6", lambda: si.CubicSpline(x, y), lambda: sk.CubicSpline(x, y)),
        ("PchipInterpolator 1e6", lambda: si.PchipInterpolator(x, y),
         lambda: sk.PchipInterpolator(x, y)),
        ("make_interp_spline k=3 1e5", lambda: si.make_interp_spline(x[:m], y[:m], k=3),
         lambda: sk.make_interp_spline(x[:m], y[:m], k=3)),
        ("make_interp_spline k=5 1e5", lambda: si.make_interp_spline(x[:m], y[:m], k=5),
         lambda: sk.make_interp_spline(x[:m], y[:m], k=5)),
    ]
    print(f"# {cpu_name()}; load {os.getloadavg()[0]:.1f}; CPU time, median of {a.reps}")
    print("| case | SciPy | splinekit | ratio (median of pairs) | max rel. diff at 1e6 x |")
    print("|---|---|---|---|---|")
    for name, f_sp, f_sk in cases:
        if a.only not in name:
            continue
        f_sp(), f_sk()
        t_sp, t_sk, ratios = [], [], []
        for _ in range(a.reps):
            ts, s_sp = cpu(f_sp)
            tk, s_sk = cpu(f_sk)
            t_sp.append(ts)
            t_sk.append(tk)
            ratios.append(ts / max(tk, 1e-9))
        v_sp, v_sk = s_sp(u[u < x[m - 1]] if "1e5" in name else u), None
        v_sk = s_sk(u[u < x[m - 1]] if "1e5" in name else u)
        d = np.abs(v_sp - v_sk).max() / np.abs(v_sp).max()
        print(f"| {name} | {statistics.median(t_sp) * 1e3:.2f} ms | "
              f"{statistics.median(t_sk) * 1e3:.2f} ms | {statistics.median(ratios):.2f}x | "
              f"{d:.1e} |", flush=True)
    if "first" in a.only or not a.only:
        # the first evaluation of a fresh 10^6 CubicSpline against its build and a later call
        rows = []
        for _ in range(a.reps):
            tb, s = cpu(lambda: sk.CubicSpline(x, y))
            tf, _ = cpu(lambda: s(u))
            t2, _ = cpu(lambda: s(u))
            rows.append((tb, tf, t2))
        med = [statistics.median(r[i] for r in rows) * 1e3 for i in range(3)]
        print(f"| CubicSpline 1e6: build / first call (1e6 x) / second call | "
              f"{med[0]:.2f} / {med[1]:.2f} / {med[2]:.2f} ms CPU | | | |")


if __name__ == "__main__":
    main()
