# SPDX-License-Identifier: MIT
"""The CAD curve toolkit from Python: closed forms (arcs and ellipses on their conics, offsets
of circles), round trips (reverse twice bit for bit), evaluation identities (subcurve, affine
and projective maps), the continuity a join reaches, degree reduction's bound checked by
dense sampling, the CLI's results when it is built, and errors with the C++ message."""
import json
import pathlib
import subprocess

import numpy as np
import pytest

import splinekit as sk
from conftest import cli

ROOT = pathlib.Path(__file__).resolve().parents[2]
EPS = np.finfo(float).eps




def random_bspline(rng, n=8, k=3, dim=2, offset=0.0):
    inner = np.sort(rng.integers(1, 16, n - k - 1)) / 4.0  # dyadic knots, some repeated
    t = np.r_[np.zeros(k + 1), inner, np.full(k + 1, 4.0)]
    return sk.BSpline(t, offset + rng.uniform(-5, 5, (n, dim)), k)


@pytest.mark.parametrize("sweep", [30, 90, 135, 180, 270, 359, 360, -200])
def test_arc_on_its_circle(sweep):
    for c, r in [((0.3, -0.2), 2.5), ((1e6, -3e5), 1e-3), ((0, 0), 1e8)]:
        a = sk.circular_arc(c, r, 0.4, 0.4 + np.radians(sweep))
        u = np.linspace(0, 1, 501)
        p = a(u)
        d = np.hypot(p[:, 0] - c[0], p[:, 1] - c[1])
        # the radius to 1e-15 relative (a few ulps of the weights' cos/sin) where the centre
        # is not far from the arc; a centre 1e9 radii away adds its ulp: eps |c| / r
        tol = 1e-15 + 8 * EPS * max(abs(c[0]), abs(c[1])) / r
        assert np.max(np.abs(d / r - 1)) <= tol, (c, r)
        # the end points are the angles' points
        e = a([0.0, 1.0])
        for uu, th in ((0, 0.4), (1, 0.4 + np.radians(sweep))):
            assert np.allclose(e[uu], [c[0] + r * np.cos(th), c[1] + r * np.sin(th)],
                               rtol=0, atol=4 * EPS * (r + max(map(abs, c))))
    assert isinstance(a, sk.NURBS) and a.k == 2


def test_arc_degrees_exact_quarters_and_cli_defaults():
    a = sk.arc((1, 2), 3, 0, 90)
    assert np.array_equal(a([0.0, 1.0]), [[4, 2], [1, 5]])  # exact control points at 90 degrees
    full = sk.arc((0, 0), 1)
    assert np.array_equal(full(0.0), full(1.0))
    # an arc in 3-D, on the plane through the centre spanned by x and y
    a3 = sk.circular_arc([1, 1, 1], 2, 0, np.pi, x=[0, 0, 1], y=[1, 0, 0])
    p = a3(np.linspace(0, 1, 101))
    assert np.max(np.abs(p[:, 1] - 1)) == 0  # on the plane y = 1 exactly
    assert np.max(np.abs(np.linalg.norm(p - 1, axis=1) / 2 - 1)) <= 1e-15


def test_ellipse_on_its_conic():
    cx, cy, rx, ry, rot = 2.0, -1.0, 3.0, 0.5, 0.3
    e = sk.ellipse((cx, cy), rx, ry, rot)
    p = e(np.linspace(0, 1, 801))
    c, s = np.cos(rot), np.sin(rot)
    x, y = p[:, 0] - cx, p[:, 1] - cy
    xr, yr = c * x + s * y, -s * x + c * y
    # the implicit equation to a few ulps (1e-15 relative of its value 1)
    assert np.max(np.abs((xr / rx) ** 2 + (yr / ry) ** 2 - 1)) <= 2e-15
    arc = sk.ellipse_arc((0, 0), 2, 1, 0, 0, 180, degrees=True)
    assert np.array_equal(arc([0.0, 1.0]), [[2, 0], [-2, 0]])
    g = sk.elliptic_arc([0, 0, 0], [2, 0, 0], [0, 0, 1], 0, np.pi / 2)
    q = g(np.linspace(0, 1, 51))
    assert np.max(np.abs((q[:, 0] / 2) ** 2 + q[:, 2] ** 2 - 1)) <= 1e-15


