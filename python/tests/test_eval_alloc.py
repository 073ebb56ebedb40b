# SPDX-License-Identifier: MIT
"""The large result arrays of batch evaluation (python/src/result_buffer.hpp): from 32 MB the
module maps them itself (2 MB aligned, MADV_HUGEPAGE) and keeps one freed buffer for the next
large result. These tests hold that such results are correct (SciPy's values), independent
of each other (a kept buffer is never handed out while an array still uses it), and agree
with numpy-allocated results bit for bit, for 1-D and 3-D curves and every store kind."""

import gc

import numpy as np
import pytest
import scipy.interpolate as si

import splinekit as sk
from splinekit import _core

# 32 MB of float64 is 4194304 values: sizes just above it (~10 ms per sorted evaluation).
N_BIG = 4_300_000


@pytest.fixture(autouse=True)
def _default_mode():
    yield
    _core.Curve._set_result_alloc(2)  # the module's default, whatever a test set


def _spline(seed, dim=1, offset=0.0):
    rng = np.random.default_rng(seed)
    x = np.sort(rng.uniform(0, 1, 2000)) * 1e3 + offset
    y = rng.standard_normal((2000, dim)) if dim > 1 else rng.standard_normal(2000)
    return x, y


@pytest.mark.parametrize("seed", range(2))
@pytest.mark.parametrize("dim", [1, 3])
def test_large_results_match_scipy_and_numpy_allocation(seed, dim):
    x, y = _spline(seed, dim, offset=1e6 * seed)  # far from the origin for seeds > 0
    s_sp = si.CubicSpline(x, y, bc_type="natural")
    s_sk = sk.CubicSpline(x, y, bc_type="natural")
    rng = np.random.default_rng(100 + seed)
    n = N_BIG // dim + 1000
    q = np.sort(rng.uniform(x[0], x[-1], n))
    ref = s_sp(q)
    scale = np.max(np.abs(ref))
    results = {}
    for mode in (0, 1, 2):
        _core.Curve._set_result_alloc(mode)
        for stores in (0, 1, 2):
            r = s_sk._core.eval(q, 0, 2, None, 1, stores)
            # 1e-13 of the largest value: the same cubic pieces as SciPy's, evaluated with
            # a different (Horner vs. SciPy's power-series) order of operations.
            assert np.max(np.abs(r.reshape(ref.shape) - ref)) <= 1e-13 * scale
            results[mode, stores] = r
    first = results[0, 0]
    for key, r in results.items():  # the allocation never changes a value
        assert np.array_equal(r, first), key
    assert np.array_equal(s_sk(q), first.reshape(ref.shape))


def test_kept_buffer_is_not_shared_with_a_live_array():
    x, y = _spline(7)
    s = sk.CubicSpline(x, y)
    q1 = np.linspace(x[0], x[-1], N_BIG)
    q2 = q1[::-1].copy()
    a = s(q1)
    a_copy = a.copy()
    b = s(q2)  # a is alive: b must get another buffer
    assert not np.shares_memory(a, b)
    assert np.array_equal(a, a_copy)
    np.testing.assert_array_equal(b, a_copy[::-1])
    del a
    gc.collect()
    c = s(q1)  # may reuse a's freed buffer: values must be fresh, b untouched
    np.testing.assert_array_equal(c, a_copy)
    np.testing.assert_array_equal(b, a_copy[::-1])
    c[:] = -1.0  # writeable; writing one result leaves the others alone
    np.testing.assert_array_equal(b, a_copy[::-1])


def test_many_large_results_in_a_row_stay_correct():
    # Alternating sizes (one kept buffer, reused only within a factor 2 of the need), kept and
    # dropped results: every array holds its own values, bit for bit those of a
    # numpy-allocated result, and SciPy's on every 97th point.
    x, y = _spline(11)
    s_sp = si.CubicSpline(x, y, bc_type="natural")
    s_sk = sk.CubicSpline(x, y, bc_type="natural")
    rng = np.random.default_rng(5)
    alive = []
    for i in range(8):
        n = [N_BIG, 3 * N_BIG // 2, N_BIG // 8, 2 * N_BIG + 17][i % 4]
        # sorted and distinct in every round, without sorting millions of values
        q = x[0] + (x[-1] - x[0]) * ((np.arange(n) + rng.uniform()) / n)
        r = s_sk(q)
        if i % 3 == 0:
            alive.append((q, r))
        sub = q[::97]
        assert np.max(np.abs(r[::97] - s_sp(sub))) <= 1e-13 * np.max(np.abs(r))  # as above
    _core.Curve._set_result_alloc(0)
    for q, r in alive:
        np.testing.assert_array_equal(r, s_sk(q))


def test_errors_leave_no_broken_state():
    x, y = _spline(3)
    s = sk.CubicSpline(x, y)
    q = np.linspace(x[0], x[-1], N_BIG)
    q[-1] = x[-1] + 1.0
    for _ in range(3):  # the result mapped for a failing call goes back to the keeper
        with pytest.raises(sk.OutOfDomainError):
            s(q, extrapolate="raise")
    q[-1] = x[-1]
    _core.Curve._set_result_alloc(0)
    ref = s(q)  # numpy's allocation: the values must be the same to the bit
    _core.Curve._set_result_alloc(2)
    np.testing.assert_array_equal(s(q), ref)
    with pytest.raises(ValueError, match="stores"):
        s._core.eval(q, 0, 2, None, 1, 3)


def test_release_buffers_unmaps_the_kept_buffer_and_later_results_stay_right():
    x, y = _spline(7)
    s = sk.CubicSpline(x, y, bc_type="natural")
    q = np.linspace(x[0], x[-1], N_BIG)
    want = s(q).copy()  # freed at once: its mapping is kept
    gc.collect()
    assert sk.release_buffers() >= N_BIG * 8
    assert sk.release_buffers() == 0  # nothing kept any more
    np.testing.assert_array_equal(s(q), want)  # a fresh mapping after the release
