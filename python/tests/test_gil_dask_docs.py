# SPDX-License-Identifier: MIT
"""The GIL is released during evaluation and construction; the Dask recipe equals the
single-process results bit for bit; the docs' examples run as doctests; a JSON document
written from Python evaluates identically with the CLI (when the CLI is built)."""

import doctest
import json
import pathlib
import subprocess
import threading
import time

import numpy as np
import pytest

import splinekit as sk
from conftest import cli

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_gil_released_during_evaluation():
    """A Python thread keeps counting while the main thread is inside one long C++ call: with
    the GIL held it could not run at all during the call (robust on a loaded machine: it
    needs only a handful of increments, not a speed-up)."""
    x = np.linspace(0, 1, 1000)
    s = sk.CubicSpline(x, np.sin(x))
    u = np.random.default_rng(1).uniform(0, 1, 4_000_000)
    s(u[:1000])  # build the evaluator first
    count = [0]
    running = threading.Event()
    stop = threading.Event()

    def spin():
        running.set()
        while not stop.is_set():
            count[0] += 1

    th = threading.Thread(target=spin)
    old = __import__("sys").getswitchinterval()
    __import__("sys").setswitchinterval(1e-4)
    try:
        th.start()
        running.wait()
        during = []
        for _ in range(3):
            c0 = count[0]
            s(u)
            during.append(count[0] - c0)
    finally:
        stop.set()
        th.join()
        __import__("sys").setswitchinterval(old)
    assert max(during) > 1000, during


def test_dask_local_cluster_bit_for_bit():
    distributed = pytest.importorskip("distributed")
    da = pytest.importorskip("dask.array")
    import splinekit.dask as skd

    rng = np.random.default_rng(7)
    ntraj, npts = 400, 30  # CI size; docs/python.md gives the 10^5 / 10^8 run
    x = np.linspace(0, 1, npts)
    y = np.cumsum(rng.normal(size=(ntraj, npts)), axis=1)
    u = rng.uniform(0, 1, 200_000)
    single_c = np.array([sk.make_interp_spline(x, row).c for row in y])
    s = sk.CubicSpline(x, y[0])
    single_v = s(u)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        coeffs = skd.fit_trajectories(x, da.from_array(y, chunks=(100, npts))).compute()
        values = skd.evaluate(s, da.from_array(u, chunks=50_000)).compute()
        assert len(client.scheduler_info()["workers"]) == 2
    np.testing.assert_array_equal(coeffs, single_c)
    np.testing.assert_array_equal(values, single_v)
    splines = skd.coefficients_to_splines(x, coeffs)
    np.testing.assert_array_equal(splines[3](u[:100]), sk.make_interp_spline(x, y[3])(u[:100]))


def test_module_doctests():
    import splinekit._interp
    import splinekit.dask

    for mod in [sk, splinekit._interp, splinekit.dask]:
        r = doctest.testmod(mod, raise_on_error=False)
        assert r.failed == 0 and r.attempted > 0, mod


def test_docs_python_md_examples():
    path = ROOT / "docs" / "python.md"
    if not path.exists():
        pytest.skip("docs/python.md not in this tree")
    text = path.read_text()
    blocks = [b.split("```", 1)[0] for b in text.split("```python\n")[1:]]
    assert blocks
    for i, block in enumerate(blocks):
        if ">>>" in block:
            parser = doctest.DocTestParser()
            t = parser.get_doctest(block, {}, f"python.md[{i}]", str(path), 0)
            r = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE | doctest.ELLIPSIS)
            r.run(t)
            assert r.failures == 0, f"block {i}"




@pytest.mark.skipif(cli() is None, reason="the CLI is not built (set SPLINEKIT_CLI)")
def test_json_document_evaluates_identically_with_cli(tmp_path):
    x = np.array([0, 0.7, 1.3, 2.9, 4.0])
    curves = [sk.CubicSpline(x, np.c_[np.sin(x), x**2]), sk.make_interp_spline(x, np.cos(x), k=3),
              sk.nurbs([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], 2, [1, 0.5, 1])]
    for i, c in enumerate(curves):
        f = tmp_path / f"c{i}.json"
        f.write_text(c.to_json())
        lo, hi = c.domain
        u = np.linspace(lo, hi, 17)
        out = subprocess.run([cli(), "eval", str(f), "--at=" + ",".join(repr(v) for v in u),
                              "--format", "csv"], capture_output=True, text=True, check=True).stdout
        rows = [r for r in out.strip().splitlines() if r and not r[0].isalpha()]
        got = np.array([[float(v) for v in r.split(",")] for r in rows])
        mine = np.asarray(c(u)).reshape(len(u), -1)
        np.testing.assert_allclose(got[:, -mine.shape[1]:], mine, rtol=0, atol=1e-15 * 16)
