# SPDX-License-Identifier: MIT
"""Calculus on RectBivariateSpline from Python: integral(xa, xb, ya, yb) and
partial_derivative(dx, dy), against SciPy 1.10 at test time (FITPACK's dblint and pardtc), closed
forms (polynomials the interpolation reproduces) and the fundamental theorem of calculus.

Tolerances (each comparison says which):
- integral: 1e-12 * max|c| * area, area that of the rectangle clipped to the box. The B-splines
  are a nonnegative partition of unity, so |s| <= max|c| and |integral| <= max|c| * area; both
  libraries sum O(36) products c_ij I_i J_j of such terms, with coefficients that agree to
  ~1e-14 of max|c| on these grids (spacings within a factor 3, as test_grids.py), so the
  difference is ~1e-15 of that bound (measured: < 1e-15); 1e-12 leaves margin for the offsets
  (|x| ~ 1e6 with spans 1e-3: the antiderivative differences lose ~log10(1e6/1e-3) digits of the
  abscissae, not of the integral, because both evaluate the basis integrals in local form).
- derivative coefficients and values: 1e-12 * max|c| / (hx^dx hy^dy), hx, hy the smallest knot
  spans: a derivative coefficient is a difference of neighbouring coefficients divided by a knot
  span, so its rounding error is eps * max|c| / h per order (measured: < 7e-15 of that).
- closed forms: 1e-12 of max|z| * area (values) or of the derivative polynomial's scale: the
  interpolant equals the polynomial up to the collocation solve's rounding.
"""
import math
import pickle
from fractions import Fraction

import numpy as np
import numpy.polynomial.polynomial as P
import pytest
import scipy.interpolate as si

import splinekit
from test_grids import PLACES, _axis  # the four places (offsets 1e6, spacings 1e-6..1e6)

DEGREES = [1, 2, 3, 5]


def _pair(rng, kx, ky, place, nx=9, ny=8):
    x = _axis(rng, nx, place[0], place[1])
    y = _axis(rng, ny, place[2], place[3])
    z = rng.uniform(-1, 1, (nx, ny)) * 10.0 ** rng.integers(-3, 4)
    return (x, y, splinekit.RectBivariateSpline(x, y, z, kx=kx, ky=ky),
            si.RectBivariateSpline(x, y, z, kx=kx, ky=ky))


def _rectangles(rng, x, y):
    """Inside, straddling each side, wholly outside, reversed, degenerate, unbounded."""
    lx, ly = x[-1] - x[0], y[-1] - y[0]
    ins = lambda a, l: a[0] + np.sort(rng.uniform(0.0, 1.0, 2)) * l  # noqa: E731
    xa, xb = ins(x, lx)
    ya, yb = ins(y, ly)
    return [
        (xa, xb, ya, yb),  # inside
        (x[0], x[-1], y[0], y[-1]),  # the whole box
        (x[0] - 0.3 * lx, xb, ya, yb), (xa, x[-1] + 0.2 * lx, ya, yb),  # straddling x
        (xa, xb, y[0] - 0.5 * ly, yb), (xa, xb, ya, y[-1] + 0.1 * ly),  # straddling y
        (x[0] - lx, x[-1] + lx, y[0] - ly, y[-1] + ly),  # containing the box
        (x[-1] + 0.1 * lx, x[-1] + lx, ya, yb), (xa, xb, y[0] - ly, y[0] - 0.5 * ly),  # outside
        (xb, xa, ya, yb), (xa, xb, yb, ya), (xb, xa, yb, ya),  # reversed
        (x[-1] + lx, x[0] - 0.5 * lx, ya, yb),  # reversed and straddling both sides
        (xa, xa, ya, yb), (x[-1], x[-1] + lx, ya, yb),  # zero area
        (-np.inf, np.inf, ya, yb), (xa, xb, np.inf, -np.inf),  # unbounded: the box
    ]


def _clipped_area(r, x, y):
    cx = [min(max(v, x[0]), x[-1]) for v in r[:2]]
    cy = [min(max(v, y[0]), y[-1]) for v in r[2:]]
    return abs(cx[1] - cx[0]) * abs(cy[1] - cy[0])