def test_reverse(rng):
    for trial in range(20):
        b = random_bspline(rng, offset=1e6 if trial % 2 else 0.0)
        r = b.reverse()
        assert isinstance(r, sk.BSpline)
        rr = r.reverse()
        # twice: bit for bit (dyadic knots: a + b - t is exact)
        assert np.array_equal(rr.t, b.t) and np.array_equal(rr.c, b.c)
        u = np.linspace(0, 4, 97)
        # r(a + b - u) = b(u): the control points are b's reversed (exact), the basis
        # evaluated at mirrored knots rounds like the original: 64 ulps of the values
        assert np.max(np.abs(r(4 - u) - b(u))) <= 64 * EPS * np.max(np.abs(b.c))
    n = sk.nurbs([0, 0, 0, 0.5, 1, 1, 1], [[1, 0], [1, 1], [0, 1], [-1, 1]], 2, [1, 0.5, 2, 1])
    assert np.array_equal(n.reverse().w, n.w[::-1])
    p = b.to_ppoly()
    assert isinstance(p.reverse(), sk.PPoly)
    assert np.max(np.abs(p.reverse()(4 - u) - p(u))) <= 1e-9 * np.max(np.abs(b.c))
    s = sk.make_interp_spline([0, 1, 2, 3], [0.0, 1, 4, 9])  # scalar: the shape is kept
    assert s.reverse()(1.5).shape == ()


def test_subcurve(rng):
    b = random_bspline(rng, 9, 3, 3)
    s = b.subcurve(0.3, 2.9)
    assert s.domain == (0.3, 2.9)
    u = np.linspace(0.3, 2.9, 77)
    assert np.max(np.abs(s(u) - b(u))) <= 1e-14 * np.max(np.abs(b.c))
    n = sk.circular_arc((0, 0), 1, 0, np.pi)
    ns = n.subcurve(0.25, 0.5)
    assert isinstance(ns, sk.NURBS)
    assert np.max(np.abs(np.linalg.norm(ns(np.linspace(0.25, 0.5, 33)), axis=1) - 1)) <= 1e-15
    with pytest.raises(sk.InvalidInputError):
        b.subcurve(2.0, 1.0)


@pytest.mark.parametrize("cont,k", [("c0", 0), ("g1", 1), ("c1", 1), ("c2", 2)])
def test_join_reaches_the_continuity(rng, cont, k):
    a = random_bspline(rng, 7, 3, 2)
    b0 = random_bspline(rng, 8, 3, 2)
    # b starts where a ends (c0 moves b's first point only within the tolerance)
    b = sk.BSpline(b0.t, b0.c - b0.c[0] + a.c[-1], 3)
    j, joints = sk.join([a, b], cont, full_output=True)
    assert j.domain[0] == 0 and isinstance(j, sk.BSpline)
    (gap, moved, scale), = joints
    assert gap == 0
    at = [q for q in j.continuity_at_knots(1e-9) if q[0] == 4.0]
    assert at, j.continuity_at_knots(1e-9)
    u, c, g = at[0]
    assert (g if cont == "g1" else c) >= k
    # a is unchanged on its own part
    v = np.linspace(0, 4, 41)
    assert np.max(np.abs(j(v) - a(v))) <= 1e-13 * np.max(np.abs(a.c))
    # three curves in one call
    j3 = sk.join([a, b, b.transform([[1, 0, float(j.c[-1][0] - b.c[0][0])],
                                     [0, 1, float(j.c[-1][1] - b.c[0][1])]])], "c0")
    assert j3.domain[1] > j.domain[1]


