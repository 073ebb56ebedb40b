# SPDX-License-Identifier: MIT
"""Gridded data (splinekit's grid_spline.hpp): GridSpline, the N-D tensor-product spline with
a degree and end conditions per axis (interpolate_grid), and on it SciPy's
RectBivariateSpline (s = 0) and RegularGridInterpolator (the spline methods) with SciPy's
signatures, values and shapes (docs/python.md lists the differences).
"""

import math
import numbers

import numpy as np

from . import _core
from ._core import InvalidInputError  # a ValueError: SciPy-style handlers still catch it
from ._forms import BSpline, _as_float_array, _order
from ._surfaces import BSplineSurface

__all__ = ["GridSpline", "interpolate_grid", "RectBivariateSpline", "RegularGridInterpolator"]


def _policy(extrapolate):
    if extrapolate is True:
        return "extrapolate"
    if extrapolate in ("raise", "clamp"):
        return extrapolate
    raise InvalidInputError(f"extrapolate = {extrapolate!r}: expected True, 'raise' or 'clamp'")


def _orders(nu, n):
    if nu is None:
        return []
    if isinstance(nu, numbers.Integral) and not isinstance(nu, bool):
        nu = [nu] * n
    nu = [_order(d, "nu") for d in nu]
    if len(nu) != n:
        raise InvalidInputError(f"nu has {len(nu)} orders for a spline of {n} variables")
    return nu


def _end(cond, where):
    """(start, end, start_slope, end_slope) of one axis' bc_type in SciPy's notation."""
    if cond is None or cond == "not-a-knot":
        return "not-a-knot", "not-a-knot", 0.0, 0.0
    if cond in ("natural", "periodic"):
        return cond, cond, 0.0, 0.0
    if cond == "clamped":
        return "clamped", "clamped", 0.0, 0.0
    try:
        (d0, v0), (d1, v1) = cond
    except (TypeError, ValueError):
        raise InvalidInputError(
            f"bc_type{where} = {cond!r}: expected None, 'not-a-knot', 'natural', "
            "'clamped', 'periodic' or ((order, value), (order, value))") from None
    ends = []
    for d, v in ((d0, v0), (d1, v1)):
        if d == 1:
            ends.append(("clamped", float(v)))
        elif d == 2 and float(v) == 0.0:
            ends.append(("natural", 0.0))
        else:
            raise InvalidInputError(
                f"bc_type{where} = {cond!r}: an end is (1, slope) or (2, 0) — a "
                "grid takes one number per face")
    return ends[0][0], ends[1][0], ends[0][1], ends[1][1]


