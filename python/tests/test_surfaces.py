# SPDX-License-Identifier: MIT
"""B-spline and NURBS surfaces from Python.

References: SciPy's BSpline applied along u and then along v (an independent tensor-product
contraction of the same net: SciPy 1.10 has no NdBSpline), closed forms of the primitives
(sphere, cylinder, cone, torus, plane), the surface's own exact operations (knot insertion,
elevation, splitting, iso curves and Bézier patches give the same surface), and meshes read
back by Debian's meshio. Tolerances are stated where used; "scale" is the largest control
point coordinate (rounding of the sums is relative to it, not to the value, which can be 0).
"""
import copy
import json
import pickle

import numpy as np
import pytest
from scipy.interpolate import BSpline as SciBSpline

import splinekit
from splinekit import surfaces
from conftest import cli as _cli

EPS = np.finfo(float).eps


def _knots(rng, k, n, lo, hi):
    inner = np.sort(rng.uniform(lo, hi, n - k - 1))
    return np.r_[[lo] * (k + 1), inner, [hi] * (k + 1)]


def _random_surface(rng, ku, kv, nu, nv, dim=3, offset=0.0, scale=1.0, lo=0.0, hi=1.0):
    tu = _knots(rng, ku, nu, lo, hi)
    tv = _knots(rng, kv, nv, lo * 2, hi * 2)
    c = offset + scale * rng.uniform(-1, 1, (nu, nv, dim))
    return tu, tv, c


def _scipy_surface(tu, tv, c, ku, kv, u, v, du=0, dv=0):
    """S(u, v) (or a partial derivative) by SciPy: along u on the rows, then along v."""
    nu, nv, dim = c.shape
    rows = SciBSpline(tu, c.reshape(nu, nv * dim), ku)(u, nu=du)  # (m, nv * dim)
    out = np.empty((len(u), dim))
    for i in range(len(u)):
        out[i] = SciBSpline(tv, rows[i].reshape(nv, dim), kv)(v[i], nu=dv)
    return out


def test_bilinear_patch_closed_form():
    s = splinekit.BSplineSurface([0, 0, 1, 1], [0, 0, 1, 1],
                                 [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]], 1, 1)
    # S(u, v) = (u, v, u v) exactly (dyadic values)
    assert s(0.5, 0.25).tolist() == [0.5, 0.25, 0.125]
    assert s(0.5, 0.25, 1, 1).tolist() == [0.0, 0.0, 1.0]
    assert (s.ku, s.kv, s.dim, s.shape, s.weights) == (1, 1, 3, (2, 2), None)


def test_call_shapes_broadcast_like_numpy():
    rng = np.random.default_rng(1)
    s = splinekit.BSplineSurface(*_random_surface(rng, 3, 2, 6, 5), 3, 2)
    assert s(0.3, 0.7).shape == (3,)
    assert s(np.full((2, 1), 0.3), np.linspace(0, 2, 4)).shape == (2, 4, 3)
    assert s([0.1, 0.2], 0.5).shape == (2, 3)
    assert s.grid([0.1, 0.2, 0.3], [0.5, 1.5]).shape == (3, 2, 3)
    assert s(np.zeros((0,)), 0.5).shape == (0, 3)


