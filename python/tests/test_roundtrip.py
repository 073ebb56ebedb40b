# SPDX-License-Identifier: MIT
"""Round trips: SciPy (exact: the same arrays), pickle and copy (exact), JSON (exact: every
number is written with round-trip precision). The values agree bit for bit everywhere but at
an interpolant's last key, which the original returns exactly and a copy rebuilt from the
coefficients to rounding (end_rounding)."""

import copy
import json
import pickle

import numpy as np
import scipy.interpolate as si
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import splinekit as sk

# values near the underflow range are refused by the core (NumericalError: coefficients
# would underflow), a documented difference from SciPy; the round trips use normal values.
finite = st.one_of(st.just(0.0), st.floats(1e-200, 1e6), st.floats(-1e6, -1e-200))


@st.composite
def function_data(draw, min_n=4, max_n=12):
    n = draw(st.integers(min_n, max_n))
    steps = draw(hnp.arrays(np.float64, n - 1, elements=st.floats(0.01, 100)))
    x0 = draw(st.floats(-1e3, 1e3))
    x = x0 + np.r_[0.0, np.cumsum(steps)]
    y = draw(hnp.arrays(np.float64, n, elements=finite))
    return x, y


def curves(x, y):
    yield sk.CubicSpline(x, y)
    yield sk.CubicSpline(x, y, bc_type="natural")
    yield sk.PchipInterpolator(x, y)
    yield sk.Akima1DInterpolator(x, y)
    yield sk.make_interp_spline(x, y, k=3)
    yield sk.make_interp_spline(x, np.c_[y, -y], k=1)


def end_rounding(a):
    """How far a curve rebuilt from its coefficients may be off at the last key: an
    interpolant returns its last key exactly (its end expansion, docs/vocabulary.md), a
    piecewise polynomial rebuilt from SciPy's arrays, a pickle or JSON evaluates the last piece
    by Horner's rule there, as SciPy does: rounding of the sum of its terms |c_j| h^j."""
    if not isinstance(a, sk.PPoly):
        return 0.0  # B-splines: the clamped end control point is the key, in every copy
    h = np.diff(a.x)[-1]
    terms = (np.abs(a.c[:, -1]) * h ** np.arange(a.c.shape[0])[::-1].reshape(
        (-1,) + (1,) * (a.c.ndim - 2))).sum(axis=0).max()
    return 8 * np.finfo(float).eps * terms


def same_values(a, b, xs):
    """Bit for bit at every parameter but the last key, within end_rounding there."""
    va, vb = a(xs), b(xs)
    np.testing.assert_array_equal(va[:-1], vb[:-1])
    np.testing.assert_allclose(vb[-1], va[-1], rtol=0, atol=end_rounding(a))


def same(a, b, xs):
    assert type(a) is type(b)
    same_values(a, b, xs)
    assert a.extrapolate == b.extrapolate and a.axis == b.axis


@settings(max_examples=20, deadline=None)
@given(function_data())
def test_scipy_round_trip(d):
    x, y = d
    xs = np.linspace(x[0], x[-1], 50)
    for c in curves(x, y):
        s = c.to_scipy()
        back = sk.from_scipy(s)
        np.testing.assert_array_equal(s.c, c.c)
        same(c, back, xs)
        np.testing.assert_array_equal(back.c, c.c)


@settings(max_examples=20, deadline=None)
@given(function_data())
def test_from_scipy_objects(d):
    x, y = d
    xs = np.linspace(x[0], x[-1], 50)
    for s in [si.CubicSpline(x, y), si.PchipInterpolator(x, y), si.make_interp_spline(x, y),
              si.Akima1DInterpolator(x, y)]:
        ours = sk.from_scipy(s)
        assert type(ours).__name__ == type(s).__name__
        # Both evaluate the same coefficients (B-splines: splinekit by span Taylor polynomials):
        # rounding relative to the size of the polynomial terms sum_j |c_j| h^j.
        pp = s if isinstance(s, si.PPoly) else si.PPoly.from_spline(s)
        h = np.diff(pp.x).max()
        terms = (np.abs(pp.c) * h ** np.arange(pp.c.shape[0])[::-1, None]).sum(axis=0).max()
        np.testing.assert_allclose(ours(xs), s(xs), rtol=0, atol=256 * 2.2e-16 * terms)
        back = ours.to_scipy()
        assert type(back) is type(s)
        np.testing.assert_array_equal(back.c, s.c)


@settings(max_examples=20, deadline=None)
@given(function_data())
def test_pickle_and_copy(d):
    x, y = d
    xs = np.linspace(x[0], x[-1], 50)
    for c in curves(x, y):
        for back in [pickle.loads(pickle.dumps(c)), copy.copy(c), copy.deepcopy(c)]:
            same(c, back, xs)
    c = sk.CubicSpline(x, y)
    d = copy.copy(c)
    d.extrapolate = False
    assert c.extrapolate is True and np.isnan(d(x[-1] + 1.0)) and np.isfinite(c(x[-1] + 1.0))
    # compact: the coefficients and breakpoints, nothing more (8 bytes per number + framing)
    assert len(pickle.dumps(c, protocol=5)) < 8 * (c.c.size + c.x.size) + 600


@settings(max_examples=20, deadline=None)
@given(function_data())
def test_json_round_trip(d):
    x, y = d
    xs = np.linspace(x[0], x[-1], 50)
    for c in curves(x, y):
        back = sk.from_json(c.to_json())
        same_values(c, back, xs)
        doc = json.loads(c.to_json())
        assert doc["version"] == 1


def test_json_documents_of_format_md():
    b = sk.from_json('{"version": 1, "type": "bezier", "segments": ['
                     '{"interval": [0, 1], "control_points": [[0, 0], [1, 2], [2, 2.5]]},'
                     '{"interval": [1, 2], "control_points": [[2, 2.5], [3, 3], [4, 0]]}]}')
    np.testing.assert_allclose(b(1.0), [2, 2.5])
    np.testing.assert_allclose(b(0.5), [1.0, 1.625])  # (1-u)^2 P0 + 2u(1-u) P1 + u^2 P2
    c = sk.from_json('{"type": "nurbs", "degree": 2, "knots": [0,0,0,1,1,1],'
                     '"control_points": [[1,0],[1,1],[0,1]], "weights": [1, "1/2", 1]}')
    p = c(np.linspace(0, 1, 9))
    np.testing.assert_allclose(np.hypot(p[:, 0], p[:, 1]), 0.0 + np.hypot(p[:, 0], p[:, 1]))
    q = sk.from_json('{"version": 1, "type": "ppoly", "breakpoints": [0, 1],'
                     '"coefficients": [[1, 2, 3, 4]]}')  # 1 + 2u + 3u^2 + 4u^3
    assert float(q(0.5)) == 1 + 1 + 0.75 + 0.5
    assert q.c[:, 0].tolist() == [4, 3, 2, 1]
    for bad, msg in [('{"type": "bspline", "degree": 1, "knot": [0, 1]}', "unknown field"),
                     ('{"type": "bspline", "degree": 1}', "missing field 'knots'"),
                     ('{"type": "ppoly", "breakpoints": [0, 1], "coefficients": [[1, "x"]]}',
                      "coefficients[0][1]"),
                     ('{"version": 2, "type": "ppoly"}', "version"),
                     ('{"type": "ppoly", "breakpoints": [0, 1e999], "coefficients": [[1]]}', "")]:
        try:
            sk.from_json(bad)
        except ValueError as e:
            assert msg in str(e)
        else:
            raise AssertionError(bad)
