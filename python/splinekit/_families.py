# SPDX-License-Identifier: MIT
"""splinekit's own families, with the C++ names: Hermite, cardinal, Catmull-Rom,
Kochanek-Bartels (all piecewise cubic, returned as PPoly in the key parameter), NURBS, Bezier
and the uniform cubic B-spline."""

import numpy as np

from . import _core
from ._forms import NURBS, BSpline, Bezier, _as_float_array, _wrap

__all__ = ["hermite", "cardinal", "catmull_rom", "kochanek_bartels", "nurbs", "bezier",
           "uniform_cubic"]


def _points(points, name="points"):
    p = _as_float_array(points, name)
    if p.ndim == 1:
        return np.ascontiguousarray(p[:, None]), ()
    if p.ndim != 2:
        raise ValueError(f"{name} must be (n,) or (n, dim), got shape {p.shape}")
    return p, (p.shape[1],)


def _keys(keys):
    return None if keys is None else _as_float_array(keys, "keys").reshape(-1)


def hermite(points, tangents, keys=None, closed=False):
    """Cubic Hermite spline through points with the given tangents (d/du at each key);
    keys default to 0, 1, 2, ..."""
    p, trailing = _points(points)
    d, _ = _points(tangents, "tangents")
    return _wrap(_core.hermite(p, d, _keys(keys), bool(closed)), True, trailing)


def cardinal(points, tension=0, keys=None, closed=False):
    """Cardinal spline: tangents (1 - tension) (P_{i+1} - P_{i-1}) / (u_{i+1} - u_{i-1})."""
    p, trailing = _points(points)
    return _wrap(_core.cardinal(p, float(tension), _keys(keys), bool(closed)), True, trailing)


def catmull_rom(points, alpha=0.5, closed=False):
    """Catmull-Rom spline with parameterization exponent alpha (0 uniform, 0.5 centripetal,
    1 chordal); the parameter runs over the alpha knots."""
    p, trailing = _points(points)
    return _wrap(_core.catmull_rom(p, float(alpha), bool(closed)), True, trailing)


def kochanek_bartels(points, tension=0, continuity=0, bias=0, keys=None, closed=False):
    """Kochanek-Bartels spline; tension, continuity, bias: one value or one per key."""
    p, trailing = _points(points)

    def per_key(v, name):
        return _as_float_array(v, name).reshape(-1)

    return _wrap(_core.kochanek_bartels(p, per_key(tension, "tension"),
                                        per_key(continuity, "continuity"),
                                        per_key(bias, "bias"), _keys(keys), bool(closed)),
                 True, trailing)


def nurbs(t, c, k, weights):
    """NURBS curve: knots t, Cartesian control points c (n, dim), weights (n,) > 0."""
    return NURBS(t, c, k, weights)


def bezier(points, weights=None):
    """Bezier curve on [0, 1] (rational with weights)."""
    return Bezier(points, weights)


def uniform_cubic(y, a=0.0, b=None):
    """The uniform cubic B-spline whose control points are y (n >= 4), on knots spaced 1
    apart (or spread evenly over [a, b]): domain [t_3, t_n]."""
    p, trailing = _points(y, "y")
    n = p.shape[0]
    if n < 4:
        raise ValueError(f"a uniform cubic B-spline needs at least 4 control points, got {n}")
    if b is None:
        t = a + np.arange(n + 4, dtype=float)
    else:
        t = np.linspace(a, b, n - 2)
        h = t[1] - t[0]
        t = np.r_[a - 3 * h + np.arange(3) * h, t, b + h * np.arange(1, 4)]
    return BSpline(t, p.reshape((n,) + trailing), 3)
