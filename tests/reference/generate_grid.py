#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Reference data for gridded-data interpolation (run with /usr/bin/python3; fixed seeds):

- rbs: SciPy 1.10's RectBivariateSpline(x, y, z, kx, ky, s=0) for (kx, ky) with kx, ky in
  {1, 2, 3, 5} (FITPACK's s = 0 knots are make_interp_spline's for those degrees; for even
  k >= 4 FITPACK shifts the midpoint knots by one datum, a different spline, not compared):
  its knots, its coefficients, values (ev) at random points and the partial derivatives
  (dx, dy) in {(1, 0), (0, 1), (1, 1), (2, 1)} there, and the values on a grid (__call__);
- rgi: RegularGridInterpolator((x, y[, w]), values, method='cubic') in 2-D and 3-D. SciPy 1.10
  computes it by make_interp_spline(k=3) along each axis in turn at every point (its
  _evaluate_spline): the tensor-product not-a-knot cubic, the function splinekit builds
  once, so the values agree to rounding;
- nd: a 3-D tensor interpolant built here by make_interp_spline along axis 0, 1, 2 of the
  coefficient array in turn (per axis degree and bc_type: not-a-knot, 'natural', clamped
  ((1, a), (1, b)) with constant slopes, 'periodic'), evaluated by successive 1-D BSpline
  evaluations (value and one mixed derivative), independent of splinekit's contraction.