@pytest.mark.parametrize("case", [
    dict(ku=3, kv=3, nu=7, nv=6),
    dict(ku=2, kv=5, nu=5, nv=8),
    dict(ku=1, kv=4, nu=4, nv=9),
    dict(ku=3, kv=2, nu=8, nv=5, offset=1e6),        # far from the origin
    dict(ku=3, kv=3, nu=6, nv=6, scale=1e-8),         # badly scaled coordinates
    dict(ku=3, kv=3, nu=6, nv=6, scale=1e8, lo=1e6, hi=1e6 + 3.0),  # and parameters at 1e6
])
def test_values_and_derivatives_agree_with_scipy(case):
    # Both evaluate the same sums of (p+1)(q+1) products of basis values (de Boor's recursion
    # in both): rounding is a few eps of the largest control point (|c| + offset), times
    # 1/h^k for a derivative of order k on spans of width h. 1e-12 of that leaves margin for
    # the different summation orders and is far below any modelling error.
    rng = np.random.default_rng(hash(tuple(case.items())) % 2**32)
    ku, kv = case["ku"], case["kv"]
    lo, hi = case.get("lo", 0.0), case.get("hi", 1.0)
    tu, tv, c = _random_surface(rng, ku, kv, case["nu"], case["nv"], 3, case.get("offset", 0.0),
                                case.get("scale", 1.0), lo, hi)
    s = splinekit.BSplineSurface(tu, tv, c, ku, kv)
    m = 50
    u = rng.uniform(tu[0], tu[-1], m)
    v = rng.uniform(tv[0], tv[-1], m)
    u[:2] = tu[0], tu[-1]  # the domain's corners
    v[:2] = tv[0], tv[-1]
    big = np.abs(c).max()
    hu = np.diff(np.unique(tu)).min()
    hv = np.diff(np.unique(tv)).min()
    for du, dv in [(0, 0), (1, 0), (0, 1), (1, 1), (2, 1)]:
        if du > ku or dv > kv:
            continue
        got = s(u, v, du, dv)
        ref = _scipy_surface(tu, tv, c, ku, kv, u, v, du, dv)
        scale = big / hu**du / hv**dv
        assert got.shape == ref.shape
        assert np.abs(got - ref).max() <= 1e-12 * scale, (du, dv)


def test_grid_equals_scattered_and_threads():
    # eval_grid is documented as bit for bit the point evaluation (one pair per call takes
    # the point path); many scattered pairs take the division-free span kernel, documented
    # within 32 eps max|P| of the exact value (surface_batch.hpp), as the point evaluation is
    rng = np.random.default_rng(2)
    tu, tv, c = _random_surface(rng, 3, 3, 9, 7)
    s = splinekit.BSplineSurface(tu, tv, c, 3, 3)
    u = np.sort(rng.uniform(0, 1, 13))
    v = np.sort(rng.uniform(0, 2, 11))
    g = s.grid(u, v)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    pt = np.array([[s(a, b) for b in v] for a in u])
    assert np.array_equal(g, pt)
    assert np.abs(s(uu, vv) - pt).max() <= 64 * np.finfo(float).eps * np.abs(c).max()
    assert np.array_equal(s(uu, vv, threads=2), s(uu, vv))
    assert np.array_equal(s.grid(u, v, 1, 2), s(uu, vv, 1, 2))


def test_nurbs_sphere_is_exact_with_closed_form_geometry():
    r = 2.5
    s = surfaces.sphere_surface(r, center=(1e6, -3, 7))
    assert s.is_rational and s.weights.shape == s.shape
    rng = np.random.default_rng(3)
    u = rng.uniform(0, 1, 200)
    v = rng.uniform(0.02, 0.98, 200)  # away from the poles (normals there are limits)
    p = s(u, v) - np.array([1e6, -3, 7])
    # The rational quadratic arcs are exact; a point is a ratio of sums of ~9 terms of size
    # 1e6, so its rounding is ~1e6 eps absolute: 1e-9 at 1e6 from the origin.
    assert np.abs(np.linalg.norm(p, axis=-1) - r).max() <= 64 * EPS * 1e6
    s0 = surfaces.sphere(1.0)
    q = s0(u, v)
    assert np.abs(np.linalg.norm(q, axis=-1) - 1).max() <= 1e-15  # the issue's bound
    n = s0.normal(u, v)
    # the normal is +-S/|S| (outward for this parameterization: the sign is whichever, but
    # the same everywhere), to rounding of derivative ratios (1e-13)
    sign = np.sign(np.sum(n[0] * q[0]))
    assert np.abs(n - sign * q).max() <= 1e-13
    K = s0.gaussian_curvature(u, v)
    H = s0.mean_curvature(u, v)
    k1, k2, d1, d2 = s0.principal_curvatures(u, v)
    # curvature from second derivatives: rounding ~1e-12 of 1/R
    assert np.abs(K - 1).max() <= 1e-11
    assert np.abs(H + sign).max() <= 1e-11  # bends towards the inward side: H = -1/R outward
    assert np.abs(k1 - k2).max() <= 1e-6  # umbilic: k1 = k2 up to the sqrt of rounding
    assert np.abs(np.linalg.norm(d1, axis=-1) - 1).max() <= 1e-12
    assert np.abs(np.sum(d1 * n, axis=-1)).max() <= 1e-12
    cv = s0.curvature(u, v)
    assert np.array_equal(cv["gaussian"], K) and cv["normal"].shape == (200, 3)


