# SPDX-License-Identifier: MIT
"""make_smoothing_spline against SciPy's (same call, compared at test time) with lam given
and chosen by GCV, weights, far-from-origin data; smoothing_curve; the bad-input errors.

Tolerance: 1e-10 of max|y| for the values (the issue's bound). Both solve banded SPD systems
in double precision by different formulations (SciPy a natural-spline basis, splinekit
Reinsch's second-derivative system) that round differently by ~1e-13 of the scale on these
well-conditioned data (n <= 200, lam near the GCV optimum). GCV: splinekit replays SciPy's
bounded Brent on (0, n); while the GCV values agree in their leading digits the searches
make the same steps; a parabolic step's vertex moves with the last digits of the values, so
beyond n ~ 100 the two end at different points of the flat minimum: lam within 1e-4
relative, a GCV no worse than at SciPy's lam (1e-8 relative slack), and the splines within
1e-10 of max|y| plus the lam difference times the sensitivity (the difference of the
splines at lam and 1.001 lam, per 1e-3 of lam, doubled: s is not linear in lam).
"""

import numpy as np
import pytest
import scipy.interpolate as si
import scipy.interpolate._bsplines as scipy_bsplines

import splinekit as sk


def data(rng, n, offset=0.0, yscale=1.0):
    x = np.cumsum(rng.uniform(0.1, 1.5, n))
    x = (x - x[0]) / (x[-1] - x[0]) * 10
    y = (np.sin(0.3 * np.pi * x) + 0.3 * rng.normal(size=n)) * yscale
    return x + offset, y


def grid(x):
    return np.r_[np.linspace(x[0], x[-1], 301), x]


def scipy_lam(x, y, w=None):
    """SciPy's spline and the lam its GCV chose (captured from its minimize_scalar call)."""
    seen = {}
    original = scipy_bsplines.minimize_scalar

    def capture(*args, **kwargs):
        res = original(*args, **kwargs)
        seen["lam"] = res.x
        return res

    scipy_bsplines.minimize_scalar = capture
    try:
        spl = si.make_smoothing_spline(x, y, w=w)
    finally:
        scipy_bsplines.minimize_scalar = original
    return spl, seen["lam"]


@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize("lam", [1e-3, 0.1, 3.0])
def test_given_lam_matches_scipy(seed, lam):
    rng = np.random.default_rng(seed)
    x, y = data(rng, 8 + 15 * seed)
    w = rng.uniform(0.2, 3.0, x.size) if seed % 2 else None
    a = sk.make_smoothing_spline(x, y, w=w, lam=lam)
    b = si.make_smoothing_spline(x, y, w=w, lam=lam)
    u = grid(x)
    assert np.max(np.abs(a(u) - b(u))) <= 1e-10 * np.max(np.abs(y))
    assert np.array_equal(a.t, b.t)
    assert a.k == 3 and a.c.shape == b.c.shape


@pytest.mark.parametrize("seed", range(10))
def test_gcv_matches_scipy(seed):
    rng = np.random.default_rng(100 + seed)
    x, y = data(rng, 10 + 19 * seed, offset=1e6 if seed % 3 == 2 else 0.0,
                yscale=1e-8 if seed % 4 == 1 else 1.0)
    w = rng.uniform(0.2, 3.0, x.size) if seed % 2 else None
    b, lam_scipy = scipy_lam(x, y, w)
    a, info = sk.make_smoothing_spline(x, y, w=w, full_output=True)
    assert abs(info["lam"] - lam_scipy) <= 1e-4 * lam_scipy + 1e-4
    _, at_scipy = sk.make_smoothing_spline(x, y, w=w, lam=lam_scipy, full_output=True)
    assert info["gcv"] <= at_scipy["gcv"] * (1 + 1e-8)
    u = grid(x)
    sens = np.max(np.abs(sk.make_smoothing_spline(x, y, w=w, lam=1.001 * lam_scipy)(u) - b(u)))
    # x2: the spline is not linear in lam over that step
    step = abs(info["lam"] - lam_scipy) / (1e-3 * lam_scipy)
    bound = 1e-10 * np.max(np.abs(y)) + 2 * sens * step
    assert np.max(np.abs(a(u) - b(u))) <= bound


def test_trailing_dimensions_share_lam(rng):
    x, y1 = data(rng, 30)
    _, y2 = data(rng, 30)
    y = np.stack([y1, y2], axis=1)
    s = sk.make_smoothing_spline(x, y, lam=0.2)
    assert s(x).shape == (30, 2)
    np.testing.assert_allclose(s(x)[:, 1], si.make_smoothing_spline(x, y2, lam=0.2)(x),
                               rtol=0, atol=1e-10 * np.max(np.abs(y2)))


def test_smoothing_curve(rng):
    t = np.linspace(0, 2 * np.pi, 60)
    pts = np.stack([np.cos(t), np.sin(t)], axis=1) + 0.05 * rng.normal(size=(60, 2))
    c, info = sk.smoothing_curve(pts, full_output=True)
    assert c(np.array([0.0, 0.5, 1.0])).shape == (3, 2)
    assert 2 < info["dof"] < 60 and info["lam"] > 0
    fixed = sk.smoothing_curve(pts, lam=info["lam"])
    np.testing.assert_allclose(fixed(0.3), c(0.3), rtol=0, atol=1e-14)


def test_lam_limits(rng):
    x, y = data(rng, 25)
    # lam = 0: the natural interpolating cubic
    np.testing.assert_allclose(sk.make_smoothing_spline(x, y, lam=0.0)(x), y, rtol=0, atol=1e-12)
    # lam huge: the least-squares line
    line = np.polyval(np.polyfit(x, y, 1), x)
    np.testing.assert_allclose(sk.make_smoothing_spline(x, y, lam=1e12)(x), line, rtol=0,
                               atol=1e-6)


@pytest.mark.parametrize("kwargs, message", [
    ({"lam": -1.0}, "lambda = -1 must be finite and >= 0"),
    ({"w": [1, 1, -2, 1, 1]}, "weights[2] = -2 must be positive"),
    ({"w": [0, 0, 0, 0, 0]}, "weights[0] = 0 must be positive"),
])
def test_bad_input_names_the_value(kwargs, message):
    x, y = np.arange(5.0), np.array([0, 1, 0, 1, 0.0])
    with pytest.raises(sk.InvalidInputError, match=message.replace("[", r"\[").replace("]", r"\]")):
        sk.make_smoothing_spline(x, y, **kwargs)


def test_bad_abscissas():
    with pytest.raises(ValueError, match="duplicate"):
        sk.make_smoothing_spline([0, 1, 1, 2], [0, 1, 2, 3])
    with pytest.raises(ValueError, match="unsorted"):
        sk.make_smoothing_spline([0, 2, 1, 3], [0, 1, 2, 3])
    with pytest.raises(ValueError, match="at least 3 points"):
        sk.make_smoothing_spline([0, 1], [0, 1])
