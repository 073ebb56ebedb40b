# SPDX-License-Identifier: MIT
"""Calculus on every curve, in SciPy's spelling: integrate, antiderivative, roots, solve, plus
extrema (splinekit's calculus.hpp: exact quadrature of the pieces, a Bernstein root finder).

The methods are attached to Curve (so PPoly, BSpline and NURBS have them); see docs/calculus.md.
"""

import math

import numpy as np

from . import _core

_CODE = {"raise": 0, "clamp": 1}


def _policy(curve, extrapolate):
    """(code, nan_outside, periodic) for an extrapolate argument as SciPy's."""
    if extrapolate is None:
        extrapolate = curve.extrapolate
    if isinstance(extrapolate, str):
        if extrapolate == "periodic":
            return 0, False, True
        if extrapolate in _CODE:
            return _CODE[extrapolate], False, False
        raise ValueError(f"extrapolate = {extrapolate!r}: expected True, False, 'periodic', "
                         "'raise' or 'clamp'")
    return (2, False, False) if extrapolate else (0, True, False)


def _integral(curve, a, b, code, tolerance):
    v, err, _ = _core.integrate(curve._core, float(a), float(b), code, tolerance)
    return v, err


def integrate(curve, a, b, extrapolate=None, *, full_output=False, tolerance=None):
    """The definite integral from a to b, of shape curve's value shape (as SciPy's
    PPoly.integrate / BSpline.integrate). a > b gives the negative. extrapolate: None (the
    object's setting), True (continue the end pieces), False (NaN when a or b is outside the
    domain), 'periodic', 'raise', 'clamp'. NURBS: adaptive Gauss-Kronrod to `tolerance`;
    full_output=True returns (value, error_estimate) (error 0 for polynomial forms)."""
    code, nan_outside, periodic = _policy(curve, extrapolate)
    tol = -1.0 if tolerance is None else float(tolerance)
    a, b = float(a), float(b)
    lo, hi = curve._core.domain
    err = 0.0
    if periodic:
        period = hi - lo
        full, err = _integral(curve, lo, hi, 0, tol)

        def cumulative(x):  # the integral from lo to x of the periodic extension
            k = math.floor((x - lo) / period)
            r = min(max(x - lo - k * period, 0.0), period)
            part, e = _integral(curve, lo, lo + r, 0, tol)
            return k * full + part, e

        fa, ea = cumulative(a)
        fb, eb = cumulative(b)
        value, err = fb - fa, err + ea + eb
    elif nan_outside and not (lo <= a <= hi and lo <= b <= hi):
        value = np.full(curve.dim, np.nan)
    else:
        value, err = _integral(curve, a, b, code, tol)
    value = np.asarray(value, dtype=np.float64).reshape(curve._trailing)
    return (value, err) if full_output else value


def antiderivative(curve, nu=1):
    """The nu-th antiderivative as a curve of the same kind (degree + nu), zero at the start
    of the domain. NURBS: InvalidInputError (a rational function's integral is not a NURBS)."""
    from ._forms import _order, _wrap

    nu = _order(nu)
    if nu < 0:
        raise ValueError(f"nu = {nu} must be >= 0 (use derivative)")
    return _wrap(_core.antiderivative(curve._core, nu), curve.extrapolate, curve._trailing,
                 curve.axis)


def _cauchy_reach(curve, y):
    """How far beyond the domain the end pieces can have roots of s = y (Cauchy's bound on
    the roots of the end polynomials, in the local variable), for extrapolate=True."""
    if curve._core.kind == "nurbs":
        return 0.0, 0.0
    pp = curve if curve._core.kind == "ppoly" else curve.to_ppoly()
    c = np.asarray(pp.c, dtype=np.float64).reshape(pp.c.shape[0], pp.c.shape[1], -1)

    def reach(poly):  # poly: descending powers
        poly = np.array(poly, dtype=np.float64)
        poly[-1] -= y
        nz = np.flatnonzero(poly)
        if nz.size == 0 or nz[0] == poly.size - 1:
            return 0.0
        lead = poly[nz[0]]
        return 1.0 + float(np.max(np.abs(poly[nz[0] + 1:] / lead)))

    first = max(reach(c[:, 0, j]) for j in range(c.shape[2]))
    last = max(reach(c[:, -1, j]) for j in range(c.shape[2]))
    # the last piece's variable starts at its own breakpoint
    h_last = float(pp.x[-1] - pp.x[-2])
    return first, max(0.0, last - h_last)


def solve(curve, y=0.0, discontinuity=True, extrapolate=None, *, component=None,
          full_output=False):
    """The parameters where the curve (coordinate `component` for dim > 1) equals y, as
    SciPy's PPoly.solve: increasing, a flat piece at level y given as [start, nan]. With
    full_output=True: (roots, intervals) with the flat pieces as an (m, 2) array instead.
    extrapolate=True also searches the end pieces continued (as SciPy), False/'raise' the
    domain only. A curve of dim > 1 without component gives an object array, one result per
    coordinate (as SciPy does for multi-column PPoly)."""
    if curve.dim > 1 and component is None:
        out = np.empty(curve._trailing, dtype=object)
        for j in range(curve.dim):
            out.flat[j] = solve(curve, y, discontinuity, extrapolate, component=j,
                                full_output=full_output)
        return out
    code, _, periodic = _policy(curve, extrapolate)
    lo, hi = curve._core.domain
    a, b = lo, hi
    if code == 2 and not periodic:
        left, right = _cauchy_reach(curve, float(y))
        a, b = lo - left, hi + right
    else:
        code = 0
    roots, intervals = _core.solve(curve._core, float(y), a, b, component, code,
                                   bool(discontinuity))
    if full_output:
        return roots, intervals
    if intervals.shape[0] == 0:
        return roots
    marks = np.r_[roots, intervals[:, 0]]
    order = np.argsort(marks, kind="stable")
    out = []
    for i in order:
        out.append(marks[i])
        if i >= roots.size:
            out.append(np.nan)
    return np.array(out)


def roots(curve, discontinuity=True, extrapolate=None, *, component=None, full_output=False):
    """solve(0): the zeros of the curve, as SciPy's PPoly.roots."""
    return solve(curve, 0.0, discontinuity, extrapolate, component=component,
                 full_output=full_output)


def extrema(curve, a=None, b=None, *, component=None, ends=False):
    """(minima, maxima): parameters of the local extrema on [a, b] (default: the domain);
    interior only unless ends=True."""
    lo, hi = curve._core.domain
    a = lo if a is None else float(a)
    b = hi if b is None else float(b)
    return _core.extrema(curve._core, a, b, component, 0, bool(ends))