def test_cylinder_fundamental_forms_and_curvatures():
    r, h = 3.0, 5.0
    s = surfaces.cylinder(r, h)
    rng = np.random.default_rng(4)
    u, v = rng.uniform(0, 1, 50), rng.uniform(0, 1, 50)
    p = s(u, v)
    assert np.abs(np.hypot(p[:, 0], p[:, 1]) - r).max() <= 1e-14 * r
    assert np.all((p[:, 2] >= -1e-15) & (p[:, 2] <= h * (1 + 1e-15)))
    E, F, G, L, M, N = s.fundamental_forms(u, v)
    # v runs along the axis at unit speed times h: G = h^2, F = 0, M = N = 0 (straight rulings)
    assert np.abs(G - h * h).max() <= 1e-12 * h * h
    assert np.abs(F).max() <= 1e-12 * h * r * 8
    assert np.abs(N).max() <= 1e-12 and np.abs(M).max() <= 1e-11 * r
    K, H = s.gaussian_curvature(u, v), s.mean_curvature(u, v)
    assert np.abs(K).max() <= 1e-12
    assert np.abs(np.abs(H) - 1 / (2 * r)).max() <= 1e-12


def test_other_primitives_closed_forms():
    rng = np.random.default_rng(5)
    u, v = rng.uniform(0, 1, 100), rng.uniform(0, 1, 100)
    R, a = 4.0, 1.5
    t = surfaces.torus(R, a)(u, v)
    assert np.abs((np.hypot(t[:, 0], t[:, 1]) - R) ** 2 + t[:, 2] ** 2 - a * a).max() <= 1e-13
    c = surfaces.cone(2.0, 3.0)(u, v)  # radius 2 (1 - z / 3)
    assert np.abs(np.hypot(c[:, 0], c[:, 1]) - 2.0 * (1 - c[:, 2] / 3.0)).max() <= 1e-14
    pl = surfaces.plane((1, 2, 3), (2, 0, 0), (0, 0, 3))(u, v)
    assert np.allclose(pl, np.c_[1 + 2 * u, np.full_like(u, 2), 3 + 3 * v], rtol=0, atol=1e-15)
    assert surfaces.plane_surface is surfaces.plane


def test_constructions_from_curves():
    rng = np.random.default_rng(6)
    u, v = rng.uniform(0, 1, 60), rng.uniform(0, 1, 60)
    line = splinekit.BSpline([0, 0, 1, 1], [[2.0, 0, 0], [2.0, 0, 5.0]], 1)
    cyl = surfaces.revolve(line)  # a line parallel to the axis: a cylinder of radius 2
    p = cyl(u, v)
    assert np.abs(np.hypot(p[:, 0], p[:, 1]) - 2).max() <= 1e-14 * 2
    curve = splinekit.make_interp_spline(np.linspace(0, 1, 6),
                                         rng.uniform(-1, 1, (6, 3)))
    ex = surfaces.extrude(curve, (0, 0, 2))
    uu = ex.domain_u[0] + u * (ex.domain_u[1] - ex.domain_u[0])
    e = ex(uu, v)
    ref = curve(uu) + v[:, None] * np.array([0, 0, 2.0])
    assert np.abs(e - ref).max() <= 1e-14 * 4
    other = splinekit.BSpline([0, 0, 1, 1], [[0.0, 1, 0], [1.0, 1, 1]], 1)
    ru = surfaces.ruled_surface(curve, other)
    r0, r1 = ru(u, np.zeros_like(u)), ru(u, np.ones_like(u))
    assert np.abs(r0 - curve(u)).max() <= 1e-13 and np.abs(r1 - other(u)).max() <= 1e-14
    sections = [splinekit.BSpline(curve.t, curve.c + [0, 0, z], 3) for z in (0, 1, 3, 4)]
    lo, params = surfaces.loft(sections, 2, full_output=True)
    for k, sec in enumerate(sections):
        assert np.abs(lo(u, np.full_like(u, params[k])) - sec(u)).max() <= 1e-12
    with pytest.raises(TypeError, match="profile must be a splinekit curve"):
        surfaces.revolve([[1, 2]])


