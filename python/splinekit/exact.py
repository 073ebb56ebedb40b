# SPDX-License-Identifier: MIT
"""Exact arithmetic: splinekit's constructors on exact rationals, fractions.Fraction in and
out (ints, Fractions, exact decimal strings such as "0.1", and floats, by their exact binary
value). The scope text's exercises, reproduced exactly:

>>> from fractions import Fraction as F
>>> from splinekit import exact
>>> exact.basis_polynomial([0, 1, 2, 3, 4], 1, 0)   # B_{0,2}: u on [0, 1), 2 - u on [1, 2)
[(Fraction(0, 1), Fraction(1, 1), [Fraction(0, 1), Fraction(1, 1)]), (Fraction(1, 1), Fraction(2, 1), [Fraction(2, 1), Fraction(-1, 1)])]
>>> q = exact.segment_from_conditions([(0, 0, [0, 0]), (0, 1, [1, -1]), (1, 0, [1, 0])])
>>> q.coefficients(0)        # Q(u) = (u, u^2 - u): per power, ascending, per coordinate
[[Fraction(0, 1), Fraction(0, 1)], [Fraction(1, 1), Fraction(-1, 1)], [Fraction(0, 1), Fraction(1, 1)]]
>>> s = exact.cardinal([[0, 0], [0, 2], [1, 3], [3, 4]], tension=3)
>>> [[str(v) for v in row] for row in s.coefficients(1)]   # d, c, b, a of the segment P1 -> P2
[['0', '2'], ['-1', '-3'], ['8', '11'], ['-6', '-7']]
>>> [str(v) for v in s(F(3, 2))]                          # Q(1/2) on that segment
['3/4', '19/8']
"""

from fractions import Fraction

from . import _core

__all__ = ["ExactPPoly", "basis_polynomial", "segment_from_conditions", "cubic_spline",
           "hermite", "cardinal", "catmull_rom", "kochanek_bartels"]

_x = _core.exact


def _text(v):
    if isinstance(v, bool):
        raise TypeError(f"{v!r} is not a number")
    if isinstance(v, str):
        v = Fraction(v)
    f = Fraction(v)  # floats: their exact binary value
    return f"{f.numerator}/{f.denominator}" if f.denominator != 1 else str(f.numerator)


def _flat(points):
    """(texts, dim) of a list of points (or of numbers: dim 1)."""
    pts = list(points)
    if pts and isinstance(pts[0], (list, tuple)):
        dim = len(pts[0])
        if any(len(p) != dim for p in pts):
            raise ValueError("every point needs the same number of coordinates")
        return [_text(c) for p in pts for c in p], dim
    return [_text(c) for c in pts], 1


class ExactPPoly:
    """An exact piecewise polynomial: breakpoints and per-segment coefficients in the local
    variable s = u - x_k, ascending powers; evaluation with Fractions (Horner)."""

    def __init__(self, breakpoints, coefficients, order, dim):
        self.x = [Fraction(b) for b in breakpoints]
        c = [Fraction(v) for v in coefficients]
        self.order, self.dim = order, dim
        self._c = [[c[(k * order + j) * dim:(k * order + j + 1) * dim] for j in range(order)]
                   for k in range(len(self.x) - 1)]

    def coefficients(self, k):
        """Segment k's coefficients: [power][coordinate], ascending powers of u - x_k."""
        return [list(row) for row in self._c[k]]

    def segment(self, u):
        u = Fraction(u)
        k = 0
        while k + 2 < len(self.x) and u >= self.x[k + 1]:
            k += 1
        return k

    def __call__(self, u, nu=0):
        """Exact value (list of dim Fractions) of the nu-th derivative at u (extrapolating)."""
        u = Fraction(_text(u))
        k = self.segment(u)
        s = u - self.x[k]
        out = []
        for c in range(self.dim):
            v = Fraction(0)
            for j in range(self.order - 1, nu - 1, -1):
                f = 1
                for q in range(j, j - nu, -1):
                    f *= q
                v = v * s + f * self._c[k][j][c]
            out.append(v)
        return out

    def to_ppoly(self):
        """The floating-point PPoly (each coefficient rounded to the nearest double)."""
        import numpy as np

        from ._forms import PPoly

        c = np.array([[[float(v) for v in row] for row in seg] for seg in self._c])
        return PPoly(np.moveaxis(c, 1, 0)[::-1].reshape(self.order, len(self._c),
                                                         *([self.dim] if self.dim > 1 else [])),
                     [float(b) for b in self.x])

    def __repr__(self):
        return f"ExactPPoly(segments={len(self._c)}, order={self.order}, dim={self.dim})"


def _pp(t):
    return ExactPPoly(*t)


def basis_polynomial(knots, degree, index):
    """B_{index, degree} on the knots, exactly: [(lo, hi, [c0, c1, ...])] with
    B(u) = c0 + c1 u + ... on [lo, hi] (global u, one piece per non-empty interval)."""
    pieces = _x.basis_polynomial([_text(k) for k in knots], int(degree), int(index))
    return [(Fraction(lo), Fraction(hi), [Fraction(c) for c in cs]) for lo, hi, cs in pieces]


def segment_from_conditions(conditions):
    """The polynomial segment on [0, 1] meeting every (at, derivative, value) condition."""
    return _pp(_x.segment_from_conditions(
        [(int(at), int(d), _flat(v if isinstance(v, (list, tuple)) else [v])[0])
         for at, d, v in conditions]))


_KINDS = {"not-a-knot": 0, "natural": 1, "clamped": 2, "periodic": 4}


def _end(bc):
    if isinstance(bc, str):
        return _KINDS[bc], []
    order, value = bc
    vals = value if isinstance(value, (list, tuple)) else [value]
    return (2 if order == 1 else 3), [_text(v) for v in vals]


def cubic_spline(x, y, bc_type="not-a-knot"):
    """The cubic spline through (x, y) exactly (bc_type as CubicSpline's)."""
    yt, dim = _flat(y)
    left, right = (bc_type, bc_type) if isinstance(bc_type, str) else bc_type
    (lk, lv), (rk, rv) = _end(left), _end(right)
    return _pp(_x.cubic_spline([_text(v) for v in x], yt, dim, lk, lv, rk, rv))


def hermite(points, tangents):
    p, dim = _flat(points)
    d, _ = _flat(tangents)
    return _pp(_x.hermite(p, d, dim))


def cardinal(points, tension=0, closed=False):
    p, dim = _flat(points)
    return _pp(_x.cardinal(p, dim, _text(tension), bool(closed)))


def catmull_rom(points, alpha=0, closed=False):
    """Exact Catmull-Rom needs alpha = 0 (other alphas take square roots)."""
    p, dim = _flat(points)
    return _pp(_x.catmull_rom(p, dim, _text(alpha), bool(closed)))


def kochanek_bartels(points, tension=0, continuity=0, bias=0, closed=False):
    p, dim = _flat(points)

    def per_key(v):
        return [_text(a) for a in (v if isinstance(v, (list, tuple)) else [v])]

    return _pp(_x.kochanek_bartels(p, dim, per_key(tension), per_key(continuity),
                                   per_key(bias), bool(closed)))