Places: near the origin, far from it (1e6 offsets) and badly scaled axes (spacing 1e-6 on
one axis and 1e6 on the other). One file tests/reference/data/grid_scipy.txt of lines
"<key> <values...>"; each case starts with "case <index>", then "kind" (0 rbs, 1 rgi, 2 nd),
"degree" (per axis), "bc" (per axis: 0 not-a-knot, 1 natural, 2 clamped, 3 periodic),
"slopes" (start, end per axis), "axis0", "axis1"[, "axis2"], "values" (C order), for rbs
"knots0", "knots1", "coef", then "points" (ndim values each), "d0" (values there), for rbs
"dx10", "dx01", "dx11", "dx21" and "gx", "gy", "grid"; for nd "d111" (d^3/dx dy dz).
"""
import os

import numpy as np
import scipy
from scipy.interpolate import (BSpline, RectBivariateSpline, RegularGridInterpolator,
                               make_interp_spline)

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
# (offset, scale) per axis
PLACES = [((0.0, 1.0), (0.0, 1.0)), ((1e6, 1.0), (-1e6, 1.0)), ((0.0, 1e-6), (0.0, 1e6)),
          ((1e6, 1e-3), (0.0, 1e6))]


def axis(rng, n, place):
    off, scale = place
    return off + scale * np.cumsum(rng.uniform(0.3, 1.5, n))


def points_in(rng, axes, count):
    return np.column_stack([rng.uniform(a[0], a[-1], count) for a in axes] )


def rbs_case(rng, kx, ky, place):
    x, y = axis(rng, 9, place[0]), axis(rng, 8, place[1])
    z = np.sin(np.linspace(0, 3, 9))[:, None] * np.cos(np.linspace(0, 2, 8))[None, :]
    z = z + 0.3 * rng.normal(size=z.shape)
    r = RectBivariateSpline(x, y, z, kx=kx, ky=ky, s=0)
    tx, ty = r.get_knots()
    p = points_in(rng, (x, y), 20)
    p[0] = (x[0], y[0])
    p[1] = (x[-1], y[-1])
    p[2] = (x[3], y[4])
    out = [("kind", [0]), ("degree", [kx, ky]), ("bc", [0, 0]), ("slopes", [0, 0, 0, 0]),
           ("axis0", x), ("axis1", y), ("values", z), ("knots0", tx), ("knots1", ty),
           ("coef", r.get_coeffs()), ("points", p), ("d0", r.ev(p[:, 0], p[:, 1]))]
    for dx, dy in ((1, 0), (0, 1), (1, 1), (2, 1)):
        if dx < kx and dy < ky:  # FITPACK (pardeu) takes orders below the degree
            out.append(("dx%d%d" % (dx, dy), r.ev(p[:, 0], p[:, 1], dx=dx, dy=dy)))
    gx = np.sort(rng.uniform(x[0], x[-1], 6))
    gy = np.sort(rng.uniform(y[0], y[-1], 5))
    out += [("gx", gx), ("gy", gy), ("grid", r(gx, gy, grid=True))]
    return out


def rgi_case(rng, nd, place):
    axes = [axis(rng, n, place[i % 2]) for i, n in enumerate((7, 6, 5)[:nd])]
    values = rng.normal(size=tuple(len(a) for a in axes))
    f = RegularGridInterpolator(tuple(axes), values, method="cubic")
    p = points_in(rng, axes, 20)
    out = [("kind", [1]), ("degree", [3] * nd), ("bc", [0] * nd), ("slopes", [0] * (2 * nd))]
    out += [("axis%d" % i, a) for i, a in enumerate(axes)]
    return out + [("values", values), ("points", p), ("d0", f(p))]


def nd_interpolant(axes, values, degrees, bcs, slopes):
    c = values
    knots = []
    for a, (x, k, bc) in enumerate(zip(axes, degrees, bcs)):
        if bc == 1:
            bct = "natural"
        elif bc == 2:
            extra = c.shape[:a] + c.shape[a + 1:]
            bct = ([(1, np.full(extra, slopes[2 * a]))], [(1, np.full(extra, slopes[2 * a + 1]))])
        elif bc == 3:
            bct = "periodic"
        else:
            bct = None
        s = make_interp_spline(x, c, k=k, bc_type=bct, axis=a)
        knots.append(s.t)
        c = s.c
        c = np.moveaxis(c, 0, a)  # BSpline keeps the interpolation axis first
    return knots, c


def nd_eval(knots, c, degrees, periods, p, nu):
    out = []
    for q in p:
        cur = c
        for a in range(len(knots)):
            s = BSpline(knots[a], cur, degrees[a], extrapolate="periodic" if periods[a] else True)
            cur = s(q[a], nu=nu[a])
        out.append(float(cur))
    return np.array(out)


def nd_case(rng, degrees, bcs, place):
    axes = [axis(rng, n, place[i % 2]) for i, n in enumerate((8, 7, 9))]
    values = rng.normal(size=tuple(len(a) for a in axes))
    for a, bc in enumerate(bcs):
        if bc == 3:  # periodic: the last grid line repeats the first
            idx = [slice(None)] * 3
            idx0 = list(idx)
            idx[a], idx0[a] = -1, 0
            values[tuple(idx)] = values[tuple(idx0)]
    slopes = rng.normal(size=6)
    knots, c = nd_interpolant(axes, values, degrees, bcs, slopes)
    p = points_in(rng, axes, 20)
    periods = [bc == 3 for bc in bcs]
    out = [("kind", [2]), ("degree", degrees), ("bc", bcs), ("slopes", slopes)]
    out += [("axis%d" % i, a) for i, a in enumerate(axes)]
    return out + [("values", values), ("points", p),
                  ("d0", nd_eval(knots, c, degrees, periods, p, (0, 0, 0))),
                  ("d111", nd_eval(knots, c, degrees, periods, p, (1, 1, 1)))]


def main():
    assert scipy.__version__.startswith("1.10"), scipy.__version__
    rng = np.random.default_rng(20261222)
    cases = []
    for place in PLACES:
        for kx, ky in ((1, 1), (2, 2), (3, 3), (5, 3), (3, 1), (2, 5)):
            cases.append(rbs_case(rng, kx, ky, place))
        cases.append(rgi_case(rng, 2, place))
        cases.append(rgi_case(rng, 3, place))
        for degrees, bcs in (((3, 3, 3), (0, 0, 0)), ((3, 1, 5), (1, 0, 0)),
                             ((3, 3, 2), (2, 3, 0)), ((5, 3, 3), (0, 1, 3))):
            cases.append(nd_case(rng, degrees, bcs, place))
    with open(os.path.join(HERE, "grid_scipy.txt"), "w") as f:
        f.write("# generated by tests/reference/generate_grid.py (SciPy %s)\n" % scipy.__version__)
        for i, fields in enumerate(cases):
            f.write("case %d\n" % i)
            for key, vals in fields:
                f.write(key + " " + " ".join(repr(float(v)) for v in np.ravel(vals)) + "\n")


if __name__ == "__main__":
    main()
