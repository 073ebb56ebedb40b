# SPDX-License-Identifier: MIT
"""Gridded data from Python against SciPy 1.10 at test time: RectBivariateSpline (s = 0),
RegularGridInterpolator (linear, slinear, cubic, quintic) and make_interp_spline applied per
axis (the reference for GridSpline's end conditions).

Tolerance: 1e-12 of the largest |value| (derivatives: times 1/h^k for the grid spacing h).
Both libraries solve the same banded collocation systems with backward-stable
eliminations; the systems' condition numbers are below ~100 for these degrees, so the
differences are ~1e-14 of the scale — 1e-12 leaves margin on the badly scaled grids and
is still far below any interpolation error.
"""
import pickle

import numpy as np
import pytest
import scipy.interpolate as si

import splinekit

PLACES = [  # (x offset, x spacing scale, y offset, y spacing scale)
    (0.0, 1.0, 0.0, 1.0),
    (1e6, 1.0, -1e6, 1.0),
    (0.0, 1e-6, 0.0, 1e6),
    (1e6, 1e-3, 0.0, 1e6),
]


def _axis(rng, n, offset, scale):
    return offset + scale * np.cumsum(rng.uniform(0.5, 1.5, n))


def _values(rng, shape):
    return rng.uniform(-1, 1, shape) * 10.0 ** rng.integers(-3, 4)


def _check(got, ref, scale):
    got, ref = np.asarray(got), np.asarray(ref)
    assert got.shape == ref.shape, (got.shape, ref.shape)
    assert np.array_equal(np.isnan(got), np.isnan(ref))  # fill_value=nan where SciPy has it
    ok = ~np.isnan(ref)
    assert np.abs(got[ok] - ref[ok]).max(initial=0.0) <= 1e-12 * scale


@pytest.mark.parametrize("kx,ky", [(1, 1), (3, 3), (2, 3), (5, 1), (3, 5), (2, 2)])
@pytest.mark.parametrize("place", PLACES)
def test_rect_bivariate_spline_agrees_with_scipy(kx, ky, place):
    rng = np.random.default_rng(kx * 10 + ky + int(place[1] * 7))
    x = _axis(rng, 9, place[0], place[1])
    y = _axis(rng, 8, place[2], place[3])
    z = _values(rng, (9, 8))
    a, b = splinekit.RectBivariateSpline(x, y, z, kx=kx, ky=ky), si.RectBivariateSpline(
        x, y, z, kx=kx, ky=ky)
    # FITPACK's knots for s = 0 are make_interp_spline's: the same doubles
    for ta, tb in zip(a.get_knots(), b.get_knots()):
        assert np.array_equal(ta, tb)
    scale = np.abs(z).max()
    _check(a.get_coeffs(), b.get_coeffs(), scale * 100)  # coefficients: the solve's condition
    hx, hy = np.diff(x).min(), np.diff(y).min()
    gx = np.sort(rng.uniform(x[0], x[-1], 7))
    gy = np.sort(rng.uniform(y[0], y[-1], 5))
    for dx, dy in [(0, 0), (1, 0), (0, 1), (1, 1)]:
        if dx > kx - 1 and dx > 0 or dy > ky - 1 and dy > 0:
            continue  # FITPACK's derivatives of order k (piecewise constant): skip the jumps
        s = scale / hx**dx / hy**dy
        _check(a(gx, gy, dx=dx, dy=dy), b(gx, gy, dx=dx, dy=dy), s)
        px, py = rng.uniform(x[0], x[-1], 11), rng.uniform(y[0], y[-1], 11)
        _check(a.ev(px, py, dx, dy), b.ev(px, py, dx, dy), s)
        _check(a(px, py, dx, dy, grid=False), b(px, py, dx, dy, grid=False), s)