def test_operations_keep_the_surface():
    rng = np.random.default_rng(7)
    tu, tv, c = _random_surface(rng, 3, 2, 7, 6)
    w = rng.uniform(0.5, 2.0, (7, 6))
    u, v = rng.uniform(0, 1, 80), rng.uniform(0, 2, 80)
    for s in (splinekit.BSplineSurface(tu, tv, c, 3, 2),
              splinekit.BSplineSurface(tu, tv, c, 3, 2, weights=w)):
        ref = s(u, v)
        # knot insertion and elevation are exact in exact arithmetic: rounding ~1e-15
        for t in (s.insert_knot_u(0.37, 2), s.insert_knot_v(1.1), s.refine_u([0.2, 0.6]),
                  s.refine_v([0.5, 0.5]), s.elevate_u(), s.elevate_v(2)):
            assert np.abs(t(u, v) - ref).max() <= 1e-13
            assert t.is_rational == s.is_rational
        assert s.elevate_u().ku == 4 and s.elevate_v(2).kv == 4
        a, b = s.split_u(0.4)
        assert a.domain_u == (0.0, 0.4) and b.domain_u == (0.4, 1.0)
        left = u <= 0.4
        assert np.abs(a(u[left], v[left]) - ref[left]).max() <= 1e-13
        assert np.abs(b(u[~left], v[~left]) - ref[~left]).max() <= 1e-13
        a, b = s.split_v(1.3)
        low = v <= 1.3
        assert np.abs(a(u[low], v[low]) - ref[low]).max() <= 1e-13
        iu = s.iso_u(0.3)
        assert isinstance(iu, splinekit.NURBS if s.is_rational else splinekit.BSpline)
        assert np.abs(iu(v) - s(0.3, v)).max() <= 1e-14
        assert np.abs(s.iso_v(0.9)(u) - s(u, 0.9)).max() <= 1e-14
        patches = s.bezier_patches()
        ku_spans = len(np.unique(tu)) - 1
        kv_spans = len(np.unique(tv)) - 1
        assert len(patches) == ku_spans * kv_spans
        for p in patches:
            assert p.shape == (4, 3)
            (a0, a1), (b0, b1) = p.domain_u, p.domain_v
            pu, pv = rng.uniform(a0, a1, 5), rng.uniform(b0, b1, 5)
            assert np.abs(p(pu, pv) - s(pu, pv)).max() <= 1e-13


def test_pickle_copy_and_json_round_trips_are_exact():
    rng = np.random.default_rng(8)
    tu, tv, c = _random_surface(rng, 2, 3, 5, 6, offset=1e6)
    w = rng.uniform(0.5, 2.0, (5, 6))
    u, v = rng.uniform(0, 1, 20), rng.uniform(0, 2, 20)
    for s in (splinekit.BSplineSurface(tu, tv, c, 2, 3),
              splinekit.BSplineSurface(tu, tv, c, 2, 3, w)):
        for t in (pickle.loads(pickle.dumps(s)), copy.deepcopy(s), copy.copy(s),
                  splinekit.BSplineSurface.from_json(s.to_json()),
                  splinekit.from_json(s.to_json(note="x"))):
            assert t == s
            assert np.array_equal(t(u, v), s(u, v))
        doc = json.loads(s.to_json())
        assert doc["type"] == "bspline_surface" and doc["degree"] == [2, 3]
        assert len(doc["control_points"]) == 5 and len(doc["control_points"][0]) == 6
        assert ("weights" in doc) == s.is_rational
        assert "NURBS" in repr(s) if s.is_rational else "B-spline" in repr(s)


def test_issue_document_format_is_read():
    text = json.dumps({"version": 1, "type": "bspline_surface", "degree": [1, 1],
                       "knots": [[0, 0, 1, 1], [0, 0, 1, 1]],
                       "control_points": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]})
    s = splinekit.from_json(text)
    assert s(0.5, 0.5).tolist() == [0.5, 0.5, 0.25]