@pytest.mark.parametrize("kx", DEGREES)
@pytest.mark.parametrize("ky", DEGREES)
@pytest.mark.parametrize("place", PLACES)
def test_integral_agrees_with_scipy_dblint(kx, ky, place):
    rng = np.random.default_rng(100 * kx + 10 * ky + PLACES.index(place))
    x, y, a, b = _pair(rng, kx, ky, place)
    cmax = np.abs(b.get_coeffs()).max()
    for r in _rectangles(rng, x, y):
        got, ref = a.integral(*r), b.integral(*r)
        assert isinstance(got, float)
        area = _clipped_area(r, x, y)
        if area == 0.0:
            assert got == 0.0 and ref == 0.0, r  # nothing of the box inside: exactly zero
        else:
            # 1e-12 * max|c| * area: see the module docstring
            assert abs(got - ref) <= 1e-12 * cmax * area, (r, got, ref)
            assert np.sign(got) == np.sign(ref) or abs(ref) <= 1e-12 * cmax * area


def _reference_partial(b, dx, dy):
    """SciPy's (tx, ty, c) of the partial derivative. SciPy 1.10's f2py wrapper of pardtc checks
    `nux < ky` where FITPACK needs `nux < kx` (a typo), so for dx >= ky its partial_derivative
    fails; there the reference is SciPy's 1-D BSpline.derivative along each axis (splder)."""
    kx, ky = b.degrees
    if dx < ky:
        d = b.partial_derivative(dx, dy)
        return d.tck[0], d.tck[1], d.tck[2]
    tx, ty, c = b.tck
    c = c.reshape(len(tx) - kx - 1, len(ty) - ky - 1)
    if dx:
        s = si.BSpline(tx, c, kx).derivative(dx)
        tx, c = s.t, s.c[:len(s.t) - s.k - 1]
    if dy:
        s = si.BSpline(ty, c.T, ky).derivative(dy)
        ty, c = s.t, s.c[:len(s.t) - s.k - 1].T
    return tx, ty, c.reshape(-1)


@pytest.mark.parametrize("kx", DEGREES)
@pytest.mark.parametrize("ky", DEGREES)
@pytest.mark.parametrize("place", PLACES[1:])  # the origin is in the closed-form tests
def test_partial_derivative_agrees_with_scipy(kx, ky, place):
    rng = np.random.default_rng(1000 + 100 * kx + 10 * ky + PLACES.index(place))
    x, y, a, b = _pair(rng, kx, ky, place, 8, 7)
    hx, hy = np.diff(x).min(), np.diff(y).min()  # the smallest knot spans (knots at data)
    cmax = np.abs(b.get_coeffs()).max()
    gx = np.sort(rng.uniform(x[0] - (x[-1] - x[0]) * 0.1, x[-1], 6))  # one may be outside
    gy = np.sort(rng.uniform(y[0], y[-1] + (y[-1] - y[0]) * 0.1, 5))
    px, py = rng.uniform(x[0], x[-1], 9), rng.uniform(y[0], y[-1], 9)
    for dx in range(kx):
        for dy in range(ky):
            d = a.partial_derivative(dx, dy)
            assert d.degrees == (kx - dx, ky - dy)
            tx, ty, c = _reference_partial(b, dx, dy)
            assert np.array_equal(d.get_knots()[0], tx) and np.array_equal(d.get_knots()[1], ty)
            assert np.array_equal(d.get_knots()[0], a.get_knots()[0][dx:len(tx) + dx])
            tol = 1e-12 * cmax / hx**dx / hy**dy  # see the module docstring
            assert d.get_coeffs().shape == c.shape
            assert np.abs(d.get_coeffs() - c).max() <= tol
            # its values: FITPACK's parder on the original (clamped outside the box, as FITPACK)
            assert np.abs(d(gx, gy) - b(gx, gy, dx=dx, dy=dy)).max() <= tol
            assert np.abs(d.ev(px, py) - b.ev(px, py, dx, dy)).max() <= tol
            assert np.abs(d(px, py, grid=False) - a.ev(px, py, dx, dy)).max() <= tol
            if dx or dy:
                assert type(d).__name__ == "_DerivedBivariateSpline"
            if dx < ky:  # SciPy's derived spline itself (see _reference_partial)
                e = b.partial_derivative(dx, dy)
                # SciPy's _DerivedBivariateSpline has no integral/ev of its own in 1.10: the
                # BivariateSpline methods read only tck and degrees
                r = (x[0] + 0.2 * (x[-1] - x[0]), x[-1] + 1.0, y[-1], y[0] + 0.4 * (y[-1] - y[0]))
                area = _clipped_area(r, x, y)
                assert abs(d.integral(*r) - si.BivariateSpline.integral(e, *r)) <= tol * area
                assert np.abs(d.ev(px, py) - si.BivariateSpline.ev(e, px, py)).max() <= tol
                if dx < kx - dx and dy < ky - dy:  # a derivative of the derived spline
                    assert np.abs(d(gx, gy, dx=dx, dy=dy) - e(gx, gy, dx=dx, dy=dy)).max() <= (
                        tol / hx**dx / hy**dy)


