# SPDX-License-Identifier: MIT
"""Cubic smoothing splines: make_smoothing_spline (SciPy's signature and result) and
smoothing_curve (a parametric curve, one lambda for every coordinate)."""

import numpy as np

from . import _core
from ._forms import BSpline, _as_float_array
from ._interp import _prepare

__all__ = ["make_smoothing_spline", "smoothing_curve"]


def _result(core, lam, gcv, dof, residual, trailing, full_output):
    b = BSpline.__new__(BSpline)
    b._init_core(core, True, trailing, 0)
    if not full_output:
        return b
    return b, {"lam": lam, "gcv": gcv, "dof": dof, "residual": residual}


def _weights(w):
    return None if w is None else _as_float_array(w, "w").reshape(-1)


def make_smoothing_spline(x, y, w=None, lam=None, *, gcv_search="scipy", full_output=False):
    """The cubic smoothing spline minimising sum_i w_i |y_i - f(x_i)|^2 + lam * int f''^2, as
    scipy.interpolate.make_smoothing_spline (SciPy 1.10): lam=None chooses lam by SciPy's GCV
    (its bounded search on (0, n); gcv_search="log" for a scale-free search). Returns a
    BSpline on SciPy's knots; with full_output=True, (BSpline, {"lam", "gcv", "dof",
    "residual"}). y may have trailing dimensions (one lam for all of them)."""
    x, y2, trailing, _ = _prepare(x, y, 0)
    if lam is not None:
        lam = float(lam)
    core, lam_used, gcv, dof, residual = _core.smoothing_spline(x, y2, _weights(w), lam,
                                                                gcv_search)
    return _result(core, lam_used, gcv, dof, residual, trailing, full_output)


def smoothing_curve(points, lam=None, w=None, *, parameterization="chord", gcv_search="scipy",
                    full_output=False):
    """A smoothing curve through points of shape (n, d): parameters in [0, 1] by
    parameterization ("uniform", "chord", "centripetal"), one lam for all coordinates (GCV on
    their summed residuals when lam is None). Returns a BSpline with d-dimensional values."""
    p = _as_float_array(points, "points")
    if p.ndim != 2:
        raise ValueError("`points` must be 2-dimensional, of shape (n, d).")
    if lam is not None:
        lam = float(lam)
    core, lam_used, gcv, dof, residual = _core.smoothing_curve(
        np.ascontiguousarray(p), _weights(w), lam, parameterization, gcv_search)
    return _result(core, lam_used, gcv, dof, residual, (p.shape[1],), full_output)