def test_geometry_closest_point_and_intersections():
    r = 2.0
    s = surfaces.sphere(r)
    u, v, p, d = s.closest_point([3.0, 4.0, 1.0])
    q = np.array([3.0, 4.0, 1.0])
    # the nearest point of a sphere is the radial projection (Newton to rounding: 1e-12)
    assert abs(d - (np.linalg.norm(q) - r)) <= 1e-12
    assert np.abs(p - r * q / np.linalg.norm(q)).max() <= 1e-10
    assert np.abs(s(u, v) - p).max() <= 1e-14
    uu, vv, pts, dd = s.closest_point([[0, 0, 5.0], [1.0, 0, 0]])
    assert dd.shape == (2,) and np.abs(dd - [3.0, 1.0]).max() <= 1e-10
    uv, pts, t = s.intersect_line([0, 0, 0], [1, 1, 0])
    # the documented accuracy: |S - L| <= 1e-11 of the size
    # t is measured along the unit direction (the signed distance from the origin)
    assert uv.shape == (2, 2) and np.abs(np.sort(t) - [-r, r]).max() <= 1e-10
    assert np.abs(pts - t[:, None] * np.array([1, 1, 0]) / np.sqrt(2)).max() <= 1e-10
    assert np.abs(np.linalg.norm(pts, axis=1) - r).max() <= 1e-12
    lines = s.intersect_plane([0, 0, 0.5], [0, 0, 1], 1e-3)
    assert len(lines) == 1
    luv, lpts, closed = lines[0]
    assert closed and lpts.shape[1] == 3 and luv.shape == (len(lpts), 2)
    # every vertex on the surface and on the plane (1e-12 of the size, documented)
    assert np.abs(lpts[:, 2] - 0.5).max() <= 1e-11
    assert np.abs(np.linalg.norm(lpts, axis=1) - r).max() <= 1e-12


def test_tessellation_and_mesh_files_read_back_by_meshio(tmp_path):
    meshio = pytest.importorskip("meshio")
    r, tol = 1.5, 1e-3
    s = surfaces.sphere(r)
    V, T = s.tessellate(tol)
    assert V.shape[1] == 3 and T.shape[1] == 3 and T.max() < len(V)
    # vertices lie on the surface (evaluated points)
    assert np.abs(np.linalg.norm(V, axis=1) - r).max() <= 1e-14 * 8
    # triangle centroids within about the chord tolerance of the sphere (centroids are check
    # points of the adaptive refinement; a flat triangle's centroid is inside the sphere)
    cen = V[T].mean(axis=1)
    assert (r - np.linalg.norm(cen, axis=1)).max() <= tol * 1.01
    V2, T2, N2 = s.tessellate(tol, normals=True)
    assert np.array_equal(V2, V) and np.abs(np.linalg.norm(N2, axis=1) - 1).max() <= 1e-12
    for ext in ("obj", "ply", "stl"):
        path = tmp_path / f"sphere.{ext}"
        Vw, Tw = s.write_mesh(path, tol)
        m = meshio.read(path)
        tri = m.cells_dict["triangle"]
        if ext == "stl":  # float32 coordinates, vertices not shared: compare triangle corners
            assert len(tri) == len(Tw)
            got = np.sort(m.points[tri].reshape(-1, 3), axis=0)
            ref = np.sort(Vw[Tw].reshape(-1, 3), axis=0)
            assert np.abs(got - ref).max() <= 2 * np.finfo(np.float32).eps * r
        else:  # shortest round-trip decimals: the same doubles
            assert np.array_equal(m.points, Vw) and np.array_equal(tri, Tw)
    # the module-level writer from arrays, and refusals that write nothing
    splinekit.write_mesh(tmp_path / "a.obj", V, T)
    assert np.array_equal(meshio.read(tmp_path / "a.obj").points, V)
    with pytest.raises(ValueError, match="extension"):
        splinekit.write_mesh(tmp_path / "a.vtk", V, T)
    with pytest.raises(splinekit.InvalidInputError, match="triangles\\[0\\]\\[0\\] = -1"):
        splinekit.write_mesh(tmp_path / "b.obj", V, -np.ones((1, 3), dtype=int))
    with pytest.raises(splinekit.InvalidInputError, match="tolerance"):
        s.write_mesh(tmp_path / "c.obj", 0.0)
    assert not (tmp_path / "a.vtk").exists() and not (tmp_path / "b.obj").exists()
    assert not (tmp_path / "c.obj").exists()


