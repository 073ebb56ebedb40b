# SPDX-License-Identifier: MIT
"""B-spline and NURBS surfaces: BSplineSurface (splinekit's surface.hpp and its tools).

A surface keeps the compiled surface of splinekit's core; every evaluation passes the
parameters as one float64 array and gets one array back (no Python loop per point), with
the GIL released in the core.
"""

import json
import os

import numpy as np

from . import _core
from ._core import InvalidInputError  # a ValueError: SciPy-style handlers still catch it
from ._forms import BSpline, _as_float_array, _order, _wrap

__all__ = ["BSplineSurface", "write_mesh", "from_surface_json"]

_POLICY = {"raise": "raise", "clamp": "clamp", True: "extrapolate", "extrapolate": "extrapolate"}


def _policy(extrapolate):
    try:
        return _POLICY[extrapolate]
    except (KeyError, TypeError):
        raise InvalidInputError(f"extrapolate = {extrapolate!r}: expected 'raise', 'clamp' or True "
                                "(extrapolate the end patches)") from None


def _pairs(u, v):
    """(uv (n, 2), broadcast shape) of two arrays of parameters."""
    ua = _as_float_array(u, "u").reshape(np.shape(u))  # ascontiguousarray makes 0-d 1-d
    va = _as_float_array(v, "v").reshape(np.shape(v))
    ub, vb = np.broadcast_arrays(ua, va)
    uv = np.empty(ub.shape + (2,))
    uv[..., 0] = ub
    uv[..., 1] = vb
    return uv.reshape(-1, 2), ub.shape


def _vec3(x, name):
    a = _as_float_array(x, name).reshape(-1)
    if a.size != 3:
        raise InvalidInputError(f"{name} must have 3 coordinates, got {a.size}")
    return [float(c) for c in a]


