# SPDX-License-Identifier: MIT
"""Where W3's sorted evaluation from Python spends its time beyond the C++ kernel: the fresh
result array (page faults, kernel zeroing) and the store kind. SciPy and splinekit's variants
alternate repetition by repetition in one process (medians and best, ns/point, CPU and wall).

    python bench/eval_alloc_bench.py [--reps R] [--shared DIR]

Variants (splinekit's hidden knobs: Curve._set_result_alloc(mode), core.eval(..., stores=)):
numpy's np.empty result (mode 0, numpy's own MADV_HUGEPAGE on >= 4 MB); the module's 2 MB
aligned mapping with MADV_HUGEPAGE (mode 1); that mapping kept and reused by the next result
(mode 2, the default); each with automatic (streaming for this size) or cached stores; and
the kernel alone into a warm `out`.
"""

import argparse
import os
import statistics
import time

import numpy as np
import scipy.interpolate as si

import splinekit as sk
from splinekit import _core

from workloads import add_shared_argument, cpu_name, load_shared_workloads  # this directory


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=9)
    add_shared_argument(ap)
    a = ap.parse_args()
    W = load_shared_workloads(a.shared)  # the harness's generator

    d = W.w3(False)
    q = d["q_sorted"]
    n = q.size
    cs_sp = si.CubicSpline(d["x"], d["y"], bc_type="natural")
    cs_sk = sk.CubicSpline(d["x"], d["y"], bc_type="natural")
    core = cs_sk._core
    warm = np.empty((n, 1))

    def with_mode(mode, stores):
        def f():
            _core.Curve._set_result_alloc(mode)
            return core.eval(q, 0, 2, None, 1, stores)
        return f

    variants = {
        "SciPy CubicSpline": lambda: cs_sp(q),
        "splinekit __call__ (default)": lambda: (_core.Curve._set_result_alloc(2), cs_sk(q))[1],
        "np.empty result, auto stores": with_mode(0, 0),
        "np.empty result, cached stores": with_mode(0, 1),
        "huge mapping, auto stores": with_mode(1, 0),
        "huge mapping, cached stores": with_mode(1, 1),
        "kept mapping, auto stores": with_mode(2, 0),
        "kept mapping, cached stores": with_mode(2, 1),
        "kernel into warm out, auto": lambda: core.eval(q, 0, 2, warm, 1, 0),
        "kernel into warm out, cached": lambda: core.eval(q, 0, 2, warm, 1, 1),
    }
    ref = cs_sp(q)
    for name, f in variants.items():  # warm-up, and every variant agrees with SciPy
        r = np.asarray(f()).reshape(-1)
        if not np.allclose(r, ref, rtol=1e-13, atol=1e-13 * np.max(np.abs(ref))):
            raise SystemExit(f"{name}: results differ from SciPy")
    wall = {k: [] for k in variants}
    cpu = {k: [] for k in variants}
    for _ in range(a.reps):
        for name, f in variants.items():
            c0, t0 = time.process_time(), time.perf_counter()
            r = f()
            t1, c1 = time.perf_counter(), time.process_time()
            del r  # freed before the next variant allocates (as a loop over batches would)
            wall[name].append(t1 - t0)
            cpu[name].append(c1 - c0)
    _core.Curve._set_result_alloc(2)
    print(f"# {cpu_name()}; numpy {np.__version__}; THP "
          f"{open('/sys/kernel/mm/transparent_hugepage/enabled').read().strip()}; "
          f"{a.reps} rounds; load average {os.getloadavg()[0]:.1f}")
    print("| variant | wall median (best) ns/point | CPU median ns/point | SciPy / variant |")
    print("|---|---|---|---|")
    base = statistics.median(wall["SciPy CubicSpline"])
    for name in variants:
        med = statistics.median(wall[name])
        print(f"| {name} | {med * 1e9 / n:.2f} ({min(wall[name]) * 1e9 / n:.2f}) | "
              f"{statistics.median(cpu[name]) * 1e9 / n:.2f} | {base / med:.1f}x |")


if __name__ == "__main__":
    main()