@pytest.mark.parametrize("kx,ky", [(1, 1), (2, 3), (3, 3), (5, 2), (3, 5)])
def test_polynomials_reproduced_exactly_integrate_and_differentiate_in_closed_form(kx, ky):
    """z = sum a_pq x^p y^q with p <= kx, q <= ky lies in the spline space, so the interpolant
    is that polynomial: its integral and partial derivatives are the polynomial's."""
    rng = np.random.default_rng(7 * kx + ky)
    for offset in (0.0, 3.0):  # moderate offsets: the power basis loses digits far away
        x = offset + np.cumsum(rng.uniform(0.5, 1.5, 9))
        y = -offset + np.cumsum(rng.uniform(0.5, 1.5, 8))
        coef = rng.uniform(-1, 1, (kx + 1, ky + 1))
        z = P.polygrid2d(x, y, coef)
        s = splinekit.RectBivariateSpline(x, y, z, kx=kx, ky=ky)
        zmax = np.abs(z).max()
        prim = P.polyint(P.polyint(coef, axis=0), axis=1)
        for _ in range(5):
            xa, xb = rng.uniform(x[0], x[-1], 2)
            ya, yb = rng.uniform(y[0], y[-1], 2)
            exact = (P.polyval2d(xb, yb, prim) - P.polyval2d(xa, yb, prim)
                     - P.polyval2d(xb, ya, prim) + P.polyval2d(xa, ya, prim))
            area = abs(xb - xa) * abs(yb - ya)
            assert abs(s.integral(xa, xb, ya, yb) - exact) <= 1e-12 * zmax * area
        gx = np.sort(rng.uniform(x[0], x[-1], 6))
        gy = np.sort(rng.uniform(y[0], y[-1], 5))
        for dx in range(kx):
            for dy in range(ky):
                dc = P.polyder(P.polyder(coef, dx, axis=0), dy, axis=1)
                exact = P.polygrid2d(gx, gy, dc)
                scale = zmax * (1 + abs(offset)) ** 2  # the derivatives' size on this box
                got = s.partial_derivative(dx, dy)(gx, gy)
                assert np.abs(got - exact).max() <= 1e-11 * scale


def test_bilinear_integral_is_exact_to_rounding():
    """A bilinear z = 1 + 2x - 3y + 5xy on an integer grid, k = 1: the integral over any
    rectangle inside has the closed form, computed here in exact rationals."""
    x, y = np.arange(5.0), np.arange(4.0)
    f = lambda u, v: 1 + 2 * u - 3 * v + 5 * u * v  # noqa: E731
    s = splinekit.RectBivariateSpline(x, y, f(x[:, None], y[None, :]), kx=1, ky=1)
    F = lambda u, v: u * v + u * u * v - Fraction(3, 2) * u * v * v + Fraction(5, 4) * u * u * v * v  # noqa: E731
    for xa, xb, ya, yb in [(0.5, 2.5, 0.25, 1.75), (3.75, 0.125, 0.0, 3.0), (1, 4, 2.5, 0.5)]:
        q = [Fraction(v) for v in (xa, xb, ya, yb)]
        exact = F(q[1], q[3]) - F(q[0], q[3]) - F(q[1], q[2]) + F(q[0], q[2])
        # dyadic data and bounds: only a few roundings of numbers ~ 1e2
        assert abs(Fraction(s.integral(xa, xb, ya, yb)) - exact) <= 1e-13 * abs(exact)
    # outside the box the spline is taken as zero (FITPACK's dblint): [4, 9] adds nothing
    assert s.integral(2.0, 9.0, 0.0, 3.0) == s.integral(2.0, 4.0, 0.0, 3.0)