class BSplineSurface:
    """A tensor-product B-spline surface, or with ``weights`` a NURBS surface.

    ``BSplineSurface(tu, tv, c, ku, kv, weights=None)``: knot vectors ``tu`` (degree ``ku``,
    along u) and ``tv`` (degree ``kv``), control net ``c`` of shape ``(nu, nv, dim)`` (rows
    along u, each row a list along v: ``nu = len(tu) - ku - 1``), ``weights`` of shape
    ``(nu, nv)`` (positive). ``s(u, v, nu=0, nv=0)`` evaluates the point or the partial
    derivative d^(nu+nv)S / du^nu dv^nv on scalars or arrays of any broadcast shape.

    >>> import splinekit
    >>> s = splinekit.BSplineSurface([0, 0, 1, 1], [0, 0, 1, 1],
    ...     [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]], 1, 1)
    >>> s(0.5, 0.5).tolist()
    [0.5, 0.5, 0.25]
    """

    __slots__ = ("_core",)

    def __init__(self, tu, tv, c, ku, kv, weights=None):
        c = _as_float_array(c, "c")
        if c.ndim == 2:  # a net of scalars
            c = c[:, :, None]
        w = None if weights is None else _as_float_array(weights, "weights")
        self._core = _core.Surface.from_net(
            _as_float_array(tu, "tu").reshape(-1), _as_float_array(tv, "tv").reshape(-1), c,
            _order(ku, "ku"), _order(kv, "kv"), w)

    @classmethod
    def _from_core(cls, core):
        obj = cls.__new__(cls)
        obj._core = core
        return obj

    # -- attributes --------------------------------------------------------------------
    @property
    def tu(self):
        """Knot vector along u."""
        return self._core.knots_u()

    @property
    def tv(self):
        """Knot vector along v."""
        return self._core.knots_v()

    @property
    def c(self):
        """Control net, shape (nu, nv, dim) (Cartesian for a NURBS surface)."""
        return self._core.control_points()

    @property
    def ku(self):
        """Degree along u."""
        return self._core.degree_u

    @property
    def kv(self):
        """Degree along v."""
        return self._core.degree_v

    @property
    def weights(self):
        """Weights, shape (nu, nv), or None for a non-rational surface."""
        return self._core.weights()

    @property
    def is_rational(self):
        return self._core.kind == "nurbs"

    @property
    def dim(self):
        return self._core.dim

    @property
    def domain_u(self):
        return self._core.domain_u

    @property
    def domain_v(self):
        return self._core.domain_v

    @property
    def shape(self):
        """(nu, nv): control points along u and along v."""
        return self.c.shape[:2]

    # -- evaluation --------------------------------------------------------------------
    def __call__(self, u, v, nu=0, nv=0, *, extrapolate="raise", threads=1):
        """The point (nu = nv = 0) or partial derivative at (u, v): shape broadcast(u, v) +
        (dim,). extrapolate: 'raise' (OutOfDomainError outside the domain), 'clamp' or True."""
        uv, shape = _pairs(u, v)
        out = self._core.eval(uv, _order(nu), _order(nv), _policy(extrapolate), int(threads))
        return out.reshape(shape + (self.dim,))

    def grid(self, u, v, nu=0, nv=0, *, extrapolate="raise", threads=1):
        """Values on the grid u x v (1-D arrays): shape (len(u), len(v), dim) — splinekit's
        eval_grid (the basis along each axis computed once)."""
        ua = _as_float_array(u, "u").reshape(-1)
        va = _as_float_array(v, "v").reshape(-1)
        return self._core.grid(ua, va, _order(nu), _order(nv), _policy(extrapolate),
                               int(threads))

    def _differential(self, u, v, what, extrapolate):
        uv, shape = _pairs(u, v)
        r = self._core.differential(uv, what, _policy(extrapolate))
        return r.reshape(shape + (r.shape[1],))

    def normal(self, u, v, *, extrapolate="raise"):
        """Unit normal Su x Sv / |Su x Sv| (3-D surfaces; the limit at a pole): shape
        broadcast(u, v) + (3,)."""
        return self._differential(u, v, "normal", extrapolate)

    def fundamental_forms(self, u, v, *, extrapolate="raise"):
        """(E, F, G, L, M, N): the first and second fundamental forms, each of shape
        broadcast(u, v)."""
        r = self._differential(u, v, "forms", extrapolate)
        return tuple(r[..., i] for i in range(6))

    def gaussian_curvature(self, u, v, *, extrapolate="raise"):
        """K = k1 k2, shape broadcast(u, v)."""
        return self._differential(u, v, "curvature", extrapolate)[..., 0]

    def mean_curvature(self, u, v, *, extrapolate="raise"):
        """H = (k1 + k2) / 2 (signs follow the normal: a sphere with outward normal has
        H = -1/R)."""
        return self._differential(u, v, "curvature", extrapolate)[..., 1]

    def principal_curvatures(self, u, v, *, extrapolate="raise"):
        """(k1, k2, d1, d2): k1 >= k2 of shape broadcast(u, v), unit principal directions of
        shape broadcast(u, v) + (3,)."""
        r = self._differential(u, v, "curvature", extrapolate)
        return r[..., 2], r[..., 3], r[..., 4:7], r[..., 7:10]

    def curvature(self, u, v, *, extrapolate="raise"):
        """Everything at once: a dict with gaussian, mean, k1, k2, d1, d2, normal."""
        r = self._differential(u, v, "curvature", extrapolate)
        return {"gaussian": r[..., 0], "mean": r[..., 1], "k1": r[..., 2], "k2": r[..., 3],
                "d1": r[..., 4:7], "d2": r[..., 7:10], "normal": r[..., 10:13]}

    # -- operations (the same surface, other knots or degrees) -------------------------
    def insert_knot_u(self, u, times=1):
        return BSplineSurface._from_core(self._core.insert_knot_u(float(u), int(times)))

    def insert_knot_v(self, v, times=1):
        return BSplineSurface._from_core(self._core.insert_knot_v(float(v), int(times)))

    def refine_u(self, knots):
        return BSplineSurface._from_core(
            self._core.refine_u(_as_float_array(knots, "knots").reshape(-1)))

    def refine_v(self, knots):
        return BSplineSurface._from_core(
            self._core.refine_v(_as_float_array(knots, "knots").reshape(-1)))

    def elevate_u(self, times=1):
        return BSplineSurface._from_core(self._core.elevate_u(int(times)))

    def elevate_v(self, times=1):
        return BSplineSurface._from_core(self._core.elevate_v(int(times)))

    def split_u(self, u):
        """Two surfaces on [lo, u] x V and [u, hi] x V."""
        a, b = self._core.split_u(float(u))
        return BSplineSurface._from_core(a), BSplineSurface._from_core(b)

    def split_v(self, v):
        a, b = self._core.split_v(float(v))
        return BSplineSurface._from_core(a), BSplineSurface._from_core(b)

    def iso_u(self, u, *, extrapolate="raise"):
        """The curve v -> S(u, v) (a BSpline, or NURBS for a rational surface), exact."""
        return _wrap(self._core.iso_u(float(u), _policy(extrapolate)))

    def iso_v(self, v, *, extrapolate="raise"):
        """The curve u -> S(u, v), exact."""
        return _wrap(self._core.iso_v(float(v), _policy(extrapolate)))

    def bezier_patches(self):
        """The Bézier patches (one per pair of non-empty knot spans, u-span major)."""
        return [BSplineSurface._from_core(p) for p in self._core.bezier_patches()]

    # -- calculus ----------------------------------------------------------------------
    def integral(self, u0=None, u1=None, v0=None, v1=None):
        """The parametric integral of the coordinates, the vector of the dim integrals of
        S(u, v) du dv over [u0, u1] x [v0, v1] (None: that end of the domain; u0 > u1 or
        v0 > v1 flips the sign). Non-rational surfaces only (a NURBS's integral is not a
        sum over its control points: InvalidInputError); a bound outside the domain is an
        OutOfDomainError naming it. sum_ij c_ij I_i J_j by splinekit's 1-D calculus: the
        net as one vector-valued BSpline in u, integrated, then that result in v."""
        if self.is_rational:
            raise InvalidInputError("integral: a NURBS surface (weights) has no closed-form "
                                    "integral; evaluate it on a quadrature grid instead")
        net, (nu, nv), dim = self.c, self.shape, self.dim
        bounds = []
        for names, (lo, hi), pair in ((("u0", "u1"), self.domain_u, (u0, u1)),
                                      (("v0", "v1"), self.domain_v, (v0, v1))):
            for name, b, end in zip(names, pair, (lo, hi)):
                b = end if b is None else float(b)
                if not lo <= b <= hi:  # NaN too
                    raise _core.OutOfDomainError(f"integral: {name} = {b} is outside the "
                                                 f"domain [{lo}, {hi}]")
                bounds.append(b)
        cu = BSpline(self.tu, net.reshape(nu, nv * dim), self.ku).integrate(*bounds[:2])
        cv = BSpline(self.tv, cu.reshape(nv, dim), self.kv).integrate(*bounds[2:])
        return np.asarray(cv, dtype=np.float64).reshape(dim)

    # -- geometry ----------------------------------------------------------------------
    def closest_point(self, p, samples=8):
        """The surface point nearest to p (global over the domain). Returns
        (u, v, point, distance); for an (m, dim) array of points, arrays of each."""
        q = _as_float_array(p, "p")
        single = q.ndim <= 1
        uv, pts, dist = self._core.closest_point(q.reshape(-1, self.dim), int(samples))
        if single:
            return float(uv[0, 0]), float(uv[0, 1]), pts[0], float(dist[0])
        return uv[:, 0], uv[:, 1], pts, dist

    def intersect_line(self, origin, direction):
        """Where the line through origin along direction meets the (3-D) surface: (uv (n, 2),
        points (n, 3), t (n,)) sorted by t, the signed distance from origin along the unit
        direction (points = origin + t direction / |direction|)."""
        return self._core.intersect_line(_vec3(origin, "origin"), _vec3(direction, "direction"))

    def intersect_plane(self, point, normal, tolerance=1e-3):
        """The curves where the plane n.(x - point) = 0 cuts the surface: a list of
        (uv (n, 2), points (n, 3), closed) polylines within about `tolerance`."""
        return self._core.intersect_plane(_vec3(point, "point"), _vec3(normal, "normal"),
                                          float(tolerance))

    def tessellate(self, tolerance, *, normals=False, weld=True, max_vertices=4_000_000):
        """A triangle mesh within the chord `tolerance`: (vertices (n, 3), triangles (m, 3)
        uint32), and with normals=True also the unit vertex normals (n, 3)."""
        v, t, n, _ = self._core.tessellate(float(tolerance), bool(normals), bool(weld),
                                           int(max_vertices))
        return (v, t, n) if normals else (v, t)

    def write_mesh(self, path, tolerance, *, normals=True, weld=True):
        """Tessellates within `tolerance` and writes the mesh to `path`: .obj (text, with
        vertex normals), .stl (binary, float32) or .ply (ASCII). Returns (vertices, triangles)."""
        v, t, n, _ = self._core.tessellate(float(tolerance), bool(normals), bool(weld), 4_000_000)
        write_mesh(path, v, t, n if normals else None)
        return v, t

    # -- documents, pickling, printing -------------------------------------------------
    def to_json(self, **meta):
        """The CLI's surface document (docs/surfaces.md): type bspline_surface, with
        "weights" for a NURBS surface."""
        doc = {"version": 1, "type": "bspline_surface", "degree": [self.ku, self.kv],
               "knots": [[_num(x) for x in self.tu], [_num(x) for x in self.tv]],
               "control_points": [[[_num(x) for x in p] for p in row] for row in self.c]}
        w = self.weights
        if w is not None:
            doc["weights"] = [[_num(x) for x in row] for row in w]
        if meta:
            doc["meta"] = meta
        return json.dumps(doc)

    @staticmethod
    def from_json(text):
        return from_surface_json(text)

    def __reduce__(self):
        return (BSplineSurface, (self.tu, self.tv, self.c, self.ku, self.kv, self.weights))

    def __copy__(self):
        return self  # immutable

    def __deepcopy__(self, memo):
        return BSplineSurface(self.tu, self.tv, self.c, self.ku, self.kv, self.weights)

    def __eq__(self, other):
        if not isinstance(other, BSplineSurface):
            return NotImplemented
        wa, wb = self.weights, other.weights
        return (self.ku == other.ku and self.kv == other.kv
                and np.array_equal(self.tu, other.tu) and np.array_equal(self.tv, other.tv)
                and np.array_equal(self.c, other.c) and (wa is None) == (wb is None)
                and (wa is None or np.array_equal(wa, wb)))

    __hash__ = None

    def __repr__(self):
        nu, nv = self.shape
        kind = "NURBS" if self.is_rational else "B-spline"
        return (f"BSplineSurface({kind}, degree ({self.ku}, {self.kv}), {nu} x {nv} net, "
                f"dim {self.dim}, domain {self.domain_u} x {self.domain_v})")


