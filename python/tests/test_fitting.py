# SPDX-License-Identifier: MIT
"""splrep / splprep against SciPy at test time (the same knots, coefficients and residual),
the tolerance fit and knot removal checked by evaluation, and the bad-input errors.

Tolerances: knots equal to 4 ulp (the same data or midpoints of data are chosen); coefficients
within 1e-9 of the largest (splinekit follows FITPACK's arithmetic step by step; curves differ
by ~1e-11 through the order of a few sums, measured on tests/reference's 40 curve cases);
residuals fp within 1e-9 relative."""

import numpy as np
import pytest
import scipy.interpolate as si

import splinekit as sk


def noisy(rng, m, shift=0.0, scale=1.0, yscale=1.0):
    x = shift + np.sort(rng.uniform(0, 10, m)) * scale
    y = (np.sin(x / scale) + 0.3 * np.cos(3.1 * x / scale) + rng.normal(0, 0.05, m)) * yscale
    return x, y


@pytest.mark.parametrize("k", [1, 2, 3, 4, 5])
@pytest.mark.parametrize("case", range(6))
def test_splrep_matches_scipy(rng, k, case):
    shift, scale, yscale = [(0, 1, 1), (1e6, 1, 1), (0, 1e-3, 1), (0, 1, 1e8), (0, 1, 1e-8),
                            (-50, 10, 1)][case]
    x, y = noisy(rng, 60 + 7 * case, shift, scale, yscale)
    w = rng.uniform(0.5, 2, x.size) / yscale if case % 2 else None
    s = x.size * 0.05 ** 2 * (1 if w is not None else yscale ** 2)
    (t, c, kk), fp, ier, _ = si.splrep(x, y, w=w, k=k, s=s, full_output=1)
    (t2, c2, k2), fp2, ier2, _ = sk.splrep(x, y, w=w, k=k, s=s, full_output=1)
    assert (k2, ier2) == (kk, ier)
    assert t2.shape == t.shape
    np.testing.assert_allclose(t2, t, rtol=4 * np.finfo(float).eps, atol=0)
    assert np.abs(c2 - c).max() <= 1e-9 * np.abs(c).max()
    assert abs(fp2 - fp) <= 1e-9 * fp
    u = np.linspace(x[0], x[-1], 101)
    assert np.abs(si.splev(u, (t2, c2, k2)) - si.splev(u, (t, c, k))).max() <= \
        1e-9 * np.abs(y).max()


def test_splrep_defaults_are_scipys(rng):
    x, y = noisy(rng, 40)
    t, c, k = sk.splrep(x, y)  # s = 0 without weights: interpolation
    ts, cs, _ = si.splrep(x, y)
    np.testing.assert_allclose(t, ts, rtol=4e-16)
    w = np.full(x.size, 20.0)  # with weights: s = m - sqrt(2 m)
    t, c, k = sk.splrep(x, y, w=w)
    ts, cs, _ = si.splrep(x, y, w=w)
    np.testing.assert_allclose(t, ts, rtol=4e-16)
    assert np.abs(c - cs).max() <= 1e-9 * np.abs(cs).max()


@pytest.mark.parametrize("k", [1, 3, 5])
def test_splprep_matches_scipy(rng, k):
    a = np.sort(rng.uniform(0, 2 * np.pi, 70))
    pts = [np.cos(a) * (1 + 0.2 * np.sin(4 * a)) + rng.normal(0, 0.01, a.size),
           np.sin(a) + rng.normal(0, 0.01, a.size), 0.1 * a]
    s = a.size * 1e-4
    (tck, u), fp, ier, _ = si.splprep(pts, k=k, s=s, full_output=1)
    (tck2, u2), fp2, ier2, _ = sk.splprep(pts, k=k, s=s, full_output=1)
    # The parameters: normalized chord length, both; to rounding of the running sums.
    np.testing.assert_allclose(u2, u, rtol=0, atol=1e-14)
    assert ier2 == ier
    np.testing.assert_allclose(tck2[0], tck[0], rtol=0, atol=1e-13)
    for c2, c in zip(tck2[1], tck[1]):
        assert np.abs(c2 - c).max() <= 1e-9 * np.abs(c).max()
    assert abs(fp2 - fp) <= 1e-9 * fp


def test_fit_tolerance_is_within_the_tolerance(rng):
    for shift in [0.0, 1e6]:
        x, y = noisy(rng, 300, shift)
        spl, err = sk.fit_tolerance(x, y, 0.2)
        real = np.abs(spl(x) - y).max()
        assert real <= 0.2
        assert abs(real - err) <= 1e-12
        assert len(spl.t) - 4 < x.size
    a = np.linspace(0, 2 * np.pi, 200)
    pts = np.c_[np.cos(a), np.sin(2 * a)]
    spl, u, err = sk.fit_tolerance_curve(pts, 1e-4)
    assert np.linalg.norm(spl(u) - pts, axis=1).max() <= 1e-4
    with pytest.raises(sk.NumericalError, match="above tolerance"):
        sk.fit_tolerance_curve(pts, 1e-4, max_control_points=6)


def test_reduce_stays_within_the_tolerance(rng):
    base = sk.BSpline(np.r_[[0] * 4, [0.5], [1] * 4], rng.uniform(size=(5, 2)), 3)
    fine = base.refine(np.sort(rng.uniform(0.05, 0.95, 10)))
    red, err = sk.reduce(fine, 1e-9)
    assert len(red.t) == len(base.t)
    assert err <= 1e-9
    u = np.linspace(0, 1, 2001)
    assert np.linalg.norm(red(u) - fine(u), axis=1).max() <= 1e-9


def test_bad_input_names_the_value(rng):
    x, y = noisy(rng, 20)
    with pytest.raises(sk.InvalidInputError, match="s = -1 must be finite and >= 0"):
        sk.splrep(x, y, s=-1)
    with pytest.raises(ValueError, match="weights\\[3\\] = -1 must be positive"):
        w = np.ones(x.size)
        w[3] = -1
        sk.splrep(x, y, w=w, s=1)
    with pytest.raises(ValueError, match="x\\[2\\]"):
        xd = x.copy()
        xd[2] = xd[1]
        sk.splrep(xd, y, s=1)
    with pytest.raises(ValueError, match="degree 5 needs at least 6 data points, got 4"):
        sk.splrep(x[:4], y[:4], k=5, s=1)
    with pytest.raises(ValueError, match="is below what double precision can reach"):
        sk.fit_tolerance(x, y + 1e6, 1e-12)
    with pytest.raises(ValueError, match="tolerance = 0 must be positive"):
        sk.fit_tolerance(x, y, 0)