class GridSpline:
    """A tensor-product spline of N variables: s(x) = sum c[i0, i1, ...] prod B(x_a).

    ``GridSpline(t, c, k, extrapolate=True, periodic=None)`` from knot vectors ``t`` (one
    per axis), coefficients ``c`` of shape ``(len(t[a]) - k[a] - 1, ...)`` and degrees ``k``
    (as SciPy's NdBSpline); :func:`interpolate_grid` builds one through values on a grid.
    ``s(xi, nu=None)`` evaluates at points ``xi`` of shape ``(..., N)`` → shape ``(...)``;
    ``s.grid(x0, x1, ...)`` on the grid x0 × x1 × ... → shape ``(len(x0), len(x1), ...)``.
    """

    __slots__ = ("_core", "extrapolate")

    def __init__(self, t, c, k, extrapolate=True, periodic=None):
        t = [_as_float_array(ti, f"t[{a}]").reshape(-1) for a, ti in enumerate(t)]
        if isinstance(k, numbers.Integral):
            k = [k] * len(t)
        k = [_order(d, "k") for d in k]
        periodic = [False] * len(t) if periodic is None else [bool(p) for p in periodic]
        self._core = _core.GridSpline.from_knots(t, k, _as_float_array(c, "c").reshape(-1),
                                                 periodic)
        self.extrapolate = extrapolate

    @classmethod
    def _from_core(cls, core, extrapolate=True):
        obj = cls.__new__(cls)
        obj._core = core
        obj.extrapolate = extrapolate
        return obj

    @property
    def ndim(self):
        return self._core.ndim

    @property
    def t(self):
        """The knot vectors, one per axis."""
        return tuple(self._core.knots(a) for a in range(self.ndim))

    @property
    def k(self):
        """The degrees, one per axis."""
        return tuple(self._core.degree(a) for a in range(self.ndim))

    @property
    def c(self):
        """Coefficients, shape (n_0, n_1, ...)."""
        return self._core.coefficients()

    @property
    def periodic(self):
        return tuple(self._core.periodic(a) for a in range(self.ndim))

    @property
    def domain(self):
        """((lo, hi), ...) per axis."""
        return tuple(self._core.domain(a) for a in range(self.ndim))

    def __call__(self, xi, nu=None, extrapolate=None):
        """Values (or the partial derivative of orders nu, one per axis) at the points xi,
        shape (..., ndim) → (...)."""
        x = _as_float_array(xi, "xi").reshape(np.shape(xi))
        n = self.ndim
        if x.ndim == 0 or x.shape[-1] != n:
            if n == 1:
                x = x[..., None]
            else:
                raise InvalidInputError(f"xi must have shape (..., {n}), got {x.shape}")
        shape = x.shape[:-1]
        pol = _policy(self.extrapolate if extrapolate is None else extrapolate)
        return self._core.eval(x.reshape(-1, n), _orders(nu, n), pol).reshape(shape)

    def grid(self, *axes, nu=None, extrapolate=None):
        """Values on the grid axes[0] x axes[1] x ...: shape (len(axes[0]), ...), one axis
        contracted at a time."""
        if len(axes) == 1 and self.ndim > 1:
            axes = tuple(axes[0])
        ax = [_as_float_array(a, f"axes[{i}]").reshape(-1) for i, a in enumerate(axes)]
        if len(ax) != self.ndim:
            raise InvalidInputError(f"grid: {len(ax)} axes for a spline of {self.ndim} variables")
        pol = _policy(self.extrapolate if extrapolate is None else extrapolate)
        return self._core.grid(ax, _orders(nu, self.ndim), pol)

    def to_surface(self):
        """A 2-D spline as the BSplineSurface (x, y, s(x, y)) (Greville control points)."""
        return BSplineSurface._from_core(self._core.to_surface())

    def __reduce__(self):
        return (_rebuild_grid, (self.t, self.c, self.k, self.extrapolate, self.periodic))

    def __repr__(self):
        return (f"GridSpline({self.ndim} variables, degrees {self.k}, coefficients "
                f"{tuple(self._core.shape())}, domain {self.domain})")


def _rebuild_grid(t, c, k, extrapolate, periodic):
    return GridSpline(t, c, k, extrapolate, periodic)


def interpolate_grid(points, values, k=3, bc_type=None, *, extrapolate=True):
    """The tensor-product spline through values on the grid points[0] x points[1] x ...
    (values of shape (len(points[0]), len(points[1]), ...)).

    k: the degree, one for all axes or one per axis. bc_type (SciPy's notation, as
    make_interp_spline): None / 'not-a-knot', 'natural', 'clamped', 'periodic',
    ((1, slope), (1, slope)), ((2, 0), (2, 0)); one for all axes, or a list with one per axis.
    """
    axes = [_as_float_array(p, f"points[{a}]").reshape(-1) for a, p in enumerate(points)]
    n = len(axes)
    v = _as_float_array(values, "values")
    want = tuple(len(a) for a in axes)
    if v.shape != want:
        raise InvalidInputError(f"values has shape {v.shape}; the grid needs {want}")
    ks = [k] * n if isinstance(k, numbers.Integral) else list(k)
    if len(ks) != n:
        raise InvalidInputError(f"k has {len(ks)} degrees for {n} axes")
    bcs = bc_type if isinstance(bc_type, list) else [bc_type] * n
    if len(bcs) != n:
        raise InvalidInputError(f"bc_type has {len(bcs)} entries for {n} axes")
    ends = [_end(b, f"[{a}]" if isinstance(bc_type, list) else "") for a, b in enumerate(bcs)]
    core = _core.GridSpline.interpolate(axes, v.reshape(-1), [_order(d, "k") for d in ks],
                                        [e[0] for e in ends], [e[1] for e in ends],
                                        [e[2] for e in ends], [e[3] for e in ends])
    return GridSpline._from_core(core, extrapolate)


def _clip(a, lo, hi, name):
    """a in [lo, hi] (FITPACK's fpintb takes the B-splines as zero outside the base interval)."""
    a = float(a)
    if math.isnan(a):
        raise InvalidInputError(f"{name} = nan (splinekit refuses NaN input)")
    return min(max(a, lo), hi)