def test_join_errors():
    a = sk.BSpline([0, 0, 1, 1], [[0, 0], [1, 0]], 1)
    b = sk.BSpline([0, 0, 1, 1], [[2, 0], [3, 0]], 1)
    with pytest.raises(sk.InvalidInputError, match="the ends do not meet"):
        sk.join([a, b])
    with pytest.raises(ValueError, match="continuity"):
        sk.join([a, a], "g2")
    n = sk.circular_arc((0, 0), 1, 0, 1)
    with pytest.raises(sk.InvalidInputError, match="only c0"):
        sk.join([n, n.transform([[1, 0, 0], [0, 1, 0]])], "c1")


def test_transform_affine_and_projective(rng):
    b = random_bspline(rng, 8, 3, 2)
    m = [[2, -1, 5], [0.5, 3, -1]]
    u = np.linspace(0, 4, 61)
    A, tr = np.array(m)[:, :2], np.array(m)[:, 2]
    assert np.max(np.abs(b.transform(m)(u) - (b(u) @ A.T + tr))) <= 1e-13 * 50
    # another dimension: r rows of d + 1 entries (3-D to its plane z = 0)
    c3 = random_bspline(rng, 8, 3, 3)
    c2 = c3.transform([[1, 0, 0, 0], [0, 1, 0, 0]])
    assert c2.dim == 2 and np.array_equal(c2(u), c3(u)[:, :2])
    p = b.to_ppoly().transform(m)
    assert isinstance(p, sk.PPoly) and np.max(np.abs(p(u) - (b(u) @ A.T + tr))) <= 1e-12
    # projective for a NURBS: the evaluation of the mapped curve is the mapped points
    n = sk.circular_arc((0, 0), 1, 0, 3)
    P = np.array([[1, 0.2, 0.1], [0, 1, 0.3], [0.1, 0.05, 1]])
    x = n(u / 4)
    h = np.c_[x, np.ones(len(x))] @ P.T
    assert np.max(np.abs(n.transform(P)(u / 4) - h[:, :2] / h[:, 2:])) <= 1e-14
    with pytest.raises(sk.InvalidInputError):
        b.transform([[1, 0, 0], [0, 1, 0], [0.1, 0, 1]])  # projective on a polynomial form


def test_extend(rng):
    b = random_bspline(rng, 7, 3, 2)
    for cont in ("c0", "c1", "c2"):
        e = b.extend([9, 9], cont)
        assert np.array_equal(e(e.domain[1]), [9, 9]) or np.allclose(e(e.domain[1]), [9, 9],
                                                                      rtol=0, atol=1e-13)
        k = {"c0": 0, "c1": 1, "c2": 2}[cont]
        at = [q for q in e.continuity_at_knots(1e-9) if q[0] == 4.0]
        assert at and at[0][1] >= k
        v = np.linspace(0, 4, 33)
        assert np.max(np.abs(e(v) - b(v))) <= 1e-13 * 5
    s = b.extend([-9, 0], "c1", at="start")
    assert s.domain[1] == 4 and s.domain[0] < 0
    assert np.allclose(s(s.domain[0]), [-9, 0], rtol=0, atol=1e-13)


def test_offset_of_a_circle():
    R, d = 3.0, 0.5
    c = sk.circular_arc((1, -2), R, 0, 2 * np.pi)
    o, err, spans = c.offset(d, 1e-7, full_output=True)
    assert isinstance(o, sk.BSpline) and err <= 1e-7 and spans >= 4
    p = o(np.linspace(0, 1, 1001))
    # counter-clockwise circle, d > 0 to the left: radius R - d, within the tolerance
    assert np.max(np.abs(np.hypot(p[:, 0] - 1, p[:, 1] + 2) - (R - d))) <= 1e-7
    with pytest.raises(sk.InvalidInputError, match="radius of curvature"):
        c.offset(3.5, 1e-6)
    with pytest.raises(sk.InvalidInputError, match="planar"):
        sk.elliptic_arc([0, 0, 0], [1, 0, 0], [0, 1, 0], 0, 1).offset(0.1)


