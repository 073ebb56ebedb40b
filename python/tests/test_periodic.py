# SPDX-License-Identifier: MIT
"""Periodic splines from Python: make_interp_spline(bc_type='periodic') against SciPy 1.10
(k = 2..5 knots and coefficients, k = 1 values), extrapolate='periodic' on the forms,
interpolate_closed_curve and fit_periodic (against a dense numpy lstsq)."""
import numpy as np
import pytest
import scipy.interpolate as si

import splinekit as sk
from conftest import close


def periodic_data(rng, n, offset=0.0, scale=1.0, cols=None):
    x = offset + scale * np.cumsum(rng.uniform(0.2, 1.5, n))
    y = rng.normal(size=(n,) if cols is None else (n, cols))
    y[-1] = y[0]
    return x, y


@pytest.mark.parametrize("k", [1, 2, 3, 4, 5])
@pytest.mark.parametrize("offset,scale", [(0.0, 1.0), (1e6, 1.0), (0.0, 1e-8), (0.0, 1e8)])
def test_make_interp_spline_periodic_matches_scipy(rng, k, offset, scale):
    for n in (k + 1 if k > 1 else 3, k + 5, 31):
        x, y = periodic_data(rng, n, offset, scale, cols=2)
        a = sk.make_interp_spline(x, y, k, bc_type="periodic")
        b = si.make_interp_spline(x, y, k, bc_type="periodic")
        assert a.extrapolate == "periodic"
        if k >= 2:  # SciPy's k = 1 takes clamped knots (the same function on the domain)
            np.testing.assert_array_equal(a.t, b.t)
            # both solve the same well-conditioned cyclic system: 1e-12 of max |c|
            close(a.c, b.c, np.abs(b.c).max(), ulps=4500)
        lo, hi = x[0], x[-1]
        b.extrapolate = "periodic"
        xs = np.r_[rng.uniform(lo, hi, 200), rng.uniform(lo - 2 * (hi - lo), hi + 2 * (hi - lo), 50)]
        # 1e-12 of the values' scale (plus the wrap's 4 ulps of |x| times the slope outside)
        slope = np.abs(b(xs, 1)).max() * 2
        ref = b(xs)
        tol = 1e-12 * np.abs(ref).max() + slope * 4 * np.finfo(float).eps * max(abs(lo), abs(hi))
        assert np.abs(a(xs) - ref).max() <= tol


def test_make_interp_spline_periodic_shapes_and_axis(rng):
    x, _ = periodic_data(rng, 12)
    y = rng.normal(size=(3, 12, 2))
    y[:, -1] = y[:, 0]
    a = sk.make_interp_spline(x, y, 3, bc_type="periodic", axis=1)
    b = si.make_interp_spline(x, y, 3, bc_type="periodic", axis=1)
    xs = rng.uniform(x[0] - 5, x[-1] + 5, (4, 5))
    assert a(xs).shape == b(xs).shape == (3, 4, 5, 2)
    close(a(xs), b(xs), 10, ulps=4500)


def test_periodic_errors_are_scipys(rng):
    x, y = periodic_data(rng, 8)
    y[-1] = y[0] + 0.5
    with pytest.raises(ValueError, match=r"y\[0\]\[0\] = .* and y\[7\]\[0\] = "):
        sk.make_interp_spline(x, y, 3, bc_type="periodic")
    y[-1] = y[0]
    with pytest.raises(NotImplementedError):
        sk.make_interp_spline(x, y, 3, t=np.r_[x[0], x, x[-1]], bc_type="periodic")
    with pytest.raises(sk.InvalidInputError, match="needs at least 8 points"):
        sk.make_interp_spline(x[:5], np.r_[y[:4], y[0]], 7, bc_type="periodic")


def test_extrapolate_periodic_is_accurate_far_away(rng):
    # the core's fmod wrap: s(u + m T) = s(u) to the rounding of u + m T itself
    x, y = periodic_data(rng, 10)
    s = sk.make_interp_spline(x, y, 3, bc_type="periodic")
    period = x[-1] - x[0]
    u = rng.uniform(x[0], x[-1], 100)
    for m in (1, -3, 1000, -10**6):
        um = u + m * period
        err = np.abs(s(um) - s(u)).max()
        slope = np.abs(s(u, 1)).max() * 2
        assert err <= slope * 8 * np.finfo(float).eps * np.abs(um).max() + 1e-14
    # hi is lo again
    assert s(x[-1], extrapolate="periodic") == s(x[0])
    assert s(x[-1], 3, extrapolate="periodic") == s(x[0], 3)


def test_closed_curve(rng):
    pts = np.array([[0, 0], [2, 0.5], [3, 2], [1.5, 3.5], [-0.5, 2]])
    for kind in ("uniform", "chord_length", "centripetal"):
        c = sk.interpolate_closed_curve(pts, 3, kind)
        assert c.extrapolate == "periodic"
        for j in range(3):
            close(c(1.0, j, extrapolate=False), c(0.0, j), 1e3, ulps=10**4)
        close(c(0.0), pts[0], 4)
    with pytest.raises(ValueError, match="parameterization"):
        sk.interpolate_closed_curve(pts, 3, "chordal")


def test_fit_periodic_matches_dense_lstsq(rng):
    k, count = 3, 10
    lo, hi = 1.0, 8.0
    tau = lo + (hi - lo) * (np.arange(count + 1) / count)
    x = rng.uniform(lo, hi, 80)
    y = np.sin(2 * np.pi * (x - lo) / (hi - lo)) + 0.1 * rng.normal(size=80)
    w = rng.uniform(0.5, 2, 80)
    s = sk.fit_periodic(x, y, tau, k, w)
    t = s.t
    dense = si.BSpline.design_matrix(x, t, k).toarray()
    a = dense[:, :count].copy()
    a[:, :k] += dense[:, count:]
    c, *_ = np.linalg.lstsq(a * w[:, None], y * w, rcond=None)
    # normal equations vs SVD on a design matrix of condition ~10: 1e-12 of max |c|
    close(s.c[:count], c, np.abs(c).max(), ulps=4500)
    close(s.c[count:], c[:k], np.abs(c).max(), ulps=4500)
