# SPDX-License-Identifier: MIT
"""The two recipes of splinekit.dask (docs/python.md, "Dask") timed on one process
(dask's synchronous scheduler) and on a LocalCluster of 1 and of 2 worker processes (one
thread each), in that order, repeated `--rounds` times so that a shared machine's load
falls on all alike. For each: wall time, and CPU time (this process plus every worker
process, from psutil), so that on a loaded machine the speed-up in wall time can be read
against the work done (under a load of L runnable jobs on 2 cores each process gets about
2 / L of a core, so wall times there mostly measure waiting). The results are checked equal bit for bit across the runs.

    python bench/dask_bench.py [--trajectories N] [--points M] [--rounds R]
"""

import argparse
import os
import statistics
import time
import uuid

import dask
import dask.array as da
import numpy as np
import psutil
from distributed import Client, LocalCluster

import splinekit
import splinekit.dask

from workloads import cpu_name  # noqa: E402  (same directory)


def fresh(a):
    """a under new task keys: a cluster still holding the blocks of an earlier, identical
    graph (its futures are released asynchronously) would otherwise hand them back without
    computing them again."""
    return a.map_blocks(np.asarray, name="fresh-" + uuid.uuid4().hex, dtype=a.dtype)


def recipes(n_traj, n_pts):
    x = np.linspace(0, 1, 30)
    y = da.random.RandomState(1).random_sample((n_traj, 30), chunks=(n_traj // 10, 30))
    s = splinekit.CubicSpline(x, np.sin(x))
    u = da.random.RandomState(2).uniform(0, 1, n_pts, chunks=n_pts // 10)

    def fit():
        return splinekit.dask.fit_trajectories(x, fresh(y), k=3).compute()

    def evaluate():
        return splinekit.dask.evaluate(s, fresh(u)).sum().compute()

    return {"fit": fit, "evaluate": evaluate}


def cpu_of(pids):
    t = 0.0
    for p in pids:
        try:
            c = psutil.Process(p).cpu_times()
            t += c.user + c.system
        except psutil.NoSuchProcess:
            pass
    return t


def timed(f, pids):
    c0, w0 = cpu_of(pids), time.perf_counter()
    r = f()
    return time.perf_counter() - w0, cpu_of(pids) - c0, r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--trajectories", type=int, default=20_000)
    ap.add_argument("--points", type=int, default=20_000_000)
    ap.add_argument("--rounds", type=int, default=3)
    a = ap.parse_args()
    jobs = recipes(a.trajectories, a.points)
    rows = {(j, m): [] for j in jobs for m in ("1 process", "1 worker", "2 workers")}
    ref = {}
    me = [os.getpid()]
    for _ in range(a.rounds):
        with dask.config.set(scheduler="synchronous"):
            for j, f in jobs.items():
                w, c, r = timed(f, me)
                rows[(j, "1 process")].append((w, c))
                ref.setdefault(j, r)
                assert np.array_equal(r, ref[j])
        for workers in (1, 2):
            with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                              dashboard_address=None) as cluster, Client(cluster) as client:
                pids = me + list(client.run(os.getpid).values())
                for j, f in jobs.items():
                    f()  # warm-up: imports and the module on the workers
                    w, c, r = timed(f, pids)
                    rows[(j, f"{workers} worker" + ("s" if workers > 1 else ""))].append((w, c))
                    assert np.array_equal(r, ref[j]), j
    print(f"# {cpu_name()}; {os.cpu_count()} CPUs; load {os.getloadavg()[0]:.1f} at the end; "
          f"median of {a.rounds} rounds; {a.trajectories} trajectories, {a.points} points")
    print("| recipe | run | wall | CPU (all processes) | wall speed-up vs 1 worker |")
    print("|---|---|---|---|---|")
    for j in jobs:
        base = statistics.median(w for w, _ in rows[(j, "1 worker")])
        for m in ("1 process", "1 worker", "2 workers"):
            w = statistics.median(v for v, _ in rows[(j, m)])
            c = statistics.median(v for _, v in rows[(j, m)])
            print(f"| {j} | {m} | {w:.2f} s | {c:.2f} s | {base / w:.2f}x |")


if __name__ == "__main__":
    main()