def _basis_integral(t, c, k, a, b, names):
    """sum_i c[i, ...] * (the integral of the B-spline B_i over [a, b] clipped to the base
    interval [t[k], t[n]]); a > b gives the negative — FITPACK's fpintb, computed by
    splinekit's own 1-D calculus (BSpline.integrate of the vector-valued spline)."""
    s = BSpline(t, c, k)
    lo, hi = s.domain
    return s.integrate(_clip(a, lo, hi, names[0]), _clip(b, lo, hi, names[1]))


class _BivariateSplineBase:
    """The calls SciPy's bivariate splines share, on a 2-D GridSpline (self._spline) that
    evaluates clamped to its box, as FITPACK does."""

    def _set(self, spline):
        self._spline = spline
        self.degrees = tuple(spline.k)
        tx, ty = spline.t
        self.tck = (tx, ty, spline.c.reshape(-1))

    def __call__(self, x, y, dx=0, dy=0, grid=True):
        """Values or partial derivatives: on the grid x × y (sorted 1-D arrays; shape
        (x.size, y.size)) or, with grid=False, at the broadcast points (x[i], y[i])."""
        x = _as_float_array(x, "x").reshape(np.shape(x))  # keep 0-d as 0-d
        y = _as_float_array(y, "y").reshape(np.shape(y))
        nu = [_order(dx, "dx"), _order(dy, "dy")]
        self._check_orders(nu[0], nu[1])
        if grid:
            x, y = x.reshape(-1), y.reshape(-1)
            if x.size == 0 or y.size == 0:
                return np.zeros((x.size, y.size))
            if x.size >= 2 and not np.all(np.diff(x) >= 0.0):
                raise InvalidInputError("x must be strictly increasing when `grid` is True")
            if y.size >= 2 and not np.all(np.diff(y) >= 0.0):
                raise InvalidInputError("y must be strictly increasing when `grid` is True")
            return self._spline.grid(x, y, nu=nu, extrapolate="clamp")
        x, y = np.broadcast_arrays(x, y)
        return self._spline(np.stack([x, y], axis=-1), nu=nu, extrapolate="clamp")

    def _check_orders(self, dx, dy):
        """As SciPy (FITPACK's parder, pardeu, pardtc): 0 <= dx < kx and 0 <= dy < ky (0 < k),
        else InvalidInputError (a ValueError) naming the order."""
        for name, d, k in (("dx", dx, self.degrees[0]), ("dy", dy, self.degrees[1])):
            if d < 0:
                raise InvalidInputError(f"{name} = {d}: order of derivative must be positive "
                                        "or zero")
            if d > 0 and d >= k:
                raise InvalidInputError(f"{name} = {d}: order of derivative must be less than "
                                        f"degree of spline (k{name[1]} = {k})")

    def ev(self, xi, yi, dx=0, dy=0):
        """Values at the points (xi[i], yi[i]) (broadcast)."""
        return self.__call__(xi, yi, dx=dx, dy=dy, grid=False)

    def get_knots(self):
        """(tx, ty): the full knot vectors."""
        return self.tck[:2]

    def get_coeffs(self):
        """The coefficients, flat (C order: c[i * ny + j])."""
        return self.tck[2]

    def integral(self, xa, xb, ya, yb):
        """The integral of the spline over [xa, xb] x [ya, yb], as SciPy's (FITPACK's
        dblint): the spline is taken as zero outside its box (the part of the rectangle
        outside adds nothing), and xa > xb or ya > yb flips the sign."""
        tx, ty, c = self.tck
        kx, ky = self.degrees
        cx = c.reshape(len(tx) - kx - 1, len(ty) - ky - 1)
        # sum_ij c_ij I_i J_j: first the x integrals (one per column j), then y
        cy = _basis_integral(tx, cx, kx, xa, xb, ("xa", "xb"))
        return float(_basis_integral(ty, cy, ky, ya, yb, ("ya", "yb")))

    def partial_derivative(self, dx, dy):
        """The partial derivative d^(dx+dy) s / dx^dx dy^dy as a spline of degrees
        (kx - dx, ky - dy) on the knots tx[dx:-dx], ty[dy:-dy] (SciPy's
        _DerivedBivariateSpline); dx = dy = 0 returns self. As SciPy: 0 <= dx < kx and
        0 <= dy < ky, else InvalidInputError (a ValueError)."""
        dx, dy = _order(dx, "dx"), _order(dy, "dy")
        if dx == 0 and dy == 0:
            return self
        self._check_orders(dx, dy)
        kx, ky = self.degrees
        tx, ty, c = self.tck
        cx = c.reshape(len(tx) - kx - 1, len(ty) - ky - 1)
        if dx:  # differentiate every column (a vector-valued spline in x) by splinekit's 1-D rule
            d = BSpline(tx, cx, kx).derivative(dx)
            tx, cx = d.t, d.c
        if dy:
            d = BSpline(ty, cx.T, ky).derivative(dy)
            ty, cx = d.t, d.c.T
        return _DerivedBivariateSpline._from_tck((tx, ty, cx.reshape(-1), kx - dx, ky - dy))

    def to_grid_spline(self):
        """The GridSpline behind it (splinekit's tensor spline)."""
        return self._spline