def _num(v):
    """A JSON number with round-trip precision; integers without a decimal point."""
    v = float(v)
    if v.is_integer() and abs(v) < 2.0**53:
        return int(v)
    return v


def _net(value, field):
    """A (rows, cols, d) array from nested lists; ragged rows are named."""
    if not isinstance(value, list) or not value:
        raise InvalidInputError(f"field '{field}': expected a non-empty array of rows")
    for i, row in enumerate(value):
        if not isinstance(row, list) or not row:
            raise InvalidInputError(f"field '{field}[{i}]': expected a non-empty row (a list)")
        if len(row) != len(value[0]):
            raise InvalidInputError(f"field '{field}[{i}]': has {len(row)} entries, but row 0 has "
                                    f"{len(value[0])}")
        for j, p in enumerate(row):
            n = len(p) if isinstance(p, list) else None
            n0 = len(value[0][0]) if isinstance(value[0][0], list) else None
            if n != n0:
                raise InvalidInputError(f"field '{field}[{i}][{j}]': expected "
                                        + (f"{n0} coordinates" if n0 is not None else "a number"))
    try:
        a = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInputError(f"field '{field}': entries must be numbers") from None
    if not np.all(np.isfinite(a)):
        idx = tuple(int(i) for i in np.argwhere(~np.isfinite(a))[0])
        raise InvalidInputError(f"field '{field}{list(idx)}': {a[idx]} is not finite")
    return a