def test_grid_of_points_interpolation_and_fitting():
    rng = np.random.default_rng(9)
    rows, cols = 7, 9
    x, y = np.meshgrid(np.linspace(0, 1, rows), np.linspace(0, 2, cols), indexing="ij")
    pts = np.stack([x + 1e6, y, np.sin(3 * x) * np.cos(2 * y)], axis=-1)
    pts += rng.uniform(-0.01, 0.01, pts.shape)
    for kind in ("uniform", "chord_length", "centripetal"):
        s = splinekit.interpolate_surface(pts, 3, 2, kind)
        u, v = surfaces.surface_parameters(pts, kind)
        # through every point: the collocation solve's rounding, ~1e-15 of the largest
        # coordinate (1e6) times the system's condition (< 10): 1e-12 of 1e6
        g = s.grid(u, v)
        assert np.abs(g - pts).max() <= 1e-12 * 1e6
    s = splinekit.interpolate_surface(pts, 3, 3, u=np.linspace(0, 1, rows),
                                      v=np.linspace(0, 1, cols))
    assert np.abs(s.grid(np.linspace(0, 1, rows), np.linspace(0, 1, cols)) - pts).max() <= 1e-6
    f = splinekit.fit_surface(pts, 5, 6, 3, 3)
    assert f.shape == (5, 6)
    # a least-squares surface with rows x cols points is the interpolating one of its knots
    full = splinekit.fit_surface(pts, rows, cols, 3, 3)
    u, v = surfaces.surface_parameters(pts)
    assert np.abs(full.grid(u, v) - pts).max() <= 1e-11 * 1e6
    with pytest.raises(splinekit.InvalidInputError):
        splinekit.fit_surface(pts, 5, 6, 3, 3, weights_u=-np.ones(rows))


def test_bad_input_raises_splinekit_errors_with_the_cpp_message():
    tu = tv = [0, 0, 1, 1]
    c = np.zeros((2, 2, 3))
    with pytest.raises(splinekit.InvalidInputError,
                       match=r"weights\[1\]\[0\] = -1 must be finite and positive"):
        splinekit.BSplineSurface(tu, tv, c, 1, 1, [[1, 1], [-1, 1]])
    with pytest.raises(splinekit.InvalidInputError, match="net"):
        splinekit.BSplineSurface([0, 0, 0.5, 1, 1], tv, c, 1, 1)
    with pytest.raises(ValueError, match="3-D array"):
        splinekit.BSplineSurface(tu, tv, np.zeros(12), 1, 1)
    s = splinekit.BSplineSurface(tu, tv, c, 1, 1)
    with pytest.raises(splinekit.OutOfDomainError, match="1.5"):
        s(1.5, 0.5)
    with pytest.raises(splinekit.OutOfDomainError):
        s(np.nan, 0.5)
    assert s(1.5, 0.5, extrapolate="clamp").shape == (3,)
    with pytest.raises(splinekit.InvalidInputError, match="radius = 0"):
        surfaces.sphere(0.0)
    with pytest.raises(splinekit.InvalidInputError, match="minor_radius"):
        surfaces.torus(1.0, 2.0)
    crossing = splinekit.BSpline([0, 0, 1, 1], [[-1.0, 0, 0], [2.0, 0, 1]], 1)
    with pytest.raises(splinekit.InvalidInputError):
        surfaces.revolve(crossing)
    with pytest.raises(splinekit.InvalidInputError, match="tolerance"):
        surfaces.sphere(1.0).tessellate(-1.0)
    with pytest.raises(splinekit.InvalidInputError):
        s.normal(0.5, 0.5) if s.dim != 3 else splinekit.BSplineSurface(
            tu, tv, np.zeros((2, 2, 2)), 1, 1).normal(0.5, 0.5)
    ragged = {"version": 1, "type": "bspline_surface", "degree": [1, 1],
              "knots": [[0, 0, 1, 1], [0, 0, 1, 1]],
              "control_points": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0]]]}
    with pytest.raises(ValueError, match=r"control_points\[1\]'.*has 1 entries, but row 0 has 2"):
        splinekit.from_json(json.dumps(ragged))
    ragged["control_points"][1].append([1, 1, 1])
    ragged["weights"] = [[1, 1], [1]]
    with pytest.raises(ValueError, match=r"weights\[1\]"):
        splinekit.from_json(json.dumps(ragged))




