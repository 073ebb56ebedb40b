# SPDX-License-Identifier: MIT
"""The forms: PPoly, BSpline, NURBS (and Bezier), with SciPy's attributes and call signature.

Each object keeps its numbers in SciPy's layout (PPoly: ``c[m, i, ...]`` highest power first,
``x``; BSpline: ``t``, ``c`` of shape ``(n, ...)``, ``k``) and a compiled curve from splinekit's
core, built from them once; evaluation reads the parameter array in place and writes a new
(or the given ``out``) float64 array with the GIL released.
"""

import numbers

import numpy as np

from . import _core

__all__ = ["PPoly", "BSpline", "NURBS", "Bezier", "Curve"]

_POLICY = {"raise": 0, "clamp": 1, True: 2}


def _as_float_array(a, name):
    """a as a float64 ndarray (no copy when it is one), refusing what is not real numbers."""
    if isinstance(a, np.ndarray):
        arr = a
    else:
        try:
            arr = np.asarray(a)
        except (ValueError, TypeError) as e:
            raise TypeError(f"{name} must be an array of real numbers: {e}") from None
    if arr.dtype.kind not in "fiub":
        raise TypeError(f"{name} must hold real numbers, got dtype {arr.dtype}")
    return np.ascontiguousarray(arr, dtype=np.float64)