def test_integral_of_the_mixed_derivative_is_the_corner_sum():
    """integral over [xa, xb] x [ya, yb] of d2s/dxdy = s(xb, yb) - s(xa, yb) - s(xb, ya) +
    s(xa, ya): partial_derivative and integral checked against evaluation."""
    rng = np.random.default_rng(11)
    for kx, ky in [(2, 2), (3, 3), (5, 3)]:
        x, y, a, _ = _pair(rng, kx, ky, PLACES[1])
        d = a.partial_derivative(1, 1)
        xa, xb = rng.uniform(x[0], x[-1], 2)
        ya, yb = rng.uniform(y[0], y[-1], 2)
        corners = a.ev([xb, xa, xb, xa], [yb, yb, ya, ya]) @ np.array([1.0, -1.0, -1.0, 1.0])
        # the corner sum cancels values of size max|c|; the integral of a derivative of size
        # max|c| / h^2 over an area ~ (8 h)^2: 1e-12 of max|c| * 64
        cmax = np.abs(a.get_coeffs()).max()
        assert abs(d.integral(xa, xb, ya, yb) - corners) <= 64e-12 * cmax
        # and chaining: d/dx of d/dy is the (1, 1) derivative
        e = a.partial_derivative(0, 1).partial_derivative(1, 0)
        assert all(np.array_equal(p, q) for p, q in zip(e.get_knots(), d.get_knots()))
        h = np.diff(x).min() * np.diff(y).min()
        assert np.abs(e.get_coeffs() - d.get_coeffs()).max() <= 1e-12 * cmax / h


def test_partial_derivative_errors_are_scipys_as_invalid_input():
    rng = np.random.default_rng(5)
    x, y, a, b = _pair(rng, 3, 2, PLACES[0])
    assert a.partial_derivative(0, 0) is a and b.partial_derivative(0, 0) is b
    for dx, dy, name in [(3, 0, "dx = 3"), (0, 2, "dy = 2"), (4, 1, "dx = 4")]:
        msg = "order of derivative must be less than degree of spline"
        with pytest.raises(ValueError, match=msg):  # SciPy's class and message ...
            b.partial_derivative(dx, dy)
        with pytest.raises(splinekit.InvalidInputError, match=msg) as e:  # ... and ours
            a.partial_derivative(dx, dy)
        assert name in str(e.value)
    with pytest.raises(ValueError, match="order of derivative must be positive or zero"):
        b.partial_derivative(-1, 0)
    with pytest.raises(splinekit.InvalidInputError, match="dy = -1: order of derivative must "
                       "be positive or zero"):
        a.partial_derivative(0, -1)
    with pytest.raises(TypeError, match="dx"):  # SciPy: a TypeError from slicing
        a.partial_derivative(1.5, 0)
    d = a.partial_derivative(1, 1)
    with pytest.raises(splinekit.InvalidInputError, match="dx = 2"):  # degree 2 left in x
        d.partial_derivative(2, 0)
    for obj in (d, b.partial_derivative(1, 1)):
        with pytest.raises(AttributeError, match="get_residual"):
            obj.get_residual()
        with pytest.raises(AttributeError, match='"fp"'):
            obj.fp  # noqa: B018
    with pytest.raises(splinekit.InvalidInputError, match="xb = nan"):  # SciPy: nan
        a.integral(0.0, math.nan, 0.0, 1.0)
    with pytest.raises(splinekit.InvalidInputError, match="ya = nan"):
        d.integral(0.0, 1.0, math.nan, 1.0)


