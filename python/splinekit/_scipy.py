# SPDX-License-Identifier: MIT
"""Exact conversions to and from scipy.interpolate's objects (the same numbers both ways)."""

import numpy as np

from ._forms import NURBS, BSpline, PPoly, _rebuild_bspline, _rebuild_ppoly

__all__ = ["from_scipy", "to_scipy"]


def _classes():
    from . import _interp

    return {"CubicSpline": _interp.CubicSpline, "PchipInterpolator": _interp.PchipInterpolator,
            "Akima1DInterpolator": _interp.Akima1DInterpolator, "PPoly": PPoly}


def from_scipy(obj):
    """The splinekit object for a scipy.interpolate BSpline, PPoly, CubicSpline,
    PchipInterpolator or Akima1DInterpolator (same knots/breakpoints and coefficients)."""
    import scipy.interpolate as si

    if isinstance(obj, si.BSpline):
        return _rebuild_bspline(obj.t, obj.c, obj.k, obj.extrapolate, obj.axis)
    if isinstance(obj, si.PPoly):
        cls = PPoly
        for klass in type(obj).__mro__:
            if klass.__name__ in _classes():
                cls = _classes()[klass.__name__]
                break
        return _rebuild_ppoly(cls, obj.c, obj.x, obj.extrapolate, obj.axis)
    from ._rotation import _from_scipy_rotation  # Rotation -> (w, x, y, z), Slerp -> slerp

    rot = _from_scipy_rotation(obj)
    if rot is not None:
        return rot
    raise TypeError(f"from_scipy: cannot convert {type(obj).__name__} (expected BSpline, PPoly, "
                    "CubicSpline, PchipInterpolator or Akima1DInterpolator)")


def to_scipy(obj):
    """The scipy.interpolate object of a splinekit BSpline or PPoly (or subclass)."""
    import scipy.interpolate as si

    if isinstance(obj, NURBS):
        raise TypeError("scipy.interpolate has no NURBS curve")
    if isinstance(obj, BSpline):
        return si.BSpline.construct_fast(np.array(obj.t), np.array(obj.c), obj.k,
                                         extrapolate=obj.extrapolate, axis=obj.axis)
    if isinstance(obj, PPoly):
        klass = getattr(si, type(obj).__name__, si.PPoly)
        if not (isinstance(klass, type) and issubclass(klass, si.PPoly)):
            klass = si.PPoly
        return klass.construct_fast(np.array(obj.c), np.array(obj.x), obj.extrapolate, obj.axis)
    raise TypeError(f"to_scipy: cannot convert {type(obj).__name__}")