def _order(nu, name="nu"):
    if isinstance(nu, (bool, np.bool_)) or not isinstance(nu, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {nu!r}")
    return int(nu)


class Curve:
    """What every splinekit curve offers (evaluation, geometry, conversions, JSON, pickle).

    Subclasses set ``self._core`` (the compiled curve), ``self._trailing`` (the shape of one
    value), ``self.axis`` and ``self.extrapolate``.
    """

    __slots__ = ()

    # -- evaluation --------------------------------------------------------------------
    def __call__(self, x, nu=0, extrapolate=None, *, out=None, threads=1):
        """Value (nu = 0) or nu-th derivative at x (any shape), as SciPy's __call__.

        extrapolate: None (the object's setting), True (extend the end pieces), False (NaN
        outside the domain, as SciPy), 'periodic', or splinekit's 'raise' (OutOfDomainError
        outside) and 'clamp'. out: a float64 C-contiguous array of the result's shape.
        threads: threads of the batch evaluator (large batches only).
        """
        nu = _order(nu)
        if nu < 0:
            raise ValueError(f"derivative order nu = {nu} must be >= 0")
        if extrapolate is None:
            extrapolate = self.extrapolate
        xa = np.asarray(x)
        if xa.dtype.kind not in "fiub":
            raise TypeError(f"x must hold real numbers, got dtype {xa.dtype}")
        xshape = xa.shape
        xf = np.ascontiguousarray(xa, dtype=np.float64).reshape(-1)
        lo, hi = self._core.domain
        mask = None
        if isinstance(extrapolate, str):
            if extrapolate == "periodic":
                policy = 3  # the core wraps into [lo, hi) (fmod: no digits lost far away)
            elif extrapolate in ("raise", "clamp"):
                policy = _POLICY[extrapolate]
            else:
                raise ValueError(f"extrapolate = {extrapolate!r}: expected True, False, "
                                 "'periodic', 'raise' or 'clamp'")
        elif extrapolate:
            policy = 2
        else:
            policy = 1
            mask = ~((xf >= lo) & (xf <= hi))
        shape = xshape + self._trailing
        ndim_x = len(xshape)
        perm = None
        if self.axis != 0:
            order = list(range(len(shape)))
            perm = order[ndim_x:ndim_x + self.axis] + order[:ndim_x] + order[ndim_x + self.axis:]
        if out is not None:
            if not isinstance(out, np.ndarray) or out.dtype != np.float64:
                raise TypeError("out must be a numpy float64 array")
            want = shape if perm is None else tuple(shape[p] for p in perm)
            if out.shape != want:
                raise ValueError(f"out has shape {out.shape}; the result has shape {want}")
            target = out if perm is None else out.transpose(np.argsort(perm))
            if not target.flags.c_contiguous:
                raise ValueError("out must be C-contiguous (in the interpolation-axis order)")
            flat = target.reshape(-1, self._core.dim) if target.size else target.reshape(0, 1)
            if target.size:
                self._core.eval(xf, nu, policy, flat, threads)
            if mask is not None and mask.any():
                target.reshape(len(xf), -1)[mask] = np.nan
            return out
        res = self._core.eval(xf, nu, policy, None, threads)
        if mask is not None and mask.any():
            res[mask] = np.nan
        res = res.reshape(shape)
        if perm is not None:
            res = res.transpose(perm)
        return res

    # -- splinekit's own verbs (names of docs/vocabulary.md) -----------------------------
    @property
    def domain(self):
        """(lo, hi): the parameter interval."""
        return self._core.domain

    @property
    def dim(self):
        """Number of coordinates of a value (the product of the trailing shape)."""
        return self._core.dim

    @property
    def degree(self):
        """Polynomial degree of the pieces."""
        return self._core.degree

    def breakpoints(self):
        """The distinct parameters where pieces meet, with the domain's ends."""
        return self._core.breakpoints()

    def control_points(self):
        """(n, dim) control points (B-spline forms; Cartesian for NURBS)."""
        return self._core.control_points()

    def arc_length(self, a=None, b=None, tolerance=1e-10, *, full_output=False):
        """Length of the curve over [a, b] (default: the domain), adaptive Gauss-Kronrod.

        With full_output, returns (length, error_bound, intervals).
        """
        r = _core.arc_length(self._core, a, b, tolerance)
        return r if full_output else r[0]

    def closest_point(self, p):
        """The curve point nearest to p (one point, or an (m, dim) array of points).

        Returns (u, point, distance); for an array of points, arrays of each.
        """
        q = _as_float_array(p, "p")
        single = q.ndim <= 1
        u, pts, dist = _core.closest_points(self._core, q.reshape(-1, self.dim))
        if single:
            return float(u[0]), pts[0], float(dist[0])
        return u, pts, dist

    def equal_arc_length_parameters(self, n, tolerance=1e-10):
        """n >= 2 parameters at equal arc length along the curve."""
        return _core.equal_arc_length_parameters(self._core, int(n), tolerance)

    def curvature(self, u):
        """Curvature kappa(u) (2-D or 3-D curves) at the parameters u (any shape)."""
        ua = _as_float_array(u, "u")
        return _core.curvature(self._core, ua.reshape(-1)).reshape(ua.shape)

    def bounding_box(self):
        """(lo, hi, lo_parameter, hi_parameter): the tight axis-aligned box of the curve."""
        return _core.bounding_box(self._core)

    def flatten(self, tolerance=1e-3):
        """(parameters, points): a polyline within `tolerance` of the curve."""
        return _core.flatten(self._core, tolerance)

    def intersections(self, other, tolerance=1e-9):
        """(u_self, u_other, points) where this curve meets `other` (2-D curves)."""
        return _core.intersections(self._core, other._core, tolerance)

    # -- calculus (docs/calculus.md; SciPy's names and arguments) -------------------------
    def integrate(self, a, b, extrapolate=None, *, full_output=False, tolerance=None):
        """Definite integral from a to b (see splinekit._calculus.integrate)."""
        from ._calculus import integrate

        return integrate(self, a, b, extrapolate, full_output=full_output, tolerance=tolerance)

    def antiderivative(self, nu=1):
        """The nu-th antiderivative, a curve of the same kind (zero at the domain's start)."""
        from ._calculus import antiderivative

        return antiderivative(self, nu)

    def solve(self, y=0.0, discontinuity=True, extrapolate=None, *, component=None,
              full_output=False):
        """Parameters where the curve equals y (see splinekit._calculus.solve)."""
        from ._calculus import solve

        return solve(self, y, discontinuity, extrapolate, component=component,
                     full_output=full_output)

    def roots(self, discontinuity=True, extrapolate=None, *, component=None, full_output=False):
        """The zeros: solve(0)."""
        from ._calculus import roots

        return roots(self, discontinuity, extrapolate, component=component,
                     full_output=full_output)

    def extrema(self, a=None, b=None, *, component=None, ends=False):
        """(minima, maxima): parameters of the local extrema (interior unless ends=True)."""
        from ._calculus import extrema

        return extrema(self, a, b, component=component, ends=ends)

    def to_json(self, **meta):
        """The CLI's JSON spline document (docs/format.md) of this curve."""
        from ._json import to_json

        return to_json(self, meta or None)

    def to_scipy(self):
        """The equivalent scipy.interpolate object (exact: the same numbers)."""
        from ._scipy import to_scipy

        return to_scipy(self)

    def __copy__(self):
        # A new object sharing the (immutable) compiled curve and arrays; its attributes
        # (extrapolate, axis) can then be changed independently.
        new = self.__class__.__new__(self.__class__)
        for klass in type(self).__mro__:
            for name in getattr(klass, "__slots__", ()):
                if hasattr(self, name):
                    setattr(new, name, getattr(self, name))
        if hasattr(self, "__dict__"):
            new.__dict__.update(self.__dict__)
        return new

    def __deepcopy__(self, memo):
        return self._clone()


def _wrap(core, extrapolate=True, trailing=None, axis=0):
    """The package object for a compiled curve."""
    trailing = (core.dim,) if trailing is None else tuple(trailing)
    kind = core.kind
    if kind == "ppoly":
        obj = PPoly.__new__(PPoly)
    elif kind == "bspline":
        obj = BSpline.__new__(BSpline)
    else:
        obj = NURBS.__new__(NURBS)
    obj._init_core(core, extrapolate, trailing, axis)
    return obj


class PPoly(Curve):
    """Piecewise polynomial in SciPy's layout: c[m, i, ...] is the coefficient of
    (x - x[i])**(k - 1 - m) on [x[i], x[i + 1]] (highest power first).

    PPoly(c, x, extrapolate=None, axis=0), as scipy.interpolate.PPoly (x increasing).
    """

    __slots__ = ("_core", "_trailing", "axis", "extrapolate", "_c", "_x")

    def __init__(self, c, x, extrapolate=None, axis=0):
        c = _as_float_array(c, "c")
        x = _as_float_array(x, "x")
        if c.ndim < 2:
            raise ValueError("Coefficients array must be at least 2-dimensional.")
        if not 0 <= axis < c.ndim - 1:
            raise ValueError(f"axis={axis} must be between 0 and {c.ndim - 1}")
        if axis != 0:
            c = np.moveaxis(np.moveaxis(c, axis + 1, 0), axis + 1, 0)
        if x.ndim != 1:
            raise ValueError("x must be 1-dimensional")
        if x.size < 2:
            raise ValueError("at least 2 breakpoints are needed")
        if c.shape[1] != x.size - 1:
            raise ValueError("number of coefficients != len(x)-1")
        trailing = c.shape[2:]
        k, m = c.shape[:2]
        dim = int(np.prod(trailing)) if trailing else 1
        cc, xc = c.reshape(k, m, dim), x
        empty = np.diff(x) == 0
        if empty.any() and not empty.all():
            # SciPy allows zero-length intervals (PPoly.from_spline makes them); they are never
            # selected for evaluation, so the core keeps only the non-empty ones.
            keep = ~empty
            cc, xc = cc[:, keep], np.r_[x[:-1][keep], x[-1]]
        asc = np.ascontiguousarray(np.moveaxis(cc[::-1], 0, 1))
        core = _core.Curve.from_ppoly(xc, asc)
        self._init_core(core, True if extrapolate is None else extrapolate, trailing, axis)
        self._c = np.ascontiguousarray(c)
        self._x = x

    def _init_core(self, core, extrapolate, trailing, axis):
        if extrapolate != "periodic" and not isinstance(extrapolate, str):
            extrapolate = bool(extrapolate)
        self._core = core
        self.extrapolate = extrapolate
        self._trailing = tuple(trailing)
        self.axis = axis
        self._c = None
        self._x = None

    @classmethod
    def construct_fast(cls, c, x, extrapolate=None, axis=0):
        return cls(c, x, extrapolate, axis)

    @property
    def x(self):
        """Breakpoints, shape (m + 1,)."""
        if self._x is None:
            self._x = self._core.breakpoints()
        return self._x

    @property
    def c(self):
        """Coefficients, shape (k, m, ...) (SciPy's layout, highest power first)."""
        if self._c is None:
            a = self._core.coefficients()  # (m, k, dim), ascending
            k = a.shape[1]
            self._c = np.ascontiguousarray(np.moveaxis(a, 1, 0)[::-1]).reshape(
                (k, a.shape[0]) + self._trailing)
        return self._c

    def derivative(self, nu=1):
        """The nu-th derivative as a PPoly (SciPy's layout: order k - nu)."""
        nu = _order(nu)
        if nu < 0:  # as SciPy: a negative order is an antiderivative
            return self.antiderivative(-nu)
        return _wrap(self._core.derivative_curve(nu), self.extrapolate, self._trailing, self.axis)

    def to_bspline(self, bezier=False, tolerance=None):
        """The same curve in B-spline form (minimal knots, or every breakpoint p times)."""
        return _wrap(self._core.to_bspline(bezier, tolerance), self.extrapolate, self._trailing,
                     self.axis)

    def to_ppoly(self):
        return self

    def __reduce__(self):
        return (_rebuild_ppoly, (type(self), self.c, self.x, self.extrapolate, self.axis))

    def _clone(self):
        return _rebuild_ppoly(type(self), self.c.copy(), self.x.copy(), self.extrapolate,
                              self.axis)

    def __repr__(self):
        return (f"{type(self).__name__}(segments={self.x.size - 1}, order={self.c.shape[0]}, "
                f"domain=[{self.x[0]!r}, {self.x[-1]!r}], shape={self._trailing})")


def _rebuild_ppoly(cls, c, x, extrapolate, axis):
    """A PPoly (or subclass) from its stored (already axis-moved) layout."""
    p = cls.__new__(cls)
    PPoly.__init__(p, c, x, extrapolate, 0)
    p.axis = axis
    return p


class BSpline(Curve):
    """B-spline of degree k on knots t with coefficients c of shape (n, ...), n = len(t) - k - 1.

    BSpline(t, c, k, extrapolate=True, axis=0), as scipy.interpolate.BSpline.
    """

    __slots__ = ("_core", "_trailing", "axis", "extrapolate", "_t", "_c", "_k")

    def __init__(self, t, c, k, extrapolate=True, axis=0):
        k = _order(k, "k")
        if k < 0:
            raise ValueError("Spline order cannot be negative.")
        t = _as_float_array(t, "t")
        c = _as_float_array(c, "c")
        if t.ndim != 1:
            raise ValueError("Knot vector must be one-dimensional.")
        if c.ndim < 1:
            raise ValueError("Coefficients must be at least 1-dimensional.")
        if not -c.ndim <= axis < c.ndim:
            raise ValueError(f"axis {axis} is out of bounds for c of dimension {c.ndim}")
        axis %= c.ndim
        if axis != 0:
            c = np.moveaxis(c, axis, 0)
        n = t.size - k - 1
        if n < k + 1:
            raise ValueError(f"Need at least {2 * k + 2} knots for degree {k}")
        if c.shape[0] < n:
            raise ValueError("Knots, coefficients and degree are inconsistent.")
        trailing = c.shape[1:]
        dim = int(np.prod(trailing)) if trailing else 1
        core = _core.Curve.from_bspline(t, np.ascontiguousarray(c[:n]).reshape(n, dim), k)
        self._init_core(core, extrapolate, trailing, axis)
        self._t, self._c, self._k = t, np.ascontiguousarray(c), k

    def _init_core(self, core, extrapolate, trailing, axis):
        if extrapolate != "periodic" and not isinstance(extrapolate, str):
            extrapolate = bool(extrapolate)
        self._core = core
        self.extrapolate = extrapolate
        self._trailing = tuple(trailing)
        self.axis = axis
        self._t = self._c = None
        self._k = core.degree

    @classmethod
    def construct_fast(cls, t, c, k, extrapolate=True, axis=0):
        return cls(t, c, k, extrapolate, axis)

    @property
    def t(self):
        """Knots, shape (n + k + 1,)."""
        if self._t is None:
            self._t = self._core.knots()
        return self._t

    @property
    def c(self):
        """Coefficients, shape (n, ...)."""
        if self._c is None:
            cp = self._core.control_points()
            self._c = cp.reshape((cp.shape[0],) + self._trailing)
        return self._c

    @property
    def k(self):
        """Degree."""
        return self._k

    @property
    def tck(self):
        return self.t, self.c, self.k

    def derivative(self, nu=1):
        """The nu-th derivative as a BSpline of degree k - nu."""
        nu = _order(nu)
        if nu < 0:  # as SciPy: a negative order is an antiderivative
            return self.antiderivative(-nu)
        return _wrap(self._core.derivative_curve(nu), self.extrapolate, self._trailing, self.axis)

    def insert_knot(self, u, times=1):
        """The same curve with the knot u inserted `times` times (Boehm)."""
        return _wrap(self._core.insert_knot(float(u), int(times)), self.extrapolate,
                     self._trailing, self.axis)

    def refine(self, knots):
        """The same curve with all of `knots` inserted (Oslo-style refinement)."""
        return _wrap(self._core.refine(_as_float_array(knots, "knots").reshape(-1)),
                     self.extrapolate, self._trailing, self.axis)

    def elevate(self, times=1):
        """The same curve as a B-spline of degree k + times."""
        return _wrap(self._core.elevate(int(times)), self.extrapolate, self._trailing, self.axis)

    def split(self, u):
        """(left, right): the curve cut at u, each a curve of its own."""
        a, b = self._core.split(float(u))
        return (_wrap(a, self.extrapolate, self._trailing, self.axis),
                _wrap(b, self.extrapolate, self._trailing, self.axis))

    def remove_knot(self, u, times=1, tolerance=0.0):
        """(curve, removed): up to `times` copies of the knot u removed within `tolerance`."""
        c, removed = self._core.remove_knot(float(u), int(times), float(tolerance))
        return _wrap(c, self.extrapolate, self._trailing, self.axis), removed

    def to_ppoly(self):
        """The same curve as a PPoly (one piece per non-empty knot span)."""
        return _wrap(self._core.to_ppoly(), self.extrapolate, self._trailing, self.axis)

    def to_bspline(self, bezier=False, tolerance=None):
        return self

    def __reduce__(self):
        return (_rebuild_bspline, (self.t, self.c, self.k, self.extrapolate, self.axis))

    def _clone(self):
        return _rebuild_bspline(self.t.copy(), self.c.copy(), self.k, self.extrapolate,
                                self.axis)

    def __repr__(self):
        return (f"{type(self).__name__}(k={self.k}, n={self.t.size - self.k - 1}, "
                f"domain=[{self.domain[0]!r}, {self.domain[1]!r}], shape={self._trailing})")


def _rebuild_bspline(t, c, k, extrapolate, axis):
    b = BSpline(t, c, k, extrapolate, 0)
    b.axis = axis
    return b


class NURBS(Curve):
    """Rational B-spline: knots t, Cartesian control points c (n, dim), weights w (n,) > 0."""

    __slots__ = ("_core", "_trailing", "axis", "extrapolate", "_t", "_c", "_w", "_k")

    def __init__(self, t, c, k, weights, extrapolate=True):
        k = _order(k, "k")
        t = _as_float_array(t, "t")
        c = _as_float_array(c, "c")
        if c.ndim == 1:
            c = c[:, None]
        w = _as_float_array(weights, "weights").reshape(-1)
        core = _core.Curve.from_nurbs(t, c.reshape(c.shape[0], -1), w, k)
        self._init_core(core, extrapolate, c.shape[1:], 0)

    def _init_core(self, core, extrapolate, trailing, axis):
        self._core = core
        self.extrapolate = extrapolate if isinstance(extrapolate, str) else bool(extrapolate)
        self._trailing = tuple(trailing)
        self.axis = axis
        self._t = core.knots()
        self._c = core.control_points().reshape((-1,) + self._trailing)
        self._w = core.weights()
        self._k = core.degree

    t = property(lambda self: self._t, doc="Knots.")
    c = property(lambda self: self._c, doc="Cartesian control points (n, ...).")
    w = weights = property(lambda self: self._w, doc="Weights (n,).")
    k = property(lambda self: self._k, doc="Degree.")

    def insert_knot(self, u, times=1):
        return _wrap(self._core.insert_knot(float(u), int(times)), self.extrapolate,
                     self._trailing)

    def refine(self, knots):
        return _wrap(self._core.refine(_as_float_array(knots, "knots").reshape(-1)),
                     self.extrapolate, self._trailing)

    def elevate(self, times=1):
        return _wrap(self._core.elevate(int(times)), self.extrapolate, self._trailing)

    def split(self, u):
        a, b = self._core.split(float(u))
        return _wrap(a, self.extrapolate, self._trailing), _wrap(b, self.extrapolate,
                                                                   self._trailing)

    def __reduce__(self):
        return (NURBS, (self.t, self.c, self.k, self.w, self.extrapolate))

    def _clone(self):
        return NURBS(self.t.copy(), self.c.copy(), self.k, self.w.copy(), self.extrapolate)

    def __repr__(self):
        return f"NURBS(k={self.k}, n={self.c.shape[0]}, dim={self.dim})"


def Bezier(points, weights=None):
    """The Bezier curve of the given control points on u in [0, 1] (rational with weights):
    a BSpline (or NURBS) with clamped knots and no interior knot."""
    p = _as_float_array(points, "points")
    if p.ndim == 1:
        p = p[:, None]
    k = p.shape[0] - 1
    if k < 0:
        raise ValueError("a Bezier curve needs at least one control point")
    t = np.r_[np.zeros(k + 1), np.ones(k + 1)]
    if weights is None:
        return BSpline(t, p, k, extrapolate=True)
    return NURBS(t, p, k, weights)


def _set_axis(self, axis):
    self.axis = axis
    return self


BSpline._set_axis = _set_axis
