# SPDX-License-Identifier: MIT
"""Agreement with SciPy on the same inputs: every constructor with a SciPy counterpart, every
bc_type, derivatives, extrapolation modes, shapes and axes, far-from-origin and badly scaled
data.

Tolerance: both libraries compute the same piecewise polynomials in double precision by
different operation orders (splinekit solves its own banded systems, evaluates B-splines by
span Taylor polynomials); the differences are rounding, bounded here by 64 eps * scale, where
scale is max|y| times the derivative's natural factor (1/h^nu for spacing h) and, for
badly conditioned data, the condition of the data (stated per test). 64 eps ~ 1.4e-14.
"""

import numpy as np
import pytest
import scipy.interpolate as si

import splinekit as sk
from conftest import close

BCS = ["not-a-knot", "natural", "clamped", ((1, 0.5), (2, -1.0)), ((2, 0.25), "natural"),
       ("clamped", (1, -2.0))]


def data(rng, n=12, shift=0.0, scale=1.0):
    x = shift + np.cumsum(rng.uniform(0.2, 1.5, n)) * scale
    y = np.sin(x / scale) + rng.normal(0, 0.1, n)
    return x, y


def grid(x, pad=0.3):
    w = x[-1] - x[0]
    return np.r_[np.linspace(x[0] - pad * w, x[-1] + pad * w, 301), x]


@pytest.mark.parametrize("bc", BCS)
@pytest.mark.parametrize("nu", [0, 1, 2, 3])
def test_cubic_spline_every_bc(rng, bc, nu):
    x, y = data(rng)
    a, b = sk.CubicSpline(x, y, bc_type=bc), si.CubicSpline(x, y, bc_type=bc)
    xs = grid(x)
    h = np.diff(x).min()
    close(a(xs, nu), b(xs, nu), np.abs(y).max() * 30 / h ** nu)
    close(a.c, b.c, np.abs(y).max() * 30 / h ** 3)
    np.testing.assert_array_equal(a.x, b.x)


def test_cubic_spline_periodic(rng):
    x, y = data(rng)
    y[-1] = y[0]
    a, b = sk.CubicSpline(x, y, bc_type="periodic"), si.CubicSpline(x, y, bc_type="periodic")
    assert a.extrapolate == b.extrapolate == "periodic"
    xs = grid(x, pad=1.5)
    for nu in range(3):
        close(a(xs, nu), b(xs, nu), 1e3 * np.abs(y).max())


@pytest.mark.parametrize("n", [2, 3, 4])
def test_cubic_spline_few_points(rng, n):
    x, y = data(rng, n)
    for bc in ["not-a-knot", "natural", "clamped"]:
        close(sk.CubicSpline(x, y, bc_type=bc)(grid(x)), si.CubicSpline(x, y, bc_type=bc)(grid(x)),
              100 * np.abs(y).max())


@pytest.mark.parametrize("axis", [0, 1, 2, -1])
def test_shapes_and_axis(rng, axis):
    x = np.sort(rng.uniform(0, 10, 9))
    y = rng.normal(size=(9, 2, 3))
    y = np.moveaxis(y, 0, axis)
    xs = rng.uniform(-1, 11, (4, 5))
    for ours, theirs in [(sk.CubicSpline, si.CubicSpline), (sk.PchipInterpolator, si.PchipInterpolator),
                         (sk.Akima1DInterpolator, si.Akima1DInterpolator)]:
        a, b = ours(x, y, axis=axis), theirs(x, y, axis=axis)
        ra, rb = a(xs), b(xs)
        assert ra.shape == rb.shape
        close(ra, rb, 1e3)
        assert a.c.shape == b.c.shape and a.axis == b.axis
    a, b = sk.make_interp_spline(x, y, k=3, axis=axis), si.make_interp_spline(x, y, k=3, axis=axis)
    assert a(xs).shape == b(xs).shape and a.c.shape == b.c.shape
    close(a(xs), b(xs), 1e3)
    assert sk.CubicSpline(x, y, axis=axis)(2.5).shape == si.CubicSpline(x, y, axis=axis)(2.5).shape


