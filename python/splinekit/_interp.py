# SPDX-License-Identifier: MIT
"""SciPy's constructors with SciPy's signatures: CubicSpline, PchipInterpolator,
Akima1DInterpolator, make_interp_spline, make_lsq_spline; and splinekit's periodic ones,
interpolate_closed_curve and fit_periodic."""

import numpy as np

from . import _core
from ._forms import BSpline, PPoly, _as_float_array, _order

__all__ = ["CubicSpline", "PchipInterpolator", "Akima1DInterpolator", "make_interp_spline",
           "make_lsq_spline", "interpolate_closed_curve", "fit_periodic"]

_EMPTY = np.zeros(0)


def _prepare(x, y, axis, name="y"):
    """x (n,), y moved to (n, ...) and flattened to (n, cols); the trailing shape."""
    x = _as_float_array(x, "x")
    y = _as_float_array(y, name)
    if x.ndim != 1:
        raise ValueError("`x` must be 1-dimensional.")
    if y.ndim == 0:
        raise ValueError(f"`{name}` must be at least 1-dimensional.")
    axis = axis % y.ndim
    y = np.moveaxis(y, axis, 0)
    if y.shape[0] != x.size:
        raise ValueError(f"The length of `{name}` along `axis`={axis} doesn't match the length "
                         "of `x`")
    trailing = y.shape[1:]
    return x, np.ascontiguousarray(y).reshape(x.size, -1), trailing, axis


def _end_condition(bc, cols):
    """(kind, values) for the core: 0 not-a-knot, 1 natural, 2 first, 3 second, 4 periodic."""
    if isinstance(bc, str):
        named = {"not-a-knot": (0, _EMPTY), "natural": (1, _EMPTY), "clamped": (2, _EMPTY),
                 "periodic": (4, _EMPTY)}
        if bc not in named:
            raise ValueError(f"bc_type {bc!r} is not allowed.")
        return named[bc]
    try:
        order, value = bc
    except (TypeError, ValueError):
        raise ValueError(f"bc_type {bc!r}: expected a string or a pair (order, value)") from None
    order = _order(order, "derivative order")
    if order not in (1, 2):
        raise ValueError("The specified derivative order must be 1 or 2.")
    v = _as_float_array(value, "bc_type value").reshape(-1)
    if v.size == 1 and cols > 1:
        v = np.full(cols, v[0])
    if v.size != cols:
        raise ValueError(f"`deriv_value` size {v.size} is not the expected one {cols}.")
    return (2 if order == 1 else 3), v


class CubicSpline(PPoly):
    """Cubic spline through (x, y): CubicSpline(x, y, axis=0, bc_type='not-a-knot',
    extrapolate=None), as scipy.interpolate.CubicSpline.

    bc_type: 'not-a-knot', 'natural', 'clamped', 'periodic', or a pair of them or of
    (order, value) with order 1 or 2, e.g. ((1, 0.5), (2, -1.0)).

    >>> import numpy as np, splinekit
    >>> s = splinekit.CubicSpline([0, 1, 2, 3], [0, 1, 0, 1], bc_type='natural')
    >>> float(s(1.5))
    0.5
    """

    def __init__(self, x, y, axis=0, bc_type="not-a-knot", extrapolate=None):
        x, y2, trailing, axis = _prepare(x, y, axis)
        cols = y2.shape[1]
        if isinstance(bc_type, str):
            left = right = _end_condition(bc_type, cols)
        else:
            try:
                bl, br = bc_type
            except (TypeError, ValueError):
                raise ValueError("bc_type must be a string or a pair of conditions") from None
            left, right = _end_condition(bl, cols), _end_condition(br, cols)
        if (left[0] == 4) != (right[0] == 4):
            raise ValueError("'periodic' must be given for both ends")
        if extrapolate is None:
            extrapolate = "periodic" if left[0] == 4 else True
        core = _core.cubic_spline(x, y2, left[0], left[1], right[0], right[1])
        self._init_core(core, extrapolate, trailing, axis)


class PchipInterpolator(PPoly):
    """Monotone piecewise cubic (Fritsch-Carlson, SciPy's end slopes):
    PchipInterpolator(x, y, axis=0, extrapolate=None)."""

    def __init__(self, x, y, axis=0, extrapolate=None):
        x, y2, trailing, axis = _prepare(x, y, axis)
        core = _core.monotone(x, y2, "pchip")
        self._init_core(core, True if extrapolate is None else extrapolate, trailing, axis)


class Akima1DInterpolator(PPoly):
    """Akima's piecewise cubic: Akima1DInterpolator(x, y, axis=0, method='akima',
    extrapolate=None); method='makima' gives the modified Akima slopes. As SciPy, it does not
    extrapolate by default (NaN outside the data)."""

    def __init__(self, x, y, axis=0, *, method="akima", extrapolate=None):
        if method not in ("akima", "makima"):
            raise NotImplementedError(f"`method`={method} is unsupported.")
        x, y2, trailing, axis = _prepare(x, y, axis)
        core = _core.monotone(x, y2, method)
        self._init_core(core, False if extrapolate is None else extrapolate, trailing, axis)


