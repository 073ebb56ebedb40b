# SPDX-License-Identifier: MIT
"""The shared benchmark workloads W1-W5 (shared/bench/WORKLOADS.md) through Python: SciPy
and splinekit on the same inputs (the harness's own generator, workloads.py), one process,
the two libraries alternating repetition by repetition, so that a shared machine's load falls
on both alike. Prints a markdown table: median and best of each, their ratio, and the largest
difference of the results relative to the largest SciPy value.

    python bench/workloads.py [--reps R] [--shared DIR]

DIR defaults to $SPLINEKIT_SHARED_BENCH or ../shared/bench beside the checkout. W4 (uniform
and centripetal Catmull-Rom) has no SciPy counterpart; its row compares splinekit's
evaluation with a numpy evaluation of the same cubic pieces (SciPy's PPoly on splinekit's
exported coefficients), which is what a SciPy user would write.
"""

import argparse
import importlib.util
import os
import platform
import statistics
import sys
import time

import numpy as np
import scipy.interpolate as si

import splinekit as sk


def add_shared_argument(ap):
    """--shared DIR: the shared harness, by default $SPLINEKIT_SHARED_BENCH or ../shared/bench
    beside the checkout."""
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--shared", default=os.environ.get(
        "SPLINEKIT_SHARED_BENCH", os.path.join(here, "..", "..", "..", "shared", "bench")))


def load_shared_workloads(shared):
    """The shared harness's workloads.py (its generator: bit-identical inputs), loaded by path
    as a module of its own, so that it and this file of the same name do not shadow each other."""
    spec = importlib.util.spec_from_file_location("shared_workloads",
                                                  os.path.join(shared, "workloads.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            info = dict(
                line.split(":", 1) for line in f.read().splitlines() if ":" in line)
        info = {k.strip(): v.strip() for k, v in info.items()}
        return (f"{info.get('model name', '?')} family {info.get('cpu family', '?')} "
                f"model {info.get('model', '?')}")
    except OSError:
        return platform.processor() or platform.machine()


def alternate(f_sp, f_sk, reps):
    """Times f_sp and f_sk alternately (one warm-up call each): (SciPy times, splinekit
    times, SciPy result, splinekit result)."""
    r_sp, r_sk = f_sp(), f_sk()
    t_sp, t_sk = [], []
    for _ in range(reps):
        t0 = time.perf_counter()
        r_sp = f_sp()
        t1 = time.perf_counter()
        r_sk = f_sk()
        t2 = time.perf_counter()
        t_sp.append(t1 - t0)
        t_sk.append(t2 - t1)
    return t_sp, t_sk, r_sp, r_sk


def chord_params(p):
    u = np.empty(p.shape[0])
    u[0] = 0.0
    u[1:] = np.add.accumulate(np.linalg.norm(np.diff(p, axis=0), axis=1))
    u /= u[-1]
    u[-1] = 1.0
    return u


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=7)
    add_shared_argument(ap)
    a = ap.parse_args()
    W = load_shared_workloads(a.shared)

    rows = []

    def case(name, unit_scale, unit, f_sp, f_sk, values=None):
        t_sp, t_sk, r_sp, r_sk = alternate(f_sp, f_sk, a.reps)
        v_sp, v_sk = (r_sp, r_sk) if values is None else values(r_sp, r_sk)
        v_sp, v_sk = np.asarray(v_sp, dtype=float), np.asarray(v_sk, dtype=float)
        diff = float(np.max(np.abs(v_sp - v_sk)) / max(float(np.max(np.abs(v_sp))), 1e-300))
        med_sp, med_sk = statistics.median(t_sp), statistics.median(t_sk)
        rows.append((name, unit, med_sp * unit_scale, min(t_sp) * unit_scale,
                     med_sk * unit_scale, min(t_sk) * unit_scale, med_sp / med_sk, diff))
        print(f"{name}: done", file=sys.stderr, flush=True)

    # W1 / W2: a cubic 3-D B-spline, 1000 control points, 10^6 parameters.
    d = W.w1()
    b_sp = si.BSpline(d["knots"], d["ctrl"], 3)
    b_sk = sk.BSpline(d["knots"], d["ctrl"], 3)
    for wl, nu in (("W1", 0), ("W2", 1)):
        for variant in ("sorted", "random"):
            par = d["par_" + variant]
            case(f"{wl} {variant} (B-spline k=3, 1e6 points)", 1e9 / par.size, "ns/point",
                 lambda: b_sp(par, nu=nu), lambda: b_sk(par, nu=nu))

    # W3 / W3u: natural cubic spline through 10^6 points; build, sorted and random eval.
    for uniform in (False, True):
        wl = "W3u" if uniform else "W3"
        d = W.w3(uniform)
        x, y = d["x"], d["y"]
        mid = 0.5 * (x[:-1] + x[1:])
        case(f"{wl} build (CubicSpline natural, 1e6)", 1e3, "ms",
             lambda: si.CubicSpline(x, y, bc_type="natural"),
             lambda: sk.CubicSpline(x, y, bc_type="natural"),
             values=lambda s_sp, s_sk: (s_sp(mid), s_sk(mid)))
        cs_sp = si.CubicSpline(x, y, bc_type="natural")
        cs_sk = sk.CubicSpline(x, y, bc_type="natural")
        for variant, q in (("eval-sorted", d["q_sorted"]), ("eval-random", d["q_random"])):
            case(f"{wl} {variant} ({q.size:.0e} points)", 1e9 / q.size, "ns/point",
                 lambda: cs_sp(q), lambda: cs_sk(q))

    # W4: Catmull-Rom through 1000 3-D points, 10^6 parameters; SciPy has no Catmull-Rom, so
    # its column evaluates the same pieces with PPoly (splinekit's curve converted to SciPy).
    q = W.w4_pts()
    for alpha in (0.0, 0.5):
        c = sk.catmull_rom(q, alpha=alpha)
        pp = c.to_scipy()
        lo, hi = c.domain
        u = W.equispaced(hi - lo, 10**6) + lo
        case(f"W4 Catmull-Rom alpha={alpha} (PPoly in SciPy, 1e6 points)", 1e9 / u.size,
             "ns/point", lambda: pp(u), lambda: c(u))

    # W5: interpolation through N 3-D points, chord-length parameters, not-a-knot.
    s = W.w5_eval_par()
    for n in (2000, 100000):
        p = W.w5_pts(n)
        case(f"W5 build chord not-a-knot (N = {n})", 1e3, "ms",
             lambda: si.make_interp_spline(chord_params(p), p, k=3),
             lambda: sk.make_interp_spline(chord_params(p), p, k=3),
             values=lambda s_sp, s_sk: (s_sp(s), s_sk(s)))

    print(f"# {cpu_name()}; SciPy {si.__name__.split('.')[0]} "
          f"{__import__('scipy').__version__}, numpy {np.__version__}, splinekit "
          f"{sk.__version__ if hasattr(sk, '__version__') else ''}; {a.reps} alternating "
          f"repetitions; load average {os.getloadavg()[0]:.1f}")
    print("| workload | unit | SciPy median (best) | splinekit median (best) | "
          "SciPy / splinekit | max rel. diff |")
    print("|---|---|---|---|---|---|")
    for name, unit, msp, bsp, msk, bsk, ratio, diff in rows:
        print(f"| {name} | {unit} | {msp:.3g} ({bsp:.3g}) | {msk:.3g} ({bsk:.3g}) | "
              f"{ratio:.1f}x | {diff:.1e} |")


if __name__ == "__main__":
    main()
