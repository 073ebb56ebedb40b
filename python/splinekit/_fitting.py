# SPDX-License-Identifier: MIT
"""Fitting with automatic knots over splinekit's fit_auto.hpp: splrep and splprep with SciPy's
names, arguments and return values (FITPACK's knot placement and smoothing iteration, written
anew in C++), the tolerance fit (every point within a distance) and global knot removal."""
import math

import numpy as np

from . import _core
from ._core import InvalidInputError
from ._forms import BSpline

_MESSAGES = {
    0: "The spline has a residual sum of squares fp such that abs(fp-s)/s<=0.001",
    -1: "The spline is an interpolating spline (fp=0)",
    -2: "The spline is weighted least-squares polynomial of degree k.",
    1: "The required storage space exceeds the available storage space: the knot budget "
       "ran out before fp <= s",
    2: "A theoretically impossible result when finding a smoothing spline with fp = s",
    3: "The maximal number of iterations (20) allowed for finding smoothing spline with fp=s "
       "has been reached",
}


def _unsupported(**given):
    for name, value in given.items():
        if value:
            raise InvalidInputError(f"{name} = {value!r} is not supported by splinekit's "
                                    "smoothing fit (only task=0, no given knots, per=0)")


def _floats(a, name):
    a = np.asarray(a, dtype=float)
    if not np.all(np.isfinite(a)):
        raise InvalidInputError(f"{name} has a value that is not finite")
    return np.ascontiguousarray(a)


def splrep(x, y, w=None, xb=None, xe=None, k=3, task=0, s=None, t=None, full_output=0, per=0,
           quiet=1):
    """The smoothing B-spline of degree k as scipy.interpolate.splrep: knots added until
    sum((w (y - s(x)))**2) <= s, then smoothed so that it equals s (Dierckx's curfit).
    Returns (t, c, k) with c padded by k + 1 zeros as SciPy's; with full_output also
    fp, ier and a message. s defaults to 0 without weights, m - sqrt(2 m) with them."""
    _unsupported(task=task, t=t is not None, per=per)
    x = _floats(x, "x").reshape(-1)
    y = _floats(y, "y").reshape(-1)
    m = x.size
    if xb is not None and xb != x[0] or xe is not None and xe != x[-1]:
        raise InvalidInputError("xb and xe other than x[0] and x[-1] are not supported")
    if s is None:
        s = 0.0 if w is None else m - math.sqrt(2 * m)
    wv = None if w is None else _floats(w, "w").reshape(-1)
    tt, c, fp, ier, _ = _core.smoothing_fit(x, y.reshape(m, 1), wv, int(k), float(s), 0)
    cc = np.zeros(tt.size)
    cc[: c.shape[0]] = c[:, 0]
    tck = (tt, cc, int(k))
    if full_output:
        return tck, fp, ier, _MESSAGES[ier]
    return tck


def splprep(x, w=None, u=None, ub=None, ue=None, k=3, task=0, s=None, t=None, full_output=0,
            nest=None, per=0, quiet=1):
    """The smoothing parametric curve of degree k as scipy.interpolate.splprep: x is a list of
    the coordinate arrays; u defaults to normalized chord length in [0, 1] as FITPACK's parcur.
    Returns ([t, [c_1, ..., c_dim], k], u); with full_output also fp, ier and a message.
    s defaults to m - sqrt(2 m)."""
    _unsupported(task=task, t=t is not None, per=per)
    pts = _floats(x, "x")
    if pts.ndim != 2:
        raise InvalidInputError("x must be a list of coordinate arrays of equal length")
    dim, m = pts.shape
    flat = np.ascontiguousarray(pts.T)
    if u is None:
        u = _core.curve_parameters(flat, "chord")
    else:
        u = _floats(u, "u").reshape(-1)
        if ub is not None and ub != u[0] or ue is not None and ue != u[-1]:
            raise InvalidInputError("ub and ue other than u[0] and u[-1] are not supported")
    if s is None:
        s = m - math.sqrt(2 * m)
    wv = None if w is None else _floats(w, "w").reshape(-1)
    max_knots = 0 if nest is None else int(nest)
    tt, c, fp, ier, _ = _core.smoothing_fit(u, flat, wv, int(k), float(s), max_knots)
    tcku = [tt, [np.array(c[:, i]) for i in range(dim)], int(k)], u
    if full_output:
        return tcku, fp, ier, _MESSAGES[ier]
    return tcku


def fit_tolerance(x, y, tolerance, k=3, max_control_points=None):
    """The least-squares B-spline of degree k within `tolerance` of every (x_i, y_i) (y of
    shape (m,) or (m, d)), with as few control points as the search finds. Returns
    (BSpline, max_error). Raises NumericalError naming the error reached when
    max_control_points cannot reach the tolerance."""
    x = _floats(x, "x").reshape(-1)
    y = _floats(y, "y")
    y2 = y.reshape(x.size, -1)
    tt, c, err, _ = _core.tolerance_fit(x, y2, float(tolerance), int(k),
                                        int(max_control_points or 0), True)
    return BSpline(tt, c.reshape((c.shape[0],) + y.shape[1:]), int(k)), err


def fit_tolerance_curve(points, tolerance, k=3, parameterization="chord",
                        max_control_points=None):
    """The tolerance fit of a parametric curve through points (m, d): parameters by
    `parameterization` (uniform | chord | centripetal) in [0, 1]. Returns
    (BSpline, u, max_error)."""
    pts = _floats(points, "points")
    if pts.ndim != 2:
        raise InvalidInputError("points must be an (m, d) array")
    u = _core.curve_parameters(pts, parameterization)
    spl, err = fit_tolerance(u, pts, tolerance, k, max_control_points)
    return spl, u, err


def reduce(spline, tolerance):
    """Global knot removal: the B-spline with as many interior knots removed as keep it within
    `tolerance` of `spline` everywhere (Tiller's removal, bounded against the original).
    Returns (BSpline, max_error) where max_error bounds the distance moved."""
    t = np.asarray(spline.t, dtype=float)
    k = int(spline.k)
    n = t.size - k - 1
    c = np.asarray(spline.c, dtype=float)[:n]
    trailing = c.shape[1:]
    tt, cc, err, _ = _core.reduce_knots(np.ascontiguousarray(t), np.ascontiguousarray(
        c.reshape(n, -1)), k, float(tolerance))
    return BSpline(tt, cc.reshape((cc.shape[0],) + trailing), k), err
