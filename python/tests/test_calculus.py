# SPDX-License-Identifier: MIT
"""Calculus against SciPy at test time: PPoly/BSpline integrate (every extrapolate mode),
antiderivative, roots and solve (SciPy's flat-piece [x, nan] convention), and splinekit's own
extrema, NURBS integrals and errors.

Tolerances: integrals are sums of well-conditioned piece integrals on both sides (SciPy's
through its antiderivative): 256 eps of the scale sum|c| h; roots of these random splines are
simple, where SciPy's companion eigenvalues are good to ~1e-10 of the piece: 1e-8 h.
"""

import numpy as np
import pytest
import scipy.interpolate as si

import splinekit as sk

EPS = np.finfo(float).eps


def random_bspline(rng, k, n, shift=0.0, scale=1.0):
    t = np.r_[[0.0] * k, np.cumsum(rng.uniform(0.1, 1.0, n - k + 1)), ]
    t = np.r_[t, [t[-1]] * k]
    t = shift + scale * t
    c = rng.uniform(-2, 2, n)
    return t, c


@pytest.mark.parametrize("shift,scale", [(0.0, 1.0), (1e6, 1.0), (0.0, 1e-6), (0.0, 1e5)])
@pytest.mark.parametrize("k", [1, 2, 3, 5])
def test_bspline_integrate_and_antiderivative_agree_with_scipy(rng, k, shift, scale):
    t, c = random_bspline(rng, k, 12, shift, scale)
    ours, theirs = sk.BSpline(t, c, k), si.BSpline(t, c, k)
    lo, hi = t[k], t[-k - 1]
    tol = 256 * EPS * np.sum(np.abs(c)) * (hi - lo)
    for a, b in [(lo, hi), (hi, lo)] + [tuple(rng.uniform(lo, hi, 2)) for _ in range(10)]:
        assert abs(float(ours.integrate(a, b)) - theirs.integrate(a, b)) <= tol
    # extrapolate=True continues the end pieces on both sides
    a, b = lo - 0.3 * (hi - lo), hi + 0.2 * (hi - lo)
    assert abs(float(ours.integrate(a, b, extrapolate=True)) -
               theirs.integrate(a, b, extrapolate=True)) <= 10 * tol
    f, F = ours.antiderivative(), theirs.antiderivative()
    assert f.k == k + 1 and isinstance(f, sk.BSpline)
    x = rng.uniform(lo, hi, 50)
    assert np.max(np.abs(f(x) - (F(x) - F(lo)))) <= tol
    assert np.max(np.abs(f.derivative()(x) - ours(x))) <= 1e3 * EPS * np.max(np.abs(c)) * \
        (1 + abs(lo) / (hi - lo))
    # derivative with a negative order is the antiderivative, as SciPy
    assert ours.derivative(-1).k == k + 1


def test_ppoly_integrate_extrapolate_modes_agree_with_scipy(rng):
    x = np.cumsum(rng.uniform(0.2, 1.0, 8))
    c = rng.uniform(-1, 1, (4, 7))
    ours, theirs = sk.PPoly(c, x), si.PPoly(c, x)
    lo, hi = x[0], x[-1]
    tol = 1e-13 * np.sum(np.abs(c))
    for mode in [True, False, "periodic"]:
        for a, b in [(lo, hi), (lo + 0.1, hi - 0.2), (lo - 1.0, hi + 2.5), (hi + 3.0, lo - 0.5)]:
            want = theirs.integrate(a, b, extrapolate=mode)
            got = float(ours.integrate(a, b, extrapolate=mode))
            if np.isnan(want):
                assert np.isnan(got), (mode, a, b)
            else:
                assert abs(got - want) <= 16 * tol * (1 + abs(b - a)), (mode, a, b, got, want)
    a_ours = ours.antiderivative(2)
    a_theirs = theirs.antiderivative(2)
    u = np.linspace(lo, hi, 41)
    # SciPy's antiderivative is 0 at x[0] too: the same function
    assert np.max(np.abs(a_ours(u) - a_theirs(u))) <= 1e-12 * np.sum(np.abs(c))