class RectBivariateSpline(_BivariateSplineBase):
    """SciPy's RectBivariateSpline(x, y, z, bbox=[None]*4, kx=3, ky=3, s=0) for s = 0: the
    interpolating tensor spline (the same knots and coefficients as FITPACK's for
    kx, ky in {1, 2, 3, 5}). Evaluation outside the box clamps to it, as FITPACK does;
    integral(xa, xb, ya, yb) and partial_derivative(dx, dy) as SciPy's.
    """

    def __init__(self, x, y, z, bbox=[None] * 4, kx=3, ky=3, s=0):  # noqa: B006 (SciPy's)
        x = _as_float_array(x, "x").reshape(-1)
        y = _as_float_array(y, "y").reshape(-1)
        z = _as_float_array(z, "z")
        if not np.all(np.diff(x) > 0.0):
            raise InvalidInputError("x must be strictly increasing")
        if not np.all(np.diff(y) > 0.0):
            raise InvalidInputError("y must be strictly increasing")
        if z.ndim != 2 or z.shape[0] != x.size:
            raise InvalidInputError("x dimension of z must have same number of elements as x")
        if z.shape[1] != y.size:
            raise InvalidInputError("y dimension of z must have same number of elements as y")
        bbox = list(np.ravel(np.array(bbox, dtype=object)))
        if len(bbox) != 4:
            raise InvalidInputError("bbox shape should be (4,)")
        ext = [x[0], x[-1], y[0], y[-1]]
        for i, (b, e) in enumerate(zip(bbox, ext)):
            if b is not None and float(b) != float(e):
                raise InvalidInputError(
                    f"bbox[{i}] = {b}: splinekit interpolates on the data's box "
                    f"only (bbox[{i}] must be None or {e})")
        if s is not None and not s >= 0.0:
            raise InvalidInputError("s should be s >= 0.0")
        if s not in (None, 0):
            raise InvalidInputError(
                f"s = {s}: splinekit's RectBivariateSpline interpolates (s = 0) "
                "only; the C++ library has no smoothing on grids")
        for name, kk in (("kx", kx), ("ky", ky)):
            kk = _order(kk, name)
            if not 1 <= kk <= 5:
                raise InvalidInputError(f"{name} = {kk} must be between 1 and 5")
            if kk == 4:
                raise InvalidInputError(f"{name} = 4: FITPACK places the knots of degree 4 "
                                        "asymmetrically; use splinekit.interpolate_grid for its "
                                        "symmetric degree-4 spline")
        self._set(interpolate_grid([x, y], z, [int(kx), int(ky)]))
        self.fp = 0.0

    def get_residual(self):
        return self.fp


class _DerivedBivariateSpline(_BivariateSplineBase):
    """A spline made from the knots and coefficients of another (SciPy's
    _DerivedBivariateSpline, what partial_derivative returns): __call__, ev, integral,
    partial_derivative, get_knots, get_coeffs, tck, degrees; fp and get_residual raise
    AttributeError, as SciPy's."""

    _invalid_why = ("is unavailable, because _DerivedBivariateSpline instance is not "
                    "constructed from data that are to be interpolated or smoothed, but derived "
                    "from the underlying knots and coefficients of another spline object")

    @classmethod
    def _from_tck(cls, tck):
        """From (tx, ty, c, kx, ky), c flat in C order (as SciPy's _from_tck)."""
        if len(tck) != 5:
            raise InvalidInputError("tck should be a 5 element tuple of tx, ty, c, kx, ky")
        tx, ty, c, kx, ky = tck
        tx = _as_float_array(tx, "tx").reshape(-1)
        ty = _as_float_array(ty, "ty").reshape(-1)
        kx, ky = _order(kx, "kx"), _order(ky, "ky")
        c = _as_float_array(c, "c").reshape(len(tx) - kx - 1, len(ty) - ky - 1)
        obj = cls.__new__(cls)
        obj._set(GridSpline([tx, ty], c, [kx, ky], extrapolate="clamp"))
        return obj

    @property
    def fp(self):
        raise AttributeError(f'attribute "fp" {self._invalid_why}')

    def get_residual(self):
        raise AttributeError(f'method "get_residual" {self._invalid_why}')


