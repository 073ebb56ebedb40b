# SPDX-License-Identifier: MIT
"""The error mapping (C++ invalid_input / out_of_domain / numerical_error -> the package's
exceptions, with the C++ message), refused dtypes and shapes, NaN in, and random input that
must never crash the interpreter."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import splinekit as sk


def test_hierarchy():
    assert issubclass(sk.InvalidInputError, ValueError)
    assert issubclass(sk.OutOfDomainError, ValueError)
    assert issubclass(sk.NumericalError, ArithmeticError)


def test_invalid_input_names_value_and_index():
    with pytest.raises(sk.InvalidInputError, match=r"x\[1\] = 2"):
        sk.CubicSpline([0, 2, 1, 3], [0, 0, 0, 0])
    with pytest.raises(sk.InvalidInputError, match=r"y\[2\]"):
        sk.PchipInterpolator([0, 1, 2, 3], [0, 1, np.inf, 3])
    with pytest.raises(sk.InvalidInputError, match="weights"):
        sk.nurbs([0, 0, 1, 1], [[0, 0], [1, 1]], 1, [1, -1])


def test_out_of_domain_and_nan():
    s = sk.CubicSpline([0, 1, 2, 3], [0, 1, 0, 1])
    with pytest.raises(sk.OutOfDomainError, match="5"):
        s(5.0, extrapolate="raise")
    with pytest.raises(sk.OutOfDomainError, match="nan"):
        s([0.5, np.nan])
    with pytest.raises(sk.OutOfDomainError):
        s(np.nan, extrapolate=False)
    np.testing.assert_array_equal(s([-1, 4], extrapolate="clamp"), s([0, 3]))


def test_numerical_error():
    # Schoenberg-Whitney violated: all data in one knot span of a least-squares fit
    x = np.linspace(0, 0.1, 20)
    t = np.r_[[0] * 4, 0.5, 0.7, [1] * 4]
    with pytest.raises((sk.InvalidInputError, sk.NumericalError), match="Schoenberg-Whitney"):
        sk.make_lsq_spline(x, np.sin(x), t)


def test_refused_types_and_shapes():
    with pytest.raises(TypeError):
        sk.CubicSpline(["a", "b", "c"], [1, 2, 3])
    with pytest.raises(TypeError):
        sk.CubicSpline([0, 1, 2], [1j, 2, 3])
    with pytest.raises(ValueError):
        sk.CubicSpline([0, 1, 2], [1, 2])
    with pytest.raises(ValueError):
        sk.CubicSpline([[0, 1, 2]], [[1, 2, 3]])
    s = sk.CubicSpline([0, 1, 2], [1, 2, 0])
    with pytest.raises(TypeError):
        s(["x"])
    with pytest.raises(TypeError):
        s(1.0, nu=1.5)
    with pytest.raises(ValueError):
        s(1.0, nu=-1)
    with pytest.raises(ValueError):
        sk.CubicSpline([0, 1, 2], [1, 2, 0], bc_type="bogus")
    with pytest.raises(ValueError):
        sk.CubicSpline([0, 1, 2], [1, 2, 0], bc_type=("periodic", "natural"))
    with pytest.raises(ValueError):
        sk.BSpline([0, 1, 2], [1.0], 3)


arrays = hnp.arrays(np.float64, st.integers(0, 8),
                    elements=st.floats(allow_nan=True, allow_infinity=True, width=64))


@settings(max_examples=150, deadline=None)
@given(arrays, arrays, st.sampled_from(["not-a-knot", "natural", "clamped", "periodic"]),
       st.integers(-1, 6))
def test_random_input_never_crashes(x, y, bc, k):
    """Valid input gives finite values at the data; invalid input one of the package's
    exceptions (ValueError subclasses or NumericalError), never a crash or a NaN."""
    for build in [lambda: sk.CubicSpline(x, y, bc_type=bc), lambda: sk.PchipInterpolator(x, y),
                  lambda: sk.Akima1DInterpolator(x, y, method="makima"),
                  lambda: sk.make_interp_spline(x, y, k=k)]:
        try:
            s = build()
        except (ValueError, ArithmeticError, NotImplementedError):
            continue
        v = s(x, extrapolate=True)
        assert np.all(np.isfinite(v)) or not np.all(np.isfinite(y)) or \
            np.abs(y).max() > 1e300 or np.abs(np.diff(x)).min() < 1e-300