@pytest.mark.parametrize("k", [1, 2, 3, 4, 5, 7])
def test_make_interp_spline(rng, k):
    x, y = data(rng, 20)
    a = sk.make_interp_spline(x, y, k=k)
    if k % 2 == 0 and k >= 4:  # SciPy 1.10 refuses even k >= 4 without t; give it ours
        b = si.make_interp_spline(x, y, k=k, t=a.t)
    else:
        b = si.make_interp_spline(x, y, k=k)
    np.testing.assert_allclose(a.t, b.t, rtol=0, atol=4e-16 * np.abs(x).max())
    xs = grid(x)
    h = np.diff(x).min()
    for nu in range(min(k, 3) + 1):
        close(a(xs, nu), b(xs, nu), np.abs(y).max() * 10 ** (k / 2 + 1) / h ** nu)


@pytest.mark.parametrize("bc", ["natural", "clamped", ([(1, 2.0)], [(2, -1.0)])])
def test_make_interp_spline_bc(rng, bc):
    x, y = data(rng, 15)
    a, b = sk.make_interp_spline(x, y, k=3, bc_type=bc), si.make_interp_spline(x, y, k=3, bc_type=bc)
    close(a(grid(x)), b(grid(x)), 1e3 * np.abs(y).max())
    close(a.c, b.c, 1e3 * np.abs(y).max())


def test_make_interp_spline_given_knots(rng):
    x, y = data(rng, 10)
    t = np.r_[[x[0]] * 4, x[2:-2], [x[-1]] * 4]
    a, b = sk.make_interp_spline(x, y, k=3, t=t), si.make_interp_spline(x, y, k=3, t=t)
    close(a(grid(x)), b(grid(x)), 1e3 * np.abs(y).max())


@pytest.mark.parametrize("weighted", [False, True])
def test_make_lsq_spline(rng, weighted):
    x = np.sort(rng.uniform(0, 10, 200))
    y = np.cos(x) + rng.normal(0, 0.1, x.size)
    t = np.r_[[0] * 4, np.linspace(1, 9, 7), [10] * 4]
    w = rng.uniform(0.5, 2, x.size) if weighted else None
    a, b = sk.make_lsq_spline(x, y, t, k=3, w=w), si.make_lsq_spline(x, y, t, k=3, w=w)
    close(a.c, b.c, 1e3)
    close(a(grid(x)), b(grid(x)), 1e3)


def test_bspline_and_ppoly_direct(rng):
    k = 5
    t = np.r_[[0.0] * k, np.sort(rng.uniform(0, 1, 30)), [1.0] * k]
    t = np.r_[0.0, t, 1.0]
    c = rng.normal(size=(t.size - k - 1, 2))
    a, b = sk.BSpline(t, c, k), si.BSpline(t, c, k)
    xs = rng.uniform(-0.2, 1.2, 1000)
    for nu in range(k + 2):
        for ext in [True, False]:
            scale = 1e3 * 30.0 ** (nu * 1.5)
            close(a(xs, nu, extrapolate=ext), b(xs, nu, extrapolate=ext), scale)
    pb = si.PPoly.from_spline(si.BSpline(t, c[:, 0], k))
    pa = sk.PPoly(pb.c, pb.x)
    close(pa(xs), pb(xs), 1e3)
    close(pa.derivative(2)(xs), pb.derivative(2)(xs), 1e7)
    d = a.derivative(2)
    assert d.k == 3
    close(d(xs), b.derivative(2)(xs), 1e7)


def test_bspline_periodic_extrapolation(rng):
    t = np.arange(-3.0, 11.0)
    c = rng.normal(size=t.size - 4)
    a, b = sk.BSpline(t, c, 3, extrapolate="periodic"), si.BSpline(t, c, 3, extrapolate="periodic")
    xs = rng.uniform(-20, 20, 500)
    close(a(xs), b(xs), 1e3)