class RegularGridInterpolator:
    """SciPy's RegularGridInterpolator(points, values, method='linear', bounds_error=True,
    fill_value=nan) for the methods a tensor spline computes: 'linear' and 'slinear' (degree
    1), 'cubic' (3) and 'quintic' (5), not-a-knot per axis — built once instead of at every
    call. values may have trailing dimensions; points may be descending.
    """

    _DEGREE = {"linear": 1, "slinear": 1, "cubic": 3, "quintic": 5}

    def __init__(self, points, values, method="linear", bounds_error=True, fill_value=np.nan):
        self._degree(method)
        self.method = method
        self.bounds_error = bounds_error
        grid, flip = [], []
        for i, p in enumerate(points):
            p = _as_float_array(p, f"points[{i}]").reshape(-1)
            if p.size >= 2 and np.all(np.diff(p) < 0.0):
                p = p[::-1]
                flip.append(i)
            elif not np.all(np.diff(p) > 0.0):
                raise InvalidInputError(
                    f"The points in dimension {i} must be strictly ascending or "
                    "descending")
            grid.append(p)
        self.grid = tuple(grid)
        v = _as_float_array(values, "values")
        n = len(grid)
        if v.ndim < n:
            raise InvalidInputError(
                f"There are {n} point arrays, but values has {v.ndim} dimensions")
        for i, p in enumerate(grid):
            if v.shape[i] != p.size:
                raise InvalidInputError(f"There are {p.size} points and {v.shape[i]} values in "
                                        f"dimension {i}")
        if flip:
            v = np.flip(v, axis=flip)
        self.values = v
        if fill_value is not None and not np.isscalar(fill_value):
            fill_value = np.asarray(fill_value, dtype=float)
        self.fill_value = fill_value
        self._splines = {}

    def _degree(self, method):
        if method == "nearest":
            raise InvalidInputError("method 'nearest' is not a spline; splinekit's "
                                    "RegularGridInterpolator has 'linear', 'slinear', 'cubic', "
                                    "'quintic'")
        if method not in self._DEGREE:
            raise InvalidInputError(f"Method '{method}' is not defined")
        return self._DEGREE[method]

    def _spline_list(self, method):
        k = self._degree(method)
        if k not in self._splines:
            n = len(self.grid)
            flat = self.values.reshape(self.values.shape[:n] + (-1,))
            self._splines[k] = [interpolate_grid(self.grid, flat[..., j], k)
                                for j in range(flat.shape[-1])]
        return self._splines[k]

    def __call__(self, xi, method=None):
        """Values at xi of shape (..., ndim) (or a tuple of coordinate arrays):
        shape xi.shape[:-1] + values.shape[ndim:]."""
        method = self.method if method is None else method
        splines = self._spline_list(method)
        n = len(self.grid)
        if isinstance(xi, tuple) and len(xi) == n:
            xi = np.stack(np.broadcast_arrays(*[_as_float_array(a, "xi") for a in xi]), -1)
        x = _as_float_array(xi, "xi")
        if x.ndim == 1:
            x = x.reshape(-1, n) if x.size % n == 0 else x
        if x.shape[-1] != n:
            raise InvalidInputError(
                f"The requested sample points xi have dimension {x.shape[-1]} but "
                f"this RegularGridInterpolator has dimension {n}")
        shape = x.shape[:-1]
        x = x.reshape(-1, n)
        if np.isnan(x).any():
            i = int(np.argwhere(np.isnan(x))[0][0])
            raise InvalidInputError(f"xi[{i}] is NaN (splinekit refuses NaN input)")
        inside = np.ones(len(x), dtype=bool)
        for i, p in enumerate(self.grid):
            inside &= (p[0] <= x[:, i]) & (x[:, i] <= p[-1])
        if self.bounds_error and not inside.all():
            i = next(i for i, p in enumerate(self.grid)
                     if not np.all((p[0] <= x[:, i]) & (x[:, i] <= p[-1])))
            raise InvalidInputError(f"One of the requested xi is out of bounds in dimension {i}")
        res = np.stack([s(x, extrapolate=True) for s in splines], axis=-1)
        if not self.bounds_error and self.fill_value is not None:
            res[~inside] = self.fill_value
        return res.reshape(shape + self.values.shape[n:])
