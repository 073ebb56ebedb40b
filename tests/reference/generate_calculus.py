#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Reference data for splinekit's calculus (integral, antiderivative, solve, roots), by SciPy.

Run with the system Python (it has SciPy 1.10): /usr/bin/python3 tests/reference/generate_calculus.py
Writes tests/reference/data/calculus_scipy.txt. Fixed seed: the output is reproducible.

B-spline cases: random 1-D B-splines of degree 0-5 on random knots with repeated interior
knots, sometimes clamped, some shifted by 1e6 and some scaled by 1e-8 .. 1e8.
  BSpline.integrate(a, b) at random a, b in the base interval (a > b too), splint(a, b) for
  clamped cases (FITPACK's), BSpline.antiderivative() at points (as F(x) - F(t_k): SciPy's
  constant differs from splinekit's F(lo) = 0 for unclamped knots), sproot for cubics.
PPoly cases: random piecewise polynomials of order 1-6 (no continuity), some shifted and
  scaled as above. PPoly.integrate(a, b), PPoly.solve(y) for a few levels y and PPoly.roots()
  (discontinuity=True, extrapolate=False). Cases where SciPy reports a flat piece (nan in
  its output) are skipped; flat pieces are tested in tests/unit/calculus_test.cpp.

Format (whitespace separated, numbers with repr = round-trip precision):
  bspline <id> <degree>
  knots <t_0> ... ;  coefs <c_0> ...
  integral <a> <b> <BSpline.integrate>    splint <a> <b> <value>
  quirk <a> <b> <SciPy's value> <quad's value>: SciPy 1.10 returns nan there (see
      bspline_case); the integral or antider line after it holds quad's value
  antider <x> <F(x) - F(t_k)>
  sproot <r_1> ... (cubic only; may be empty)
  ppoly <id> <order>
  breaks <x_0> ... ;  coefs <ascending powers, segment by segment (splinekit's layout)>
  integral <a> <b> <PPoly.integrate>
  solve <y> <r_1> ...  (PPoly.solve(y, discontinuity=True, extrapolate=False))
  end
"""

import os

import numpy as np
from scipy.integrate import quad
from scipy.interpolate import BSpline, PPoly, splint, sproot

SEED = 20261221
BSPLINE_CASES = 60
PPOLY_CASES = 60


def fmt(tag, values):
    return tag + "".join(" " + repr(float(v)) for v in values)


def transform(rng):
    """An affine map x -> shift + scale x: identity, far from the origin or badly scaled."""
    r = rng.uniform()
    if r < 0.2:
        return 1.0e6, 1.0
    if r < 0.4:
        return 0.0, float(10.0 ** rng.uniform(-8, 8))
    return 0.0, 1.0


def random_knots(rng, k, n, clamped, simple=False):
    m = n + k + 1
    while True:
        t = []
        x = float(rng.uniform(-2.0, 2.0))
        if clamped:
            t += [x] * (k + 1)
        tail = k + 1 if clamped else 0
        while len(t) < m - tail:
            x += float(rng.uniform(0.05, 1.0))
            mult = int(rng.integers(1, k + 2)) if rng.uniform() < 0.3 and not simple else 1
            t += [x] * min(mult, m - tail - len(t))
        if clamped:
            x += float(rng.uniform(0.05, 1.0))
            t += [x] * (k + 1)
        t = np.array(t)
        if t[k] < t[n]:
            return t


def by_quad(spl, t, a, b):
    """An independent value of the integral: adaptive quadrature split at the knots."""
    lo, hi = min(a, b), max(a, b)
    cuts = [lo] + [x for x in sorted(set(t)) if lo < x < hi] + [hi]
    total = sum(quad(lambda u: float(spl(u)), x0, x1, epsabs=0, epsrel=1e-13, limit=200)[0]
                for x0, x1 in zip(cuts[:-1], cuts[1:]) if x0 < x1)
    return total if a <= b else -total


def bspline_case(rng, case, out):
    k = int(rng.integers(0, 6))
    n = k + 1 + int(rng.integers(0, 8))
    clamped = bool(rng.uniform() < 0.5)
    if case % 4 == 0:  # a clamped cubic with enough coefficients for sproot
        k, n, clamped = 3, 8 + int(rng.integers(0, 12)), True
    shift, scale = transform(rng)
    t = shift + scale * random_knots(rng, k, n, clamped, simple=case % 4 == 0)
    if np.any(np.diff(t) < 0):
        return False
    c = rng.uniform(-5.0, 5.0, size=n)
    if k == 3 and rng.uniform() < 0.5:
        c -= np.mean(c)  # more sign changes for sproot
    lo, hi = t[k], t[n]
    if not lo < hi:
        return False
    spl = BSpline(t, c, k, extrapolate=False)
    out.append(f"bspline {case} {k}")
    out.append(fmt("knots", t))
    out.append(fmt("coefs", c))
    pairs = [(lo, hi), (hi, lo)] + [tuple(rng.uniform(lo, hi, size=2)) for _ in range(6)]
    knots_inside = [x for x in sorted(set(t)) if lo <= x <= hi]
    pairs.append((knots_inside[0], knots_inside[-1]))
    if len(knots_inside) > 2:
        pairs.append((knots_inside[1], hi))
    scale = float(np.sum(np.abs(c) * (t[k + 1 :] - t[: -k - 1])) / (k + 1))

    def checked(a, b, value):
        # Every value is checked against adaptive quadrature split at the knots (itself good
        # to ~1e-13 of the scale, but only ~1e-10 at 1e6 offsets, where its nodes round to
        # ulps of 1e6). SciPy 1.10's BSpline.integrate returns nan for some splines with
        # knots of multiplicity k or k + 1 at the ends of [a, b]; those are written as `quirk`
        # lines (SciPy's value, quad's), and the reference line after them holds quad's value.
        ref = by_quad(spl, t, a, b)
        if np.isfinite(value) and abs(value - ref) <= 1e-8 * scale:
            return "", value
        return fmt("quirk", [a, b, value, ref]), ref

    for a, b in pairs:
        q, v = checked(a, b, spl.integrate(a, b))
        if q:
            out.append(q)
        out.append(fmt("integral", [a, b, v]))
        if clamped:
            out.append(fmt("splint", [a, b, splint(a, b, (t, c, k))]))
    F = spl.antiderivative()
    for x in list(rng.uniform(lo, hi, size=8)) + knots_inside:
        q, v = checked(lo, x, F(x) - F(lo))
        if q:
            out.append(q)
        out.append(fmt("antider", [x, v]))
    if case % 4 == 0:
        r = sproot((t, c, k), mest=64)
        out.append(fmt("sproot", r))
    out.append("end")
    return True


def ppoly_case(rng, case, out):
    order = int(rng.integers(1, 7))
    m = int(rng.integers(1, 9))
    shift, scale = transform(rng)
    x = np.cumsum(np.r_[rng.uniform(-2, 2), rng.uniform(0.1, 1.0, size=m)])
    x = shift + scale * x
    if np.any(np.diff(x) <= 0):
        return False
    # Coefficients in the local variable, scaled so that values on a piece are O(1).
    h = np.diff(x)
    asc = rng.uniform(-2.0, 2.0, size=(order, m)) / (h[None, :] ** np.arange(order)[:, None])
    pp = PPoly(asc[::-1].copy(), x, extrapolate=False)
    lines = [f"ppoly {case} {order}", fmt("breaks", x), fmt("coefs", asc.T.ravel())]
    lo, hi = x[0], x[-1]
    pairs = [(lo, hi), (hi, lo)] + [tuple(rng.uniform(lo, hi, size=2)) for _ in range(6)]
    for a, b in pairs:
        lines.append(fmt("integral", [a, b, pp.integrate(a, b, extrapolate=False)]))
    for y in [0.0] + list(rng.uniform(-1.5, 1.5, size=3)):
        r = pp.solve(y, discontinuity=True, extrapolate=False)
        if np.any(np.isnan(r)):
            return False
        lines.append(fmt("solve", [y] + list(r)))
    lines.append("end")
    out.extend(lines)
    return True


def main():
    rng = np.random.default_rng(SEED)
    out = []
    case = 0
    while case < BSPLINE_CASES:
        if bspline_case(rng, case, out):
            case += 1
    case = 0
    while case < PPOLY_CASES:
        if ppoly_case(rng, case, out):
            case += 1
    here = os.path.dirname(os.path.abspath(__file__))
    path = os.path.join(here, "data", "calculus_scipy.txt")
    with open(path, "w") as f:
        f.write("# Made by tests/reference/generate_calculus.py (SciPy 1.10); do not edit.\n")
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
