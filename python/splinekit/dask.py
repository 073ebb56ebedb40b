# SPDX-License-Identifier: MIT
"""Splines over Dask arrays: one spline per trajectory fitted on the workers, and one spline
evaluated over a chunked array. Splines pickle compactly (their knots and coefficients), so
they travel to the workers with the tasks; the results are the single-process ones bit for
bit (the same code runs on each block).

>>> import numpy as np, dask.array as da, splinekit, splinekit.dask
>>> s = splinekit.CubicSpline(np.arange(5.0), np.arange(5.0) ** 2)
>>> u = da.linspace(0, 4, 9, chunks=3)
>>> np.allclose(splinekit.dask.evaluate(s, u).compute(), s(np.linspace(0, 4, 9)))
True
"""

import numpy as np

__all__ = ["evaluate", "fit_trajectories", "coefficients_to_splines"]


def evaluate(spline, x, nu=0, extrapolate=None):
    """spline(x) over a dask array x, block by block (values of shape x.shape + trailing)."""
    trailing = spline._trailing
    new_axis = list(range(x.ndim, x.ndim + len(trailing))) or None

    def block(b):
        return spline(b, nu, extrapolate) if spline.axis == 0 else np.moveaxis(
            spline(b, nu, extrapolate), spline.axis, x.ndim)

    return x.map_blocks(block, dtype=np.float64, new_axis=new_axis,
                        chunks=x.chunks + tuple((n,) for n in trailing))


def _fit_block(y, x, k, bc_type):
    from ._interp import make_interp_spline

    out = np.empty_like(y, dtype=np.float64)
    for i in range(y.shape[0]):  # one spline per trajectory (a row)
        out[i] = make_interp_spline(x, y[i], k=k, bc_type=bc_type).c
    return out


def fit_trajectories(x, y, k=3, bc_type=None):
    """make_interp_spline(x, y[i], k) for every row i of the dask array y (trajectories,
    samples), chunked by rows; returns the dask array of the splines' coefficients (same shape
    as y). All splines share the knots `make_interp_spline(x, y[0], k).t`."""
    if y.chunks[1] != (y.shape[1],):
        y = y.rechunk({1: -1})
    return y.map_blocks(_fit_block, np.asarray(x, dtype=float), k, bc_type, dtype=np.float64)


def coefficients_to_splines(x, coefficients, k=3, bc_type=None):
    """The BSpline objects of fit_trajectories' (computed) coefficients."""
    from ._forms import BSpline
    from ._interp import make_interp_spline

    c = np.asarray(coefficients)
    t = make_interp_spline(x, c[0], k=k, bc_type=bc_type).t
    return [BSpline(t, row, k) for row in c]