def test_rect_bivariate_spline_shapes_and_clamping_like_scipy():
    rng = np.random.default_rng(2)
    x, y = np.arange(6.0), np.arange(7.0)
    z = rng.uniform(-1, 1, (6, 7))
    a, b = splinekit.RectBivariateSpline(x, y, z), si.RectBivariateSpline(x, y, z)
    s = np.abs(z).max()
    for args, kw in [((0.5, 0.5), {}), (([0.5], [1, 2]), {}), (([], [1.0]), {}),
                     ((0.5, 0.5), {"grid": False}), ((np.ones((2, 1)), [1, 2, 3]), {"grid": False}),
                     (([-1.0, 2.0, 9.0], [-3.0, 8.0]), {}),  # outside: FITPACK clamps
                     (([-1.0, 9.0], [-3.0, 8.0]), {"dx": 1, "grid": False})]:
        _check(a(*args, **kw), b(*args, **kw), s * 10)
    _check(a.ev(0.5, 0.5), b.ev(0.5, 0.5), s)
    with pytest.raises(ValueError, match="x must be strictly increasing when `grid` is True"):
        a([2.0, 1.0], [1.0])
    assert a.degrees == b.degrees and a.get_residual() == 0.0


def test_rect_bivariate_spline_refusals_name_the_argument():
    x, y, z = np.arange(5.0), np.arange(6.0), np.zeros((5, 6))
    with pytest.raises(ValueError, match="s = 0.5"):
        splinekit.RectBivariateSpline(x, y, z, s=0.5)
    with pytest.raises(ValueError, match="kx = 4"):
        splinekit.RectBivariateSpline(x, y, z, kx=4)
    with pytest.raises(ValueError, match=r"bbox\[1\]"):
        splinekit.RectBivariateSpline(x, y, z, bbox=[0, 9, None, None])
    with pytest.raises(ValueError, match="x must be strictly increasing"):
        splinekit.RectBivariateSpline(x[::-1], y, z)
    with pytest.raises(ValueError, match="y dimension of z"):
        splinekit.RectBivariateSpline(x, y, z[:, :4])
    z[2, 3] = np.nan
    with pytest.raises(splinekit.InvalidInputError, match="values"):
        splinekit.RectBivariateSpline(x, y, z)
    with pytest.raises(splinekit.InvalidInputError):  # too few points for the degree
        splinekit.RectBivariateSpline(x[:3], y, z[:3], kx=3)


@pytest.mark.parametrize("method", ["linear", "slinear", "cubic", "quintic"])
@pytest.mark.parametrize("place", PLACES[:3])
def test_regular_grid_interpolator_agrees_with_scipy(method, place):
    rng = np.random.default_rng(len(method) + int(place[0] % 7))
    pts = (_axis(rng, 7, place[0], place[1]), _axis(rng, 6, place[2], place[3]),
           _axis(rng, 6, 0.0, 1.0))
    v = _values(rng, (7, 6, 6))
    a = splinekit.RegularGridInterpolator(pts, v, method=method)
    b = si.RegularGridInterpolator(pts, v, method=method)
    xi = np.stack([rng.uniform(p[0], p[-1], (4, 5)) for p in pts], axis=-1)
    xi[0, 0] = [p[0] for p in pts]  # a corner
    _check(a(xi), b(xi), np.abs(v).max())
    _check(a(xi[1, 1]), b(xi[1, 1]), np.abs(v).max())  # one point: shape (1,)
    _check(a(tuple(xi[..., i] for i in range(3))), b(tuple(xi[..., i] for i in range(3))),
           np.abs(v).max())


def test_regular_grid_interpolator_trailing_dims_descending_and_bounds():
    rng = np.random.default_rng(4)
    x, y = np.linspace(0, 1, 6), np.linspace(3, -2, 7)  # y descending
    v = rng.uniform(-1, 1, (6, 7, 2, 3))
    xi = np.stack([rng.uniform(0, 1, 9), rng.uniform(-2, 3, 9)], axis=-1)
    for m in ("cubic", "linear"):
        a = splinekit.RegularGridInterpolator((x, y), v, method=m)
        b = si.RegularGridInterpolator((x, y), v, method=m)
        _check(a(xi), b(xi), 1.0)
        _check(a(xi, method="quintic"), b(xi, method="quintic"), 1.0)
    out = np.array([[0.5, 4.0], [-0.5, 0.0], [0.5, 0.5]])
    for fill in (np.nan, None, 7.0):
        a = splinekit.RegularGridInterpolator((x, y), v[..., 0, 0], "cubic", False, fill)
        b = si.RegularGridInterpolator((x, y), v[..., 0, 0], "cubic", False, fill)
        _check(a(out), b(out), 100.0)  # extrapolation: the end cubics, further from the data
    a = splinekit.RegularGridInterpolator((x, y), v[..., 0, 0], "cubic")
    with pytest.raises(ValueError, match="out of bounds in dimension 1"):
        a(out[:1])
    with pytest.raises(ValueError, match="nearest"):
        splinekit.RegularGridInterpolator((x, y), v, method="nearest")
    with pytest.raises(ValueError, match="NaN"):
        a([[np.nan, 0.0]])