def _derivs(side, cols):
    if side is None:
        return []
    if isinstance(side, str):
        named = {"natural": [(2, 0.0)], "clamped": [(1, 0.0)], "not-a-knot": []}
        if side not in named:
            raise ValueError(f"Unknown boundary condition: {side}")
        side = named[side]
    out = []
    for order, value in side:
        v = _as_float_array(value, "bc_type value").reshape(-1)
        if v.size == 1 and cols > 1:
            v = np.full(cols, v[0])
        out.append((_order(order, "derivative order"), np.ascontiguousarray(v)))
    return out


def make_interp_spline(x, y, k=3, t=None, bc_type=None, axis=0, check_finite=True):
    """The interpolating B-spline of degree k, as scipy.interpolate.make_interp_spline.

    Knots: SciPy's choice (not-a-knot for odd k, midpoints for even k; with derivative end
    conditions the data with multiplicity k + 1 at the ends) unless t is given. bc_type: None,
    'natural', 'clamped', 'not-a-knot', 'periodic', or (left, right) lists of (order, value).

    'periodic' (y[0] == y[-1] as np.allclose judges, t None): SciPy's periodic knots and
    coefficients, C^{k-1} across the seam, extrapolate='periodic'. For k = 1 SciPy returns the
    same function on clamped knots with extrapolate=True; splinekit keeps it periodic.
    """
    k = _order(k, "k")
    x, y2, trailing, axis = _prepare(x, y, axis)
    if k == 0:
        if t is not None or (bc_type is not None and not _is_periodic(bc_type)):
            raise ValueError("Too much info for k=0: t and bc_type can only be None.")
        if np.any(x[1:] <= x[:-1]):
            raise ValueError("Expect x to be a 1D strictly increasing sequence.")
        return BSpline(np.r_[x, x[-1]], y2.reshape((x.size,) + trailing), 0, axis=0)._set_axis(axis)
    cols = y2.shape[1]
    if bc_type is None or isinstance(bc_type, str):
        if bc_type == "periodic":
            if t is not None:
                raise NotImplementedError("For periodic case t is constructed automatically "
                                          "and can not be passed manually")
            b = BSpline.__new__(BSpline)
            b._init_core(_core.interpolate_periodic(x, y2, k), "periodic", trailing, axis)
            return b
        left = right = bc_type
    else:
        try:
            left, right = bc_type
        except (TypeError, ValueError):
            raise ValueError("bc_type must be None, a string or a pair (left, right)") from None
    core = _core.interpolate(x, y2, k, None if t is None else _as_float_array(t, "t"),
                             _derivs(left, cols), _derivs(right, cols))
    b = BSpline.__new__(BSpline)
    b._init_core(core, True, trailing, axis)
    return b


def _is_periodic(bc_type):
    return isinstance(bc_type, str) and bc_type == "periodic"


def make_lsq_spline(x, y, t, k=3, w=None, axis=0, check_finite=True):
    """The least-squares B-spline of degree k on knots t (weights w: sum (w (y - s(x)))^2),
    as scipy.interpolate.make_lsq_spline."""
    k = _order(k, "k")
    x, y2, trailing, axis = _prepare(x, y, axis)
    t = _as_float_array(t, "t")
    wv = None if w is None else _as_float_array(w, "w").reshape(-1)
    core = _core.fit(x, y2, t, k, wv)
    b = BSpline.__new__(BSpline)
    b._init_core(core, True, trailing, axis)
    return b


def interpolate_closed_curve(points, k=3, parameterization="chord_length"):
    """The closed B-spline curve of degree k through points (m, dim), not repeated: the curve
    returns to points[0] by itself, C^{k-1} everywhere; parameters ('uniform',
    'chord_length' or 'centripetal') over the closed polygon in [0, 1]. extrapolate='periodic'.
    """
    pts = _as_float_array(points, "points")
    if pts.ndim == 1:
        pts = pts.reshape(-1, 1)
    if pts.ndim != 2:
        raise ValueError("points must be a (m, dim) array")
    b = BSpline.__new__(BSpline)
    b._init_core(_core.interpolate_closed_curve(pts, _order(k, "k"), str(parameterization)),
                 "periodic", pts.shape[1:], 0)
    return b


def fit_periodic(x, y, breakpoints, k=3, w=None, axis=0):
    """The periodic least-squares B-spline of degree k (minimising sum (w (y - s(x)))^2) on
    the periodic knots over breakpoints (one period [breakpoints[0], breakpoints[-1]], one
    free coefficient per span); x may be unsorted and outside the period (wrapped).
    extrapolate='periodic'."""
    x, y2, trailing, axis = _prepare(x, y, axis)
    wv = None if w is None else _as_float_array(w, "w").reshape(-1)
    b = BSpline.__new__(BSpline)
    b._init_core(_core.fit_periodic(x, y2, _as_float_array(breakpoints, "breakpoints"),
                                    _order(k, "k"), wv), "periodic", trailing, axis)
    return b
