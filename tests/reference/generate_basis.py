#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Reference data for splinekit::basis_values, made by SciPy.

Run with the system Python (it has SciPy 1.10): /usr/bin/python3 tests/reference/generate_basis.py
Writes tests/reference/data/basis_scipy.txt. Fixed seed: the output is reproducible.

Each case is a random knot vector of degree 0-6: non-uniform spacings over up to 8 decades,
repeated knots (multiplicity up to degree + 1), clamped or not, shifted far from zero (up to
1e9 with spacings of order 1, where a power form in the global u loses every digit). All
basis functions are evaluated at points of the base interval [t_k, t_n] (random points, every
knot, both ends, nextafter neighbours): values by BSpline.design_matrix, and values and
derivatives of every order 0..k by BSpline(t, I, k)(x, nu), the identity matrix as
coefficients. Points x == t_n where t_{n-1} == t_n are left out: SciPy evaluates them on the
empty interval n - 1 (and returns 0); splinekit's rule there, the curve's left-hand limit, is
tested separately.

Format (whitespace separated, numbers with repr = round-trip precision):
  case <id> <degree> <number of knots>
  knots <t_0> ... <t_m>
  at <u> <order> <n values>      (order -1: design_matrix; 0..k: BSpline(t, I, k)(u, order))
  end
"""

import os

import numpy as np
from scipy.interpolate import BSpline

SEED = 20261221
CASES = 40


def random_knots(rng, k, n):
    m = n + k + 1
    kind = rng.integers(0, 4)
    while True:
        t = []
        clamped = rng.random() < 0.4
        if clamped:
            t += [0.0] * (k + 1)
        x = 0.0
        tail = k + 1 if clamped else 0
        while len(t) < m - tail:
            if kind == 0:
                step = 1.0
            elif kind == 1:
                step = float(rng.uniform(0.05, 2.0))
            else:  # badly scaled spacings
                step = float(10.0 ** rng.uniform(-4, 4))
            x += step
            rep = int(rng.integers(1, k + 2)) if rng.random() < 0.25 else 1
            t += [x] * min(rep, m - tail - len(t))
        if clamped:
            x += float(rng.uniform(0.5, 2.0))
            t += [x] * (k + 1)
        shift = [0.0, float(rng.uniform(-3, 3)), 1e6, -1e6 + 0.25, 1e9][int(rng.integers(0, 5))]
        t = [v + shift for v in t]
        t = np.array(t)
        if np.all(np.diff(t) >= 0) and t[k] < t[n]:
            return t


def main():
    rng = np.random.default_rng(SEED)
    here = os.path.dirname(os.path.abspath(__file__))
    out = ["# Made by tests/reference/generate_basis.py (SciPy design_matrix, BSpline); do not edit."]
    for case in range(CASES):
        k = int(rng.integers(0, 7))
        n = k + 1 + int(rng.integers(0, 9))
        t = random_knots(rng, k, n)
        lo, hi = t[k], t[n]
        xs = list(rng.uniform(lo, hi, 8))
        for v in t[k : n + 1]:
            xs += [v, np.nextafter(v, -np.inf), np.nextafter(v, np.inf)]
        xs = sorted({float(x) for x in xs if lo <= x <= hi})
        xs = [x for x in xs if not (x == hi and t[n - 1] == t[n])]
        out.append(f"case {case} {k} {len(t)}")
        out.append("knots " + " ".join(repr(float(v)) for v in t))
        design = BSpline.design_matrix(np.array(xs), t, k).toarray()
        identity = BSpline(t, np.eye(n), k, extrapolate=False)
        for i, x in enumerate(xs):
            out.append(f"at {x!r} -1 " + " ".join(repr(float(v)) for v in design[i]))
            for nu in range(k + 1):
                row = identity(np.array([x]), nu)[0]
                out.append(f"at {x!r} {nu} " + " ".join(repr(float(v)) for v in row))
        out.append("end")
    with open(os.path.join(here, "data", "basis_scipy.txt"), "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