def test_derived_spline_pickles_and_keeps_its_values():
    rng = np.random.default_rng(8)
    x, y, a, _ = _pair(rng, 5, 3, PLACES[2])
    d = a.partial_derivative(2, 1)
    e = pickle.loads(pickle.dumps(d))
    gx, gy = np.sort(rng.uniform(x[0], x[-1], 4)), np.sort(rng.uniform(y[0], y[-1], 3))
    assert np.array_equal(e(gx, gy), d(gx, gy)) and e.degrees == d.degrees == (3, 2)
    assert e.integral(x[0], x[-1], y[0], y[-1]) == d.integral(x[0], x[-1], y[0], y[-1])
    f = pickle.loads(pickle.dumps(a))
    assert f.integral(x[1], x[3], y[0], y[2]) == a.integral(x[1], x[3], y[0], y[2])


def _gauss(t, k, a, b):
    """Gauss-Legendre nodes and weights on [a, b], k + 1 per knot span inside it (exact for
    the degree-k pieces, which are smooth within a span)."""
    x, w = np.polynomial.legendre.leggauss(k + 1)
    cuts = np.unique(np.clip(np.concatenate([[a, b], t]), min(a, b), max(a, b)))
    nodes, weights = [], []
    for lo, hi in zip(cuts[:-1], cuts[1:]):
        nodes.append((lo + hi) / 2 + (hi - lo) / 2 * x)
        weights.append((hi - lo) / 2 * w)
    sign = 1.0 if b >= a else -1.0
    return np.concatenate(nodes), sign * np.concatenate(weights)


@pytest.mark.parametrize("ku,kv", [(1, 1), (2, 3), (3, 3), (5, 2), (1, 5)])
def test_surface_integral_against_gauss_legendre_quadrature(ku, kv):
    """BSplineSurface.integral against tensor Gauss-Legendre quadrature of the surface's own
    evaluation, one rule per knot span (exact for polynomials; an independent path: evaluation,
    not the basis integrals). Far from the origin the reference is the quadrature of the
    translated copy (knots - offset; the round trip is checked), because quadrature nodes
    rounded at |u| ~ 1e6 would move by 1e-10 on spans of 1e-5 and the reference, not the
    integral, would lose 5 digits. Tolerance 1e-12 of max|c| * area, as for
    RectBivariateSpline (measured < 2e-15)."""
    rng = np.random.default_rng(40 + 10 * ku + kv)
    for offset, scale in [(0.0, 1.0), (1e6, 1e-3), (-1e3, 1e6)]:
        def knots(k, n):
            inner = np.sort(rng.uniform(0.0, 1.0, n - k - 1))
            return offset + scale * np.concatenate([[0.0] * (k + 1), inner, [1.0] * (k + 1)])
        tu, tv = knots(ku, ku + 5), knots(kv, kv + 4)
        assert np.array_equal(tu - offset + offset, tu) and np.array_equal(tv - offset + offset, tv)
        c = rng.uniform(-1, 1, (ku + 5, kv + 4, 3)) * 10.0 ** rng.integers(-2, 3)
        s = splinekit.BSplineSurface(tu, tv, c, ku, kv)
        local = splinekit.BSplineSurface(tu - offset, tv - offset, c, ku, kv)
        cmax = np.abs(c).max()
        (u_lo, u_hi), (v_lo, v_hi) = s.domain_u, s.domain_v
        for _ in range(4):
            u0, u1 = rng.uniform(u_lo, u_hi, 2)
            v0, v1 = rng.uniform(v_lo, v_hi, 2)
            for r in [(u0, u1, v0, v1), (None, None, None, None), (u1, None, v0, None)]:
                a, b, cc, d = (e if e is not None else f
                               for e, f in zip(r, (u_lo, u_hi, v_lo, v_hi)))
                nu, wu = _gauss(tu - offset, ku, a - offset, b - offset)
                nv, wv = _gauss(tv - offset, kv, cc - offset, d - offset)
                ref = np.einsum("i,j,ijd->d", wu, wv, local.grid(nu, nv))
                got = s.integral(*r)
                assert got.shape == (3,)
                assert np.abs(got - ref).max() <= 1e-12 * cmax * abs(b - a) * abs(d - cc)