def test_reduce_degree(rng):
    b = random_bspline(rng, 7, 3, 2)
    e = b.elevate(1)
    r, bound = e.reduce_degree(1e-9)
    assert r.k == 3 and bound <= 1e-9
    u = np.linspace(0, 4, 201)
    assert np.max(np.abs(r(u) - b(u))) <= 1e-12 * 5
    # a true reduction: the bound holds at dense samples
    c = random_bspline(rng, 9, 4, 2)
    with pytest.raises(sk.InvalidInputError, match="bound"):
        c.reduce_degree(1e-12)
    r, bound = c.reduce_degree(10.0)
    d = np.max(np.linalg.norm(r(u) - c(u), axis=1))
    assert r.k == 3 and d <= bound * (1 + 1e-12)


def test_continuity_at_knots():
    # C2 cubic interpolant: C2 at every interior knot; a polyline corner: C0, G0
    s = sk.make_interp_spline(np.arange(6.0), np.c_[np.arange(6.0), np.sin(np.arange(6.0))])
    q = s.continuity()
    assert q and all(c == 2 and g == 2 for _, c, g in q)
    p = sk.BSpline([0, 0, 1, 2, 2], [[0, 0], [1, 0], [1, 1]], 1)
    assert p.continuity_at_knots() == [(1.0, 0, 0)]


@pytest.mark.skipif(cli() is None, reason="the CLI is not built (set SPLINEKIT_CLI)")
def test_agrees_with_the_cli(rng, tmp_path):
    def run(*args):
        return subprocess.run([cli(), *args], capture_output=True, text=True, check=True).stdout

    arc = sk.from_json(run("arc", "--center", "1,2", "--radius", "3", "--from", "10", "--to", "250"))
    mine = sk.arc((1, 2), 3, 10, 250)
    assert np.array_equal(arc.t, mine.t) and np.array_equal(arc.c, mine.c)
    assert np.array_equal(arc.w, mine.w)
    b = random_bspline(rng, 7, 3, 2)
    f = tmp_path / "b.json"
    f.write_text(b.to_json())
    rev = sk.from_json(run("reverse", str(f)))
    assert np.array_equal(rev.t, b.reverse().t) and np.array_equal(rev.c, b.reverse().c)
    cont = json.loads(run("continuity", str(f), "--format", "json"))
    assert [(k["u"], k["c"], k["g"]) for k in cont["knots"]] == b.continuity_at_knots()
    tr = sk.from_json(run("transform", str(f), "--matrix", "2,-1,5;0.5,3,-1"))
    assert np.array_equal(tr.c, b.transform([[2, -1, 5], [0.5, 3, -1]]).c)


def test_polynomial_forms_of_every_kind():
    # PPoly in (a CubicSpline), B-spline out where knots are needed; a NURBS where it must be
    p = sk.CubicSpline([0, 1, 2, 3], [[0, 0], [1, 1], [2, 0], [3, 1]])
    q = sk.CubicSpline([3, 4, 5], [[3, 1], [4, 0], [5, 2]])
    j = sk.join([p, q], "c1")
    assert isinstance(j, sk.BSpline) and j.domain == (0.0, 5.0)
    assert isinstance(p.reverse(), sk.PPoly) and isinstance(p.extend([5, 5]), sk.BSpline)
    n = sk.ellipse((0, 0), 2, 1)
    assert isinstance(sk.join([n, p.transform([[1, 0, 2], [0, 1, 0]])]), sk.NURBS)
    with pytest.raises(sk.InvalidInputError, match="a NURBS curve is not supported"):
        n.extend([1, 1])
    with pytest.raises(sk.InvalidInputError, match="a NURBS curve is not supported"):
        n.reduce_degree()
    with pytest.raises(sk.InvalidInputError, match="radius = -1"):
        sk.circular_arc((0, 0), -1, 0, 1)