def test_pchip_akima_makima(rng):
    x, y = data(rng, 30)
    y[5:9] = 1.0  # flat run: zero slopes, Akima's degenerate weights
    xs = grid(x)
    close(sk.PchipInterpolator(x, y)(xs), si.PchipInterpolator(x, y)(xs), 100)
    close(sk.PchipInterpolator(x, y)(xs, 1), si.PchipInterpolator(x, y)(xs, 1), 1e4)
    a, b = sk.Akima1DInterpolator(x, y), si.Akima1DInterpolator(x, y)
    close(a(xs), b(xs), 100)
    close(a(xs, extrapolate=True), b(xs, extrapolate=True), 100)


def test_makima_formula(rng):
    """makima slopes: weights |m_{i+1} - m_i| + |m_{i+1} + m_i| / 2 (SciPy >= 1.13 method)."""
    x, y = data(rng, 12)
    m = np.diff(y) / np.diff(x)
    mm = np.r_[2 * m[0] - m[1], m[0], m, m[-1], 2 * m[-1] - m[-2]]
    mm[0], mm[1] = 3 * m[0] - 2 * m[1], 2 * m[0] - m[1]
    mm[-1], mm[-2] = 3 * m[-1] - 2 * m[-2], 2 * m[-1] - m[-2]
    dm = np.abs(np.diff(mm))
    pm = np.abs(mm[1:] + mm[:-1])
    f1 = dm[2:] + 0.5 * pm[2:]
    f2 = dm[:-2] + 0.5 * pm[:-2]
    s = np.where(f1 + f2 > 0, (f1 * mm[1:-2] + f2 * mm[2:-1]) / np.where(f1 + f2 > 0, f1 + f2, 1),
                 0.5 * (mm[1:-2] + mm[2:-1]))
    ref = si.CubicHermiteSpline(x, y, s)
    close(sk.Akima1DInterpolator(x, y, method="makima")(x[0] + (x[-1] - x[0]) * np.linspace(0, 1, 200)),
          ref(x[0] + (x[-1] - x[0]) * np.linspace(0, 1, 200)), 100)


@pytest.mark.parametrize("shift,scale", [(1e6, 1.0), (-3e8, 1e-3), (0.0, 1e-9), (0.0, 1e9)])
def test_far_from_origin_and_badly_scaled(rng, shift, scale):
    """Condition: evaluating in local coordinates s = x - x_i costs a relative error of
    eps * |x| / h in s, so the tolerance is scaled by |x|_max / h_min."""
    x, y = data(rng, 16, shift, scale)
    y = y * 1e5
    cond = np.abs(x).max() / np.diff(x).min()
    xs = np.linspace(x[0], x[-1], 200)
    for bc in ["not-a-knot", "natural"]:
        close(sk.CubicSpline(x, y, bc_type=bc)(xs), si.CubicSpline(x, y, bc_type=bc)(xs),
              100 * np.abs(y).max() * cond)
    close(sk.make_interp_spline(x, y)(xs), si.make_interp_spline(x, y)(xs),
          100 * np.abs(y).max() * cond)
    close(sk.PchipInterpolator(x, y)(xs), si.PchipInterpolator(x, y)(xs), 100 * np.abs(y).max() * cond)


def test_float32_and_out(rng):
    x, y = data(rng)
    a = sk.CubicSpline(x, y)
    xs = rng.uniform(x[0], x[-1], (7, 3)).astype(np.float32)
    r = a(xs)
    assert r.dtype == np.float64 and r.shape == (7, 3)
    close(r, si.CubicSpline(x, y)(xs), 100)
    out = np.empty((7, 3))
    assert a(xs, out=out) is out
    np.testing.assert_array_equal(out, r)
    assert np.ndim(a(1.5)) == 0 and np.ndim(si.CubicSpline(x, y)(1.5)) == 0
    xt = rng.uniform(x[0], x[-1], (6, 4))[:, ::2]  # not contiguous: converted
    close(a(xt), si.CubicSpline(x, y)(xt), 100)
    with pytest.raises(ValueError):
        a(xs, out=np.empty((3, 7)))
    with pytest.raises(TypeError):
        a(xs, out=np.empty((7, 3), dtype=np.float32))


def test_threads_same_values(rng):
    x, y = data(rng, 100)
    a = sk.CubicSpline(x, y)
    xs = rng.uniform(x[0], x[-1], 200_000)
    np.testing.assert_array_equal(a(xs, threads=2), a(xs))
