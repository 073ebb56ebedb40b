# SPDX-License-Identifier: MIT
"""Surfaces from primitives, curves and grids of points (splinekit's surface_primitives.hpp
and surface_fit.hpp). Every primitive and construction is an exact NURBS surface in 3-D.

The names are the C++ ones (plane_surface, cylinder_surface, cone_surface, sphere_surface,
torus_surface, revolve, extrude, ruled_surface, loft, interpolate_surface, fit_surface,
surface_parameters); sphere, cylinder, cone, torus, plane and ruled are short aliases.

>>> import splinekit
>>> s = splinekit.surfaces.sphere_surface(2.0)
>>> import numpy as np
>>> bool(abs(np.linalg.norm(s(0.3, 0.6)) - 2.0) < 1e-14)
True
"""

import math

from . import _core
from ._core import InvalidInputError  # a ValueError: SciPy-style handlers still catch it
from ._forms import Curve, _as_float_array, _order
from ._surfaces import BSplineSurface, _vec3

__all__ = ["plane_surface", "cylinder_surface", "cone_surface", "sphere_surface", "torus_surface",
           "revolve", "extrude", "ruled_surface", "loft", "interpolate_surface", "fit_surface",
           "surface_parameters", "plane", "cylinder", "cone", "sphere", "torus", "ruled"]

_TWO_PI = 2 * math.pi


def _wrap(core):
    return BSplineSurface._from_core(core)


def _frame(center, axis, reference):
    return (_vec3(center, "center"), _vec3(axis, "axis"),
            _vec3((0, 0, 0) if reference is None else reference, "reference"))


def _curve(c, name):
    if not isinstance(c, Curve):
        raise TypeError(f"{name} must be a splinekit curve (BSpline, NURBS, PPoly, ...), got "
                        f"{type(c).__name__}")
    return c._core


def plane_surface(origin=(0, 0, 0), u_edge=(1, 0, 0), v_edge=(0, 1, 0)):
    """The flat patch origin + u u_edge + v v_edge on [0, 1]^2 (degree (1, 1))."""
    return _wrap(_core.plane_surface(_vec3(origin, "origin"), _vec3(u_edge, "u_edge"),
                                     _vec3(v_edge, "v_edge")))


def cylinder_surface(radius, height, center=(0, 0, 0), axis=(0, 0, 1), reference=None,
                     angle=_TWO_PI):
    """The cylinder about `axis` from the base centre `center` up: u around (degree 2), v
    along the axis (degree 1), both in [0, 1]. reference: the direction of angle 0 (default:
    the coordinate axis least aligned with `axis`)."""
    return _wrap(_core.cylinder_surface(float(radius), float(height),
                                        *_frame(center, axis, reference), float(angle)))


def cone_surface(radius, height, center=(0, 0, 0), axis=(0, 0, 1), reference=None,
                 angle=_TWO_PI, top_radius=0.0):
    """The cone (a frustum when top_radius > 0): v = 0 at the base, v = 1 at the apex."""
    return _wrap(_core.cone_surface(float(radius), float(height),
                                    *_frame(center, axis, reference), float(angle),
                                    float(top_radius)))


def sphere_surface(radius, center=(0, 0, 0), axis=(0, 0, 1), reference=None, angle=_TWO_PI):
    """The sphere: u the longitude (around `axis`), v from the south pole (0) to the north
    pole (1)."""
    return _wrap(_core.sphere_surface(float(radius), *_frame(center, axis, reference),
                                      float(angle)))


def torus_surface(major_radius, minor_radius, center=(0, 0, 0), axis=(0, 0, 1),
                  reference=None, angle=_TWO_PI):
    """The torus: u around the axis, v around the tube (from the outer equator)."""
    return _wrap(_core.torus_surface(float(major_radius), float(minor_radius),
                                     *_frame(center, axis, reference), float(angle)))


def revolve(profile, axis_point=(0, 0, 0), axis=(0, 0, 1), angle=_TWO_PI):
    """The surface swept by rotating the curve `profile` (2-D curves lie in z = 0) by `angle`
    about the line through axis_point along axis: u around, v along the profile."""
    return _wrap(_core.revolve(_curve(profile, "profile"), _vec3(axis_point, "axis_point"),
                               _vec3(axis, "axis"), float(angle)))


def extrude(curve, direction):
    """S(u, v) = C(u) + v direction, v in [0, 1]."""
    return _wrap(_core.extrude(_curve(curve, "curve"), _vec3(direction, "direction")))


def ruled_surface(a, b):
    """S(u, v) = (1 - v) A(u) + v B(u) after making the curves compatible (u in [0, 1])."""
    return _wrap(_core.ruled_surface(_curve(a, "a"), _curve(b, "b")))


def loft(sections, degree_v=3, parameterization="chord_length", *, full_output=False):
    """The skinned surface through the curves `sections` (u along them, v across): S(u, v_k)
    is section k. With full_output, returns (surface, v_k)."""
    cores = [_curve(c, f"sections[{i}]") for i, c in enumerate(sections)]
    s, params = _core.loft(cores, _order(degree_v, "degree_v"), str(parameterization))
    return (_wrap(s), params) if full_output else _wrap(s)


def _grid(points):
    p = _as_float_array(points, "points")
    if p.ndim != 3:
        raise InvalidInputError(f"points must be an array (rows, cols, dim), got shape {p.shape}")
    return p


def interpolate_surface(points, ku=3, kv=3, parameterization="chord_length", *, u=None, v=None):
    """The B-spline surface of degrees (ku, kv) through a grid of points (rows, cols, dim):
    S(u_k, v_l) = points[k, l] at the averaged parameters of `parameterization` ('uniform',
    'chord_length', 'centripetal') or at the given u (rows) and v (cols)."""
    ua = None if u is None else _as_float_array(u, "u").reshape(-1)
    va = None if v is None else _as_float_array(v, "v").reshape(-1)
    return _wrap(_core.interpolate_surface(_grid(points), _order(ku, "ku"), _order(kv, "kv"),
                                           str(parameterization), ua, va))


def fit_surface(points, count_u, count_v, ku=3, kv=3, parameterization="chord_length", *,
                weights_u=None, weights_v=None):
    """The least-squares B-spline surface with count_u x count_v control points of a grid of
    points (rows, cols, dim), with optional row and column weights."""
    wu = None if weights_u is None else _as_float_array(weights_u, "weights_u").reshape(-1)
    wv = None if weights_v is None else _as_float_array(weights_v, "weights_v").reshape(-1)
    return _wrap(_core.fit_surface(_grid(points), _order(count_u, "count_u"),
                                   _order(count_v, "count_v"), _order(ku, "ku"),
                                   _order(kv, "kv"), str(parameterization), wu, wv))


def surface_parameters(points, parameterization="chord_length"):
    """(u, v): the averaged parameters interpolate_surface and fit_surface use for a grid."""
    return _core.surface_parameters(_grid(points), str(parameterization))


plane, cylinder, cone, sphere, torus, ruled = (plane_surface, cylinder_surface, cone_surface,
                                               sphere_surface, torus_surface, ruled_surface)
