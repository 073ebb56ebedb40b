# SPDX-License-Identifier: MIT
"""Exact arithmetic from Python: the scope text's exercises (examples/exercises.cpp,
tests/unit/exercises_test.cpp) reproduced digit for digit, Fraction in and out."""

from fractions import Fraction as F

import pytest

import splinekit as sk
from splinekit import exact


def test_basis_exercises():
    assert exact.basis_polynomial([0, 1, 2, 3, 4], 1, 0) == [(0, 1, [0, 1]), (1, 2, [2, -1])]
    assert exact.basis_polynomial([0, 0, 1, 2, 3], 1, 0) == [(0, 1, [1, -1])]
    assert exact.basis_polynomial([0, 0, 0, 1, 2], 1, 0) == []
    with pytest.raises(sk.InvalidInputError):
        exact.basis_polynomial([0, 2, 1], 1, 0)


def test_segment_from_conditions():
    q = exact.segment_from_conditions([(0, 0, [0, 0]), (0, 1, [1, -1]), (1, 0, [1, 0])])
    assert q.coefficients(0) == [[0, 0], [1, -1], [0, 1]]  # Q(u) = (u, u^2 - u)
    assert q(F(1, 3)) == [F(1, 3), F(1, 9) - F(1, 3)]


def test_hermite_matrix():
    # columns: the cubic whose (Q(0), Q(1), Q'(0), Q'(1)) is a unit vector
    m = []
    for j in range(4):
        e = [1 if i == j else 0 for i in range(4)]
        h = exact.segment_from_conditions([(0, 0, [e[0]]), (1, 0, [e[1]]), (0, 1, [e[2]]),
                                           (1, 1, [e[3]])])
        m.append([row[0] for row in h.coefficients(0)][::-1])  # a, b, c, d
    assert [list(r) for r in zip(*m)] == [[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0],
                                          [1, 0, 0, 0]]


def test_cardinal_exercise():
    s = exact.cardinal([[0, 0], [0, 2], [1, 3], [3, 4]], tension=3)
    d, c, b, a = s.coefficients(1)
    assert (a, b, c, d) == ([-6, -7], [8, 11], [-1, -3], [0, 2])
    assert s(F(3, 2), nu=1) == [F(-6 * 3, 4) + 8 - 1, F(-7 * 3, 4) + 11 - 3]


def test_exact_cubic_spline_matches_float():
    x = [0, F(1, 3), 1, 2]
    y = [0, 1, F(1, 2), 2]
    e = exact.cubic_spline(x, y, "natural")
    f = sk.CubicSpline([float(v) for v in x], [float(v) for v in y], bc_type="natural")
    for u in [F(1, 7), F(1, 2), F(3, 2)]:
        assert abs(float(e(u)[0]) - float(f(float(u)))) < 1e-14
    assert e(F(1, 3)) == [1] and e(0, nu=2) == [0]
    kb = exact.kochanek_bartels([[0, 0], [1, 2], [3, 3], [4, 1]], 0, 0, 0)
    cr = exact.catmull_rom([[0, 0], [1, 2], [3, 3], [4, 1]])
    assert kb(F(5, 4)) == cr(F(5, 4))
    with pytest.raises(sk.InvalidInputError, match="alpha"):
        exact.catmull_rom([[0, 0], [1, 2], [3, 3]], alpha="1/2")
    h = exact.hermite([0, 1], [1, 1])
    assert h(F(1, 2)) == [F(1, 2)]
