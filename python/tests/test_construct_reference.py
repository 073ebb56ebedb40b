# SPDX-License-Identifier: MIT
"""Issue 13's construction targets against SciPy 1.10 at test time, to 1e-12: make_interp_spline
of degree 2..7 (solved without pivoting since the pyspeed branch) with SciPy's knots, given
knots and derivative end conditions, and PchipInterpolator (one streaming pass), on many
random cases with abscissas far from the origin (1e6) and badly scaled (1e-8 .. 1e8)."""

import numpy as np
import pytest
import scipy.interpolate as si

import splinekit as sk

# Both libraries solve the same collocation system backward stably (SciPy: LAPACK gbsv with
# partial pivoting; splinekit: elimination without pivoting, stable for these totally
# positive matrices). For sites whose spacing varies by at most 3x the system's condition
# number stays below ~10^2, so the solutions agree to ~1e-14 of max |y| (observed <= 4e-15);
# 1e-12 is the bound, with margin. PCHIP has no system: the two agree to rounding.
TOL = 1e-12


def sites(rng, n, offset, scale):
    return offset + scale * np.cumsum(rng.uniform(0.5, 1.5, n))


def rel(a, b):
    return np.abs(np.asarray(a) - np.asarray(b)).max() / max(np.abs(b).max(), 1e-300)


CASES = [(k, off, sc) for k in range(2, 8) for off in (0.0, 1e6) for sc in (1e-8, 1.0, 1e8)]


@pytest.mark.parametrize("k,offset,scale", CASES)
def test_make_interp_spline_matches_scipy(k, offset, scale):
    rng = np.random.default_rng(1000 * k + int(np.log10(scale)) + (7 if offset else 0))
    for _ in range(6):
        n = int(rng.integers(k + 2, 300))
        x = sites(rng, n, offset, scale)
        y = rng.normal(size=(n, int(rng.integers(1, 4)))) * 1e3
        a = sk.make_interp_spline(x, y, k=k)
        # SciPy 1.10 refuses even k >= 4 without t: give it splinekit's (SciPy's k = 2 rule)
        b = si.make_interp_spline(x, y, k=k, t=a.t if k % 2 == 0 and k >= 4 else None)
        assert np.abs(a.t - b.t).max() <= 4e-16 * np.abs(x).max()
        u = rng.uniform(x[0], x[-1], 500)
        assert rel(a(u), b(u)) < TOL, (k, n, offset, scale)
        assert rel(a.c, b.c) < TOL, (k, n, offset, scale)


@pytest.mark.parametrize("k", [3, 5, 7])
@pytest.mark.parametrize("scale", [1e-8, 1.0, 1e8])
def test_make_interp_spline_derivative_ends(k, scale):
    rng = np.random.default_rng(77 + k)
    half = (k - 1) // 2
    for _ in range(6):
        n = int(rng.integers(k + 2, 200))
        x = sites(rng, n, 1e6 * scale, scale)
        y = rng.normal(size=n)
        # (k - 1) / 2 conditions at each end, derivative values in the data's units
        left = [(o, float(rng.normal()) / scale**o) for o in range(1, half + 1)]
        right = [(o, float(rng.normal()) / scale**o) for o in range(1, half + 1)]
        a = sk.make_interp_spline(x, y, k=k, bc_type=(left, right))
        # every condition holds (closed form): values at x to 1e-12, derivatives in units of
        # 1/scale^o to 1e-10 (order o amplifies the control points' rounding by ~(k/h)^o,
        # observed <= 3e-13)
        assert np.abs(a(x) - y).max() < TOL, (k, n, scale)
        for end, conds in ((x[0], left), (x[-1], right)):
            for o, v in conds:
                assert abs(a(end, o) - v) * scale**o < TOL * 1e2, (k, n, scale, o)
        if scale > 1.0:
            # SciPy 1.10 does not scale its rows: at x ~ 1e14 with spacing 1e8 its own
            # derivative conditions are off by up to 1e8 (k = 7), so it is no reference here
            continue
        b = si.make_interp_spline(x, y, k=k, bc_type=(left, right))
        u = rng.uniform(x[0], x[-1], 500)
        assert rel(a(u), b(u)) < TOL, (k, n, scale)


@pytest.mark.parametrize("k", [4, 5, 6])
def test_make_interp_spline_given_knots_match_scipy(k):
    rng = np.random.default_rng(5 + k)
    for _ in range(6):
        n = int(rng.integers(k + 4, 200))
        x = sites(rng, n, 1e6, 1.0)
        y = rng.normal(size=n)
        # averaged knots (The NURBS Book 9.8): Schoenberg-Whitney holds
        inner = np.array([x[j:j + k].mean() for j in range(1, n - k)])
        t = np.r_[[x[0]] * (k + 1), inner, [x[-1]] * (k + 1)]
        a, b = sk.make_interp_spline(x, y, k=k, t=t), si.make_interp_spline(x, y, k=k, t=t)
        u = rng.uniform(x[0], x[-1], 500)
        assert rel(a(u), b(u)) < TOL, (k, n)


@pytest.mark.parametrize("offset", [0.0, 1e6])
@pytest.mark.parametrize("scale", [1e-8, 1.0, 1e8])
def test_pchip_matches_scipy(offset, scale):
    rng = np.random.default_rng(31 + int(np.log10(scale)) + (5 if offset else 0))
    for n in (3, 4, 100, 512, 513, 514, 2000):
        x = sites(rng, n, offset, scale)
        y = np.cumsum(rng.choice([0.0, 1.0, -1.0], n) * rng.uniform(0, 1, n)) * 1e3  # flat runs
        a, b = sk.PchipInterpolator(x, y), si.PchipInterpolator(x, y)
        u = rng.uniform(x[0], x[-1], 500)
        assert rel(a(u), b(u)) < TOL, (n, offset, scale)
        assert rel(a.c, b.c) < TOL, (n, offset, scale)
        assert a(x[-1]) == y[-1]