@pytest.mark.parametrize("shift,scale", [(0.0, 1.0), (1e6, 1.0), (0.0, 1e-7)])
def test_roots_and_solve_agree_with_scipy(rng, shift, scale):
    for _ in range(20):
        x = shift + scale * np.cumsum(rng.uniform(0.2, 1.0, 9))
        h = np.diff(x)
        c = rng.uniform(-1, 1, (4, 8)) / (h[None, :] ** np.arange(3, -1, -1)[:, None])
        ours, theirs = sk.PPoly(c, x), si.PPoly(c, x)
        for y in [0.0, 0.3, -0.6]:
            want = theirs.solve(y, extrapolate=False)
            got = ours.solve(y, extrapolate=False)
            assert got.shape == want.shape, (got, want)
            seg = np.clip(np.searchsorted(x, got) - 1, 0, h.size - 1)
            assert np.all(np.abs(got - want) <= 1e-8 * h[seg])
        # every root verified: s(r) at the rounding level of r, or a jump across 0 at a
        # breakpoint (these random pieces are not continuous; SciPy counts those too)
        r = ours.roots(extrapolate=False)
        small = np.abs(ours(r)) <= 1e-9 + 4 * np.spacing(np.abs(r)) * np.abs(ours(r, 1))
        assert np.all(small | np.isin(r, x))


def test_sproot_agrees(rng):
    t, c = random_bspline(rng, 3, 20)
    c -= c.mean()
    want = si.sproot((t, c, 3))
    got = sk.BSpline(t, c, 3).roots(extrapolate=False)
    assert got.shape == want.shape
    assert np.all(np.abs(got - want) <= 1e-10 * (t[-1] - t[0]))


def test_flat_pieces_as_scipy_marks_them():
    # 1 on [0, 1], then 1 + (x - 1) on [1, 2]: solve(1) -> [0, nan] (SciPy marks the flat
    # piece the same way, and also lists its right end 1, where the next piece starts at the
    # level; splinekit reports no root inside or at the ends of a flat interval)
    c = np.array([[0.0, 1.0], [1.0, 1.0]])
    x = np.array([0.0, 1.0, 2.0])
    ours, theirs = sk.PPoly(c, x), si.PPoly(c, x)
    got, want = ours.solve(1.0, extrapolate=False), theirs.solve(1.0, extrapolate=False)
    np.testing.assert_array_equal(got, want[:2])
    assert want[2] == 1.0
    roots, intervals = ours.solve(1.0, full_output=True)
    assert roots.size == 0 and intervals.tolist() == [[0.0, 1.0]]


def test_extrema_and_curves():
    s = sk.CubicSpline([0, 1, 2, 3, 4], [0, 1, 0, -1, 0], bc_type="natural")
    mn, mx = s.extrema()
    assert mn.size == 1 and mx.size == 1
    assert abs(mn[0] + mx[0] - 4) < 1e-13
    mn, mx = s.extrema(ends=True)
    assert mn[0] == 0.0 and mx[-1] == 4.0
    # a 2-D curve: one result per coordinate without component, SciPy's object array
    c = sk.PPoly(np.array([[[1.0, 0.0]], [[0.0, -0.5]]]), [0.0, 1.0])  # (u, -0.5)
    per = c.solve(0.25, extrapolate=False)
    assert per.dtype == object and per[0].tolist() == [0.25] and per[1].size == 0
    assert c.solve(0.25, extrapolate=False, component=0).tolist() == [0.25]


def test_nurbs_integral_and_errors():
    t = [0, 0, 0, 1, 1, 1]
    n = sk.NURBS(t, np.array([[0.0], [2.0], [1.0]]), 2, [1.0, 3.0, 1.0])
    value, err = n.integrate(0.0, 1.0, full_output=True)
    u = np.linspace(0, 1, 200001)
    ref = np.trapz(n(u)[:, 0], u)  # trapezoid with h = 5e-6: error ~ h^2 |f''| / 12 ~ 1e-11
    assert abs(float(np.ravel(value)[0]) - ref) < 1e-9 and err < 1e-11
    with pytest.raises(ValueError, match="no antiderivative form"):
        n.antiderivative()
    s = sk.BSpline([0, 0, 1, 1], [1.0, 2.0], 1)
    with pytest.raises(ValueError, match="outside the domain"):
        s.integrate(0.0, 2.0, extrapolate="raise")
