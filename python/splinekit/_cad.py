# SPDX-License-Identifier: MIT
"""The CAD curve toolkit (docs/cad_tools.md) on splinekit's curves, with the C++ names:
methods reverse, subcurve, transform, extend, offset, reduce_degree, continuity_at_knots
(alias continuity) on every curve, and the functions join, circular_arc (alias arc),
ellipse, ellipse_arc and elliptic_arc (exact NURBS)."""

import numbers

import numpy as np

from . import _core
from ._forms import Curve, PPoly, _as_float_array, _wrap

__all__ = ["join", "circular_arc", "arc", "ellipse", "ellipse_arc", "elliptic_arc"]

_CONTINUITY = ("c0", "g1", "c1", "c2")


def _same(self, core):
    """The result in the same trailing shape and settings as self (the dimension is kept)."""
    return _wrap(core, self.extrapolate, self._trailing, self.axis)


def _number(v, name):
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {v!r}")
    return float(v)


def _continuity(c):
    if c not in _CONTINUITY:
        raise ValueError(f"continuity = {c!r}: expected 'c0', 'g1', 'c1' or 'c2'")
    return c


def reverse(self):
    """The same curve traversed backwards on the same domain [a, b]: r(a + b - u) = s(u).
    Control points (and weights) reversed, knots a + b - t (reversing twice gives the curve
    back bit for bit for dyadic knots of a moderate range)."""
    return _same(self, _core.cad_reverse(self._core))


def subcurve(self, a, b):
    """The part on [a, b] (domain lo <= a < b <= hi), the same form: a B-spline or NURBS by
    knot insertion (clamped at a and b, sub(u) = s(u)), a PPoly by splitting."""
    return _same(self, _core.cad_subcurve(self._core, _number(a, "a"), _number(b, "b")))


def transform(self, matrix):
    """The curve mapped by x -> A x + t: `matrix` has r rows of dim + 1 entries (A | t) (r the
    new dimension), or dim + 1 rows with the last (0, ..., 0, 1). For a NURBS a projective
    (dim + 1) x (dim + 1) matrix acts on the homogeneous control points (weights change and
    must stay positive)."""
    m = _as_float_array(matrix, "matrix")
    if m.ndim != 2:
        raise ValueError(f"matrix must be 2-D (rows of dim + 1 entries), got shape {m.shape}")
    core = _core.cad_transform(self._core, m.tolist())
    return _same(self, core) if core.dim == self.dim else _wrap(core, self.extrapolate)


def extend(self, point, continuity="c1", at="end"):
    """The curve with one new span from its end (at='start': its start) to `point`, with
    continuity 'c0' (a straight segment), 'g1'/'c1' or 'c2' there; a B-spline (a PPoly is
    converted exactly; a NURBS is refused). The original part keeps its parameters."""
    p = _as_float_array(point, "point").reshape(-1)
    return _same(self, _core.cad_extend(self._core, p, _continuity(continuity), at))


def continuity_at_knots(self, tolerance=1e-9):
    """[(u, c, g)] for each interior breakpoint: the C^c and G^g order reached (-1: a jump),
    derivatives compared to the relative `tolerance` (docs/cad_tools.md)."""
    return [(float(u), int(c), int(g))
            for u, c, g in _core.cad_continuity_at_knots(self._core, _number(tolerance,
                                                                             "tolerance"))]


def offset(self, distance, tolerance=1e-6, *, full_output=False):
    """The offset of a planar curve at signed `distance` to the left of its direction of
    travel, a cubic BSpline within `tolerance` of C(u) + d N(u) (same parameter). Refused
    (InvalidInputError) where |d| reaches the radius of curvature. With full_output:
    (curve, error, spans)."""
    core, err, spans = _core.cad_offset(self._core, _number(distance, "distance"),
                                        _number(tolerance, "tolerance"))
    c = _wrap(core, self.extrapolate)
    return (c, float(err), int(spans)) if full_output else c


def reduce_degree(self, tolerance=1e-6):
    """(curve, error_bound): the curve with its degree lowered by one within `tolerance`
    (a B-spline; a PPoly is converted exactly; a NURBS is refused). error_bound bounds the
    distance max |C(u) - R(u)| (convex hull of the Bezier points of the difference)."""
    core, bound = _core.cad_reduce_degree(self._core, _number(tolerance, "tolerance"))
    return _same(self, core), float(bound)


for _f in (reverse, subcurve, transform, extend, continuity_at_knots, offset, reduce_degree):
    setattr(Curve, _f.__name__, _f)
