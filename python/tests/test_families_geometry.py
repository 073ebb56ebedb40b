# SPDX-License-Identifier: MIT
"""splinekit's own families against closed forms, knot operations (the curve is unchanged),
conversions, and the geometry on curves whose answers are known."""

import numpy as np
import pytest

import splinekit as sk

P = np.array([[0, 0], [1, 2], [3, 3], [4, 1], [6, 2]], dtype=float)


def test_hermite_basis():
    h = sk.hermite(P, np.ones_like(P))
    u = np.linspace(0, 1, 11)
    h00, h10, h01, h11 = 2*u**3 - 3*u**2 + 1, u**3 - 2*u**2 + u, -2*u**3 + 3*u**2, u**3 - u**2
    ref = np.outer(h00, P[1]) + np.outer(h10, [1, 1]) + np.outer(h01, P[2]) + np.outer(h11, [1, 1])
    np.testing.assert_allclose(h(1 + u), ref, atol=1e-14 * 8)


def test_cardinal_catmull_rom_kb():
    cr = sk.catmull_rom(P, alpha=0.0)
    c0 = sk.cardinal(P, tension=0)
    kb = sk.kochanek_bartels(P, 0, 0, 0)
    u = np.linspace(0, 4, 41)
    np.testing.assert_allclose(cr(u), c0(u), atol=1e-14 * 8)
    np.testing.assert_allclose(kb(u), c0(u), atol=1e-14 * 8)
    # cardinal tangents (1 - tension) (P_{i+1} - P_{i-1}) / 2 on unit keys
    d = sk.cardinal(P, tension=0.5)(np.arange(1, 4), nu=1)
    np.testing.assert_allclose(d, 0.5 * (P[2:] - P[:-2]) / 2, atol=1e-14 * 8)
    np.testing.assert_allclose(sk.catmull_rom(P)(sk.catmull_rom(P).x), P, atol=1e-14 * 8)
    closed = sk.catmull_rom(P, closed=True)
    np.testing.assert_allclose(closed(closed.domain[1]), P[0], atol=1e-13)


def test_knot_operations_keep_the_curve(rng):
    x = np.linspace(0, 10, 12)
    b = sk.make_interp_spline(x, np.c_[np.sin(x), np.cos(x)], k=3)
    u = np.linspace(0, 10, 101)
    tol = 1e-13 * 8
    np.testing.assert_allclose(b.insert_knot(3.3, 2)(u), b(u), atol=tol)
    np.testing.assert_allclose(b.refine([1.1, 2.2, 7.7])(u), b(u), atol=tol)
    np.testing.assert_allclose(b.elevate(2)(u), b(u), atol=tol)
    assert b.elevate(2).k == 5
    left, right = b.split(4.0)
    np.testing.assert_allclose(left(u[u <= 4]), b(u[u <= 4]), atol=tol)
    np.testing.assert_allclose(right(u[u >= 4]), b(u[u >= 4]), atol=tol)
    r, removed = b.insert_knot(5.0).remove_knot(5.0, 1, 1e-12)
    assert removed == 1
    np.testing.assert_allclose(r(u), b(u), atol=tol)
    np.testing.assert_allclose(b.to_ppoly()(u), b(u), atol=tol)
    np.testing.assert_allclose(b.to_ppoly().to_bspline()(u), b(u), atol=tol)


def test_geometry_of_known_curves():
    line = sk.Bezier([[0, 0], [1, 1], [3, 3]])
    assert line.arc_length() == pytest.approx(3 * np.sqrt(2), rel=1e-12)
    length, err, n = line.arc_length(full_output=True)
    assert err <= 1e-10 and n >= 1
    u, p, dist = line.closest_point([2, 0])
    assert dist == pytest.approx(np.sqrt(2), rel=1e-10)
    np.testing.assert_allclose(p, [1, 1], atol=1e-10)
    circle = sk.nurbs([0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1],
                      [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]],
                      2, [1, 2**-0.5, 1, 2**-0.5, 1, 2**-0.5, 1, 2**-0.5, 1])
    assert circle.arc_length() == pytest.approx(2 * np.pi, rel=1e-10)
    np.testing.assert_allclose(circle.curvature(np.linspace(0, 1, 7)), 1.0, rtol=1e-10)
    lo, hi, _, _ = circle.bounding_box()
    np.testing.assert_allclose(lo, [-1, -1], atol=1e-12)
    np.testing.assert_allclose(hi, [1, 1], atol=1e-12)
    params, pts = circle.flatten(1e-3)
    assert np.all(np.abs(np.hypot(pts[:, 0], pts[:, 1]) - 1) < 1e-12)
    s = circle.equal_arc_length_parameters(5)
    pts = circle(s)
    chords = np.hypot(*np.diff(pts, axis=0).T)
    np.testing.assert_allclose(chords, chords[0], rtol=1e-8)
    ua, ub, hits = circle.intersections(sk.Bezier([[-2, 0], [2, 0]]))
    assert sorted(set(np.round(hits[:, 0], 8))) == [-1, 1]
    np.testing.assert_allclose(hits[:, 1], 0, atol=1e-8)


def test_uniform_cubic():
    y = np.array([0, 1, 4, 9, 16, 25.0])
    s = sk.uniform_cubic(y)
    # the uniform cubic B-spline reproduces quadratics: control points i^2 give (u-2)^2 + 1/3
    # (the cubic B-spline's variance is 4/12)
    u = np.linspace(3, 6, 7)
    np.testing.assert_allclose(s(u), (u - 2) ** 2 + 1 / 3, atol=1e-12)