def test_surface_integral_closed_forms_and_errors():
    # the bilinear patch (u, v, u v) on [0, 2] x [1, 3]: (4 * 2, 2 * 4, 2 * 4) / (1, 1, 1)
    s = splinekit.BSplineSurface([0, 0, 2, 2], [1, 1, 3, 3],
                                 [[[0, 1, 0], [0, 3, 0]], [[2, 1, 2], [2, 3, 6]]], 1, 1)
    assert s.integral().tolist() == [4.0, 8.0, 8.0]  # dyadic: exact
    assert s.integral(2, 0, 1, 3).tolist() == [-4.0, -8.0, -8.0]
    # the surface of a RectBivariateSpline's GridSpline is (x, y, g(x, y)): its z integral is
    # the spline's double integral (Greville control points, equal to rounding)
    rng = np.random.default_rng(9)
    x, y, a, _ = _pair(rng, 3, 5, PLACES[1])
    surf = a.to_grid_spline().to_surface()
    xa, xb, ya, yb = x[1], x[-2], y[2], y[-1]
    cmax = np.abs(a.get_coeffs()).max()
    area = (xb - xa) * (yb - ya)
    got = surf.integral(xa, xb, ya, yb)
    assert abs(got[2] - a.integral(xa, xb, ya, yb)) <= 1e-12 * cmax * area
    # x: the integral of u over the rectangle, (xb^2 - xa^2) / 2 * (yb - ya), written so
    # that the 1e6 offset does not cancel
    assert abs(got[0] - (xb - xa) * (xa + xb) / 2 * (yb - ya)) <= 1e-12 * abs(xa) * area
    with pytest.raises(splinekit.OutOfDomainError, match="v1 = 9"):
        s.integral(0, 1, 1, 9)
    with pytest.raises(splinekit.OutOfDomainError, match="u0 = nan"):
        s.integral(math.nan, 1)
    w = splinekit.BSplineSurface([0, 0, 1, 1], [0, 0, 1, 1], np.ones((2, 2, 3)), 1, 1,
                                 weights=[[1, 2], [2, 1]])
    with pytest.raises(splinekit.InvalidInputError, match="NURBS"):
        w.integral()


def test_call_and_ev_refuse_the_orders_scipy_refuses():
    """SciPy's __call__ and ev (FITPACK's parder, pardeu) refuse dx >= kx, dy >= ky and negative
    orders (ier = 10); so do ours, naming the order. The highest orders allowed agree with
    SciPy's within the derivative tolerance of the header."""
    rng = np.random.default_rng(6)
    x, y, a, b = _pair(rng, 3, 2, PLACES[1])
    for dx, dy, name in [(3, 0, "dx = 3"), (0, 2, "dy = 2"), (4, 1, "dx = 4")]:
        for grid in (True, False):
            with pytest.raises(ValueError):
                b(x[1], y[1], dx=dx, dy=dy, grid=grid)
            with pytest.raises(splinekit.InvalidInputError, match=name + ": order of derivative "
                               "must be less than degree of spline"):
                a(x[1], y[1], dx=dx, dy=dy, grid=grid)
        with pytest.raises(splinekit.InvalidInputError, match=name):
            a.ev(x[1], y[1], dx=dx, dy=dy)
    with pytest.raises(ValueError):
        b(x[1], y[1], dx=-1)
    with pytest.raises(splinekit.InvalidInputError, match="dx = -1: order of derivative must be "
                       "positive or zero"):
        a(x[1], y[1], dx=-1)
    d, e = a.partial_derivative(1, 1), b.partial_derivative(1, 1)  # degrees (2, 1)
    with pytest.raises(ValueError):
        e(x[1], y[1], dy=1)
    with pytest.raises(splinekit.InvalidInputError, match="dy = 1"):
        d(x[1], y[1], dy=1)
    xs, ys = np.linspace(x[0], x[-1], 11), np.linspace(y[0], y[-1], 9)
    cmax = np.abs(a.get_coeffs()).max()
    hx, hy = np.diff(x).min(), np.diff(y).min()
    for dx, dy in [(2, 1), (2, 0), (0, 1)]:
        tol = 1e-12 * cmax / (hx ** dx * hy ** dy)
        assert np.abs(a(xs, ys, dx=dx, dy=dy) - b(xs, ys, dx=dx, dy=dy)).max() <= tol
        assert np.abs(a.ev(xs[:9], ys, dx=dx, dy=dy) - b.ev(xs[:9], ys, dx=dx, dy=dy)).max() <= tol