@pytest.mark.skipif(_cli() is None, reason="the CLI is not built (set SPLINEKIT_CLI)")
def test_surface_documents_are_shared_with_the_cli(tmp_path):
    import subprocess
    rng = np.random.default_rng(10)
    tu, tv, c = _random_surface(rng, 3, 2, 6, 5, offset=1e3)
    s = splinekit.BSplineSurface(tu, tv, c, 3, 2, rng.uniform(0.5, 2, (6, 5)))
    f = tmp_path / "s.json"
    f.write_text(s.to_json())
    u, v = rng.uniform(0, 1, 9), rng.uniform(0, 2, 9)
    at = ";".join(f"{a!r},{b!r}" for a, b in zip(u, v))
    for k in ((0, 0), (1, 1)):
        out = subprocess.run([_cli(), "surface", "eval", str(f), "--at", at, "--derivative",
                              f"{k[0]},{k[1]}", "--format", "json"], capture_output=True,
                             text=True, check=True).stdout
        # the CLI evaluates point by point; derivatives from Python too, so the same bits
        # (shortest round-trip decimals both ways); values of many pairs take the batch's
        # span kernel: within its documented 32 eps max|P| of the point evaluation's
        got = np.array(json.loads(out)["points"])
        if k == (0, 0):
            bound = 64 * np.finfo(float).eps * np.abs(s.c).max()
            assert np.abs(got - s(u, v)).max() <= bound
        else:
            assert np.array_equal(got, s(u, v, *k))
    g = tmp_path / "g.json"
    subprocess.run([_cli(), "surface", "primitive", "torus", "--radius", "3", "--minor-radius",
                    "0.5", "--center", "1,2,3", "-o", str(g)], check=True)
    t = splinekit.from_json(g.read_text())
    ref = surfaces.torus(3.0, 0.5, center=(1, 2, 3))
    assert np.array_equal(t(u, v / 2), ref(u, v / 2))


def test_module_doctests():
    import doctest

    import splinekit._grids
    import splinekit._surfaces
    for mod in (splinekit._surfaces, splinekit.surfaces):
        r = doctest.testmod(mod, raise_on_error=False)
        assert r.failed == 0 and r.attempted > 0, mod


def test_random_bad_input_gives_a_value_or_a_splinekit_error():
    # 300 random constructions (NaN, inf, negative weights, knot counts that do not fit the
    # net, degrees 0..4, empty nets) and evaluations: each gives a finite value or one of the
    # package's exceptions; none crashes the interpreter or returns NaN
    rng = np.random.default_rng(11)
    errors = (splinekit.InvalidInputError, splinekit.OutOfDomainError, splinekit.NumericalError,
              ValueError)
    for _ in range(300):
        ku, kv = rng.integers(0, 5, 2)
        nu, nv = rng.integers(0, 6, 2)
        tu = np.sort(rng.uniform(0, 1, nu + ku + 1 + rng.integers(-1, 2)))
        tv = np.sort(rng.uniform(0, 1, nv + kv + 1 + rng.integers(-1, 2)))
        c = rng.uniform(-1, 1, (nu, nv, rng.integers(1, 4)))
        w = rng.uniform(-0.2, 2, (nu, nv)) if rng.random() < 0.5 else None
        if c.size and rng.random() < 0.2:
            c.flat[rng.integers(c.size)] = rng.choice([np.nan, np.inf])
        try:
            s = splinekit.BSplineSurface(tu, tv, c, int(ku), int(kv), w)
        except errors:
            continue
        u, v = rng.uniform(-0.5, 1.5, (2, 8))
        for call in (lambda: s(u, v), lambda: s(u, v, 1, 1), lambda: s.grid(np.sort(u), v),
                     lambda: s.normal(u, v), lambda: s.curvature(u, v)):
            try:
                r = call()
            except errors:
                continue
            vals = r.values() if isinstance(r, dict) else [r]
            assert all(np.all(np.isfinite(x)) for x in vals)