def from_surface_json(text):
    """The BSplineSurface of a surface document (type bspline_surface or nurbs_surface)."""
    try:
        doc = json.loads(text) if isinstance(text, (str, bytes, bytearray)) else text
    except json.JSONDecodeError as e:
        raise InvalidInputError(f"invalid JSON: {e}") from None
    if not isinstance(doc, dict):
        raise InvalidInputError("a surface document is a JSON object")
    if "version" in doc and (isinstance(doc["version"], bool) or doc["version"] != 1):
        raise InvalidInputError(
            f"field 'version': {doc['version']!r} is not the supported version 1")
    kind = doc.get("type")
    if kind not in ("bspline_surface", "nurbs_surface"):
        raise InvalidInputError(
            f"field 'type': {kind!r} is not 'bspline_surface' or 'nurbs_surface'")
    for key in doc:
        if key not in ("version", "type", "degree", "knots", "control_points", "weights", "meta"):
            raise InvalidInputError(f"unknown field '{key}'")
    for key in ("degree", "knots", "control_points"):
        if key not in doc:
            raise InvalidInputError(f"missing field '{key}'")
    deg = doc["degree"]
    if (not isinstance(deg, list) or len(deg) != 2
            or any(isinstance(d, bool) or not isinstance(d, int) for d in deg)):
        raise InvalidInputError(f"field 'degree': {deg!r} is not [p, q] (two integers)")
    kn = doc["knots"]
    if not isinstance(kn, list) or len(kn) != 2 or not all(isinstance(k, list) for k in kn):
        raise InvalidInputError("field 'knots': expected [U, V] (two knot vectors)")
    c = _net(doc["control_points"], "control_points")
    if c.ndim == 2:
        c = c[:, :, None]
    w = None
    if "weights" in doc:
        w = _net(doc["weights"], "weights")
        if w.shape != c.shape[:2]:
            raise InvalidInputError(
                f"field 'weights': is {w.shape[0]} x {w.shape[1]}, but the control "
                f"net is {c.shape[0]} x {c.shape[1]}")
    elif kind == "nurbs_surface":
        raise InvalidInputError(
            "missing field 'weights' (type \"nurbs_surface\" needs one weight per "
            "control point)")
    try:
        tu = np.array(kn[0], dtype=float)
        tv = np.array(kn[1], dtype=float)
    except (TypeError, ValueError):
        raise InvalidInputError("field 'knots': knots must be numbers") from None
    return BSplineSurface(tu, tv, c, deg[0], deg[1], w)


_MESH_FORMATS = {".obj": "obj", ".stl": "stl", ".ply": "ply"}


def write_mesh(path, vertices, triangles, normals=None):
    """Writes a triangle mesh (vertices (n, 3), triangles (m, 3) vertex indices, optional
    normals (n, 3)) as .obj, .stl (binary) or .ply, by the file's extension. Nothing is
    written if the mesh or the extension is refused."""
    ext = os.path.splitext(os.fspath(path))[1].lower()
    if ext not in _MESH_FORMATS:
        raise InvalidInputError(
            f"mesh file {os.fspath(path)!r}: the extension must be .obj, .stl or "
            ".ply")
    data = _core.mesh_file(_MESH_FORMATS[ext], _as_float_array(vertices, "vertices"),
                           np.asarray(triangles), None if normals is None
                           else _as_float_array(normals, "normals"))
    with open(path, "wb") as f:
        f.write(data)