def test_interpolate_grid_end_conditions_agree_with_make_interp_spline_per_axis():
    rng = np.random.default_rng(5)
    x = np.cumsum(rng.uniform(0.5, 1.5, 8))
    y = np.linspace(0, 2 * np.pi, 9)
    z = np.cumsum(rng.uniform(0.5, 1.5, 7)) + 1e6
    v = rng.uniform(-1, 1, (8, 9, 7))
    v[:, -1, :] = v[:, 0, :]  # periodic along y
    bcs = ["natural", "periodic", ((1, 0.5), (1, -2.0))]
    ks = [3, 4, 3]
    g = splinekit.interpolate_grid([x, y, z], v, ks, bcs)
    # reference: make_interp_spline along axis 0, 1, 2 in turn on the coefficient array
    c = v
    for ax, (pts, k, bc) in enumerate(zip([x, y, z], ks, bcs)):
        if isinstance(bc, tuple):
            n = c.shape[:ax] + c.shape[ax + 1:]
            bc = ([(1, np.full(n, bc[0][1]))], [(1, np.full(n, bc[1][1]))])
        sp = si.make_interp_spline(pts, np.moveaxis(c, ax, 0), k=k, bc_type=bc)
        # the knots: the same rule (not-a-knot, periodic, midpoints for k = 4) on the data
        assert np.abs(sp.t - g.t[ax]).max() <= 1e-12 * np.abs(pts).max()
        c = np.moveaxis(sp.c, 0, ax)
    _check(g.c, c, 100 * np.abs(v).max())
    pts = np.stack([rng.uniform(x[0], x[-1], 30), rng.uniform(0, 2 * np.pi, 30),
                    rng.uniform(z[0], z[-1], 30)], axis=-1)
    ref = splinekit.GridSpline(g.t, c, ks, periodic=[False, True, False])(pts)
    _check(g(pts), ref, np.abs(v).max())
    assert g.periodic == (False, True, False) and g.k == (3, 4, 3)
    # the periodic axis wraps
    shifted = pts + [0, 2 * np.pi, 0]
    _check(g(shifted), g(pts), 1e3 * np.abs(v).max())


def test_grid_spline_reproduces_polynomials_grid_and_pickle():
    x, y = np.linspace(-1, 2, 6), np.linspace(0, 3, 5)
    X, Y = np.meshgrid(x, y, indexing="ij")
    g = splinekit.interpolate_grid([x, y], X**3 * Y**2 - X * Y)
    px, py = np.linspace(-1, 2, 7), np.linspace(0, 3, 4)
    PX, PY = np.meshgrid(px, py, indexing="ij")
    # a cubic spline reproduces cubics exactly: rounding of O(10) values, 1e-13
    assert np.abs(g.grid(px, py) - (PX**3 * PY**2 - PX * PY)).max() <= 1e-12
    assert np.abs(g.grid(px, py, nu=(1, 1)) - (6 * PX**2 * PY - 1)).max() <= 1e-11
    pts = np.stack([PX, PY], axis=-1)
    assert np.array_equal(g(pts), g.grid(px, py)) or np.abs(g(pts) - g.grid(px, py)).max() <= 1e-13
    h = pickle.loads(pickle.dumps(g))
    assert np.array_equal(h(pts), g(pts)) and h.k == g.k
    srf = g.to_surface()
    p = srf(0.3, 1.7)
    assert np.abs(p - [0.3, 1.7, 0.3**3 * 1.7**2 - 0.3 * 1.7]).max() <= 1e-12
    with pytest.raises(splinekit.OutOfDomainError, match="y = 3.5"):
        g([0.0, 3.5], extrapolate="raise")
    with pytest.raises(ValueError, match="values has shape"):
        splinekit.interpolate_grid([x, y], np.zeros((5, 5)))
    with pytest.raises(splinekit.InvalidInputError, match="axis 0"):
        splinekit.interpolate_grid([x, y], X, [2, 3], ["natural", None])
    assert "GridSpline(2 variables" in repr(g)