Curve.continuity = continuity_at_knots


def _points(c):
    """Control points (a PPoly's of its exact B-spline form)."""
    return (c.to_bspline() if isinstance(c, PPoly) else c).control_points()


def join(curves, continuity="c0", tolerance=None, *, full_output=False):
    """The curves appended one after the other as one B-spline (a NURBS when any is one;
    NURBS joins are c0 only), with `continuity` 'c0', 'g1', 'c1' or 'c2' at each joint:
    each next curve's start is moved onto the previous end (within `tolerance`, default 1e-9
    times the largest control-point coordinate, at least 1e-9), and for g1/c1/c2 its first
    control points (docs/cad_tools.md). With full_output: (curve, [(gap, moved, scale)] per
    joint)."""
    curves = list(curves)
    if len(curves) < 2:
        raise ValueError(f"join needs at least 2 curves, got {len(curves)}")
    for i, c in enumerate(curves):
        if not isinstance(c, Curve):
            raise TypeError(f"curves[{i}] is a {type(c).__name__}, not a splinekit curve")
    _continuity(continuity)
    if tolerance is None:
        big = max([1.0] + [float(np.max(np.abs(_points(c)), initial=0.0)) for c in curves])
        tolerance = 1e-9 * big
    tol = _number(tolerance, "tolerance")
    core, joints = curves[0]._core, []
    for c in curves[1:]:
        core, gap, moved, scale = _core.cad_join(core, c._core, continuity, tol)
        joints.append((float(gap), float(moved), float(scale)))
    first = curves[0]
    out = _wrap(core, first.extrapolate, first._trailing if core.dim == first.dim else None)
    return (out, joints) if full_output else out


def _unit(degrees):
    return "degrees" if degrees else "radians"


def circular_arc(center, radius, start, end, *, degrees=False, x=None, y=None):
    """A circular arc of `radius` about `center` from angle `start` to `end` (end < start:
    clockwise; at most one turn) as an exact quadratic NURBS on [0, 1] (1-4 pieces of at
    most 90 degrees). 2-D by default (angle 0 along +x); in any dimension, give the plane's
    directions x and y (y is made orthogonal to x). Angles in radians, or degrees=True
    (exact control points at multiples of 90 degrees)."""
    c = _as_float_array(center, "center").reshape(-1)
    if x is None and y is None:
        if c.size != 2:
            raise ValueError("a circular arc in 3-D or more needs the plane's directions x and y")
        x, y = [1.0, 0.0], [0.0, 1.0]
    elif x is None or y is None:
        raise ValueError("give both x and y (the plane of the arc), or neither")
    core = _core.cad_circular_arc(c, _as_float_array(x, "x").reshape(-1),
                                  _as_float_array(y, "y").reshape(-1), _number(radius, "radius"),
                                  _number(start, "start"), _number(end, "end"), _unit(degrees))
    return _wrap(core)


def arc(center, radius, start=0.0, end=360.0, *, degrees=True):
    """circular_arc in the plane with the CLI's defaults (`splinekit arc`): degrees, 0..360."""
    return circular_arc(center, radius, start, end, degrees=degrees)


def ellipse_arc(center, rx, ry, rotation, start, end, *, degrees=False):
    """An arc of the planar ellipse with semi-axes rx (along the direction at angle
    `rotation`) and ry, parametric angle `start` to `end`, as an exact quadratic NURBS."""
    core = _core.cad_ellipse_arc(_as_float_array(center, "center").reshape(-1),
                                 _number(rx, "rx"), _number(ry, "ry"),
                                 _number(rotation, "rotation"), _number(start, "start"),
                                 _number(end, "end"), _unit(degrees))
    return _wrap(core)


def ellipse(center, rx, ry, rotation=0.0, *, degrees=False):
    """The whole planar ellipse (4 quarter pieces from the end of the rx axis), exact NURBS."""
    full = 360.0 if degrees else 2 * np.pi
    return ellipse_arc(center, rx, ry, rotation, 0.0, full, degrees=degrees)


def elliptic_arc(center, u, v, start, end, *, degrees=False):
    """The arc center + cos(θ) u + sin(θ) v, θ from start to end, in any dimension (u, v
    conjugate semi-diameters), as an exact quadratic NURBS on [0, 1]."""
    core = _core.cad_elliptic_arc(_as_float_array(center, "center").reshape(-1),
                                  _as_float_array(u, "u").reshape(-1),
                                  _as_float_array(v, "v").reshape(-1), _number(start, "start"),
                                  _number(end, "end"), _unit(degrees))
    return _wrap(core)
