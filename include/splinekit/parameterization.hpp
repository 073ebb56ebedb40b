// SPDX-License-Identifier: MIT
#pragma once
// parameterization: how a curve through points assigns parameters to them, and
// curve_parameters, the one place that computes them (cubic_spline_curve, interpolate_curve,
// fit_curve). One normalization everywhere: the parameters run over [0, 1].

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/scalar.hpp>
#include <vector>

namespace splinekit {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

/// How curve points P_0..P_{n-1} get their parameters: u_0 = 0, u_{i+1} = u_i + d_i, then
/// divided by u_{n-1}, so that they run over [0, 1] (u_{n-1} = 1 exactly; The NURBS Book
/// 9.2.1, eqs. 9.4-9.6; SciPy's splprep).
enum class parameterization {
  uniform,       ///< d_i = 1: u_i = i / (n - 1)
  chord_length,  ///< d_i = |P_{i+1} - P_i| (floating-point Real only)
  centripetal    ///< d_i = |P_{i+1} - P_i|^(1/2) (floating-point Real only)
};

namespace detail {

/// chord or centripetal parameters in [0, 1] in three passes that vectorize: the chord
/// lengths sqrt(sum of squared differences) a block at a time, each block's running sum, then
/// the division by the total. Unscaled squares are exact enough only where no square
/// overflows and the largest is far from underflow (a sum of squares in [min / eps^2, max]):
/// false (u unspecified) when a chord's square falls outside that range, or is not a number,
/// which covers non-finite and equal consecutive points, or when two parameters coincide
/// after the division: curve_parameters then takes the careful path, which throws its error.
template <std::floating_point Real, std::size_t Dim = 0>
[[nodiscard]] bool chord_parameters(std::span<const Real> points, std::size_t dim,
                                    parameterization kind, std::vector<Real>& u) {
  const std::size_t d = Dim != 0 ? Dim : dim;
  const std::size_t n = points.size() / d;
  constexpr Real eps = std::numeric_limits<Real>::epsilon();
  const Real lo = std::numeric_limits<Real>::min() / (eps * eps),
             hi = std::numeric_limits<Real>::max();
  const bool chord = kind == parameterization::chord_length;
  u.resize(n);
  Real* v = u.data();
  const Real* p = points.data();
  v[0] = Real(0);
  Real sum(0);
  unsigned bad = 0;
  constexpr std::size_t block = 256;
  for (std::size_t i0 = 1; i0 < n; i0 += block) {
    const std::size_t i1 = std::min(n, i0 + block);
    for (std::size_t i = i0; i < i1; ++i) {
      Real s(0);
      for (std::size_t c = 0; c < d; ++c) {
        const Real e = p[i * d + c] - p[(i - 1) * d + c];
        s += e * e;
      }
      bad |= static_cast<unsigned>(!(s >= lo && s <= hi));
      const Real l = std::sqrt(s);
      v[i] = chord ? l : std::sqrt(l);
    }
    for (std::size_t i = i0; i < i1; ++i) {
      sum += v[i];
      v[i] = sum;
    }
  }
  if (bad != 0) return false;
  const Real total = v[n - 1];
  for (std::size_t i = 1; i + 1 < n; ++i) v[i] /= total;
  v[n - 1] = Real(1);
  for (std::size_t i = 1; i < n; ++i) bad |= static_cast<unsigned>(!(v[i] > v[i - 1]));
  return bad == 0;
}

}  // namespace detail

/// Parameters in [0, 1] for curve points (flat, dim values each).
/// @throws invalid_input  fewer than 2 points, non-finite values, two consecutive equal points
///         for chord or centripetal (named by index), chord/centripetal with an exact Real.
template <scalar Real>
[[nodiscard]] std::vector<Real> curve_parameters(std::span<const Real> points, std::size_t dim,
                                                 parameterization kind) {
  detail::require_dim(dim, "points");
  if (points.size() % dim != 0)
    throw invalid_input(
        detail::cat("points has ", points.size(), " values, not a multiple of dim = ", dim));
  const std::size_t n = points.size() / dim;
  if (n < 2) throw invalid_input(detail::cat("a curve needs at least 2 points, got ", n));
  if constexpr (std::floating_point<Real>) {
    if (kind != parameterization::uniform) {
      std::vector<Real> u;
      // compiled for the CPU's level (dispatch.hpp: isa_invoke; the same bits)
      const bool done = detail::isa_invoke([&] {
        return dim == 3   ? detail::chord_parameters<Real, 3>(points, dim, kind, u)
               : dim == 2 ? detail::chord_parameters<Real, 2>(points, dim, kind, u)
               : dim == 1 ? detail::chord_parameters<Real, 1>(points, dim, kind, u)
                          : detail::chord_parameters<Real>(points, dim, kind, u);
      });
      if (done) return u;
    }
  }
  detail::require_finite_points(points, dim, "points");
  std::vector<Real> u(n, Real(0));
  if (kind == parameterization::uniform) {
    for (std::size_t i = 0; i < n; ++i)
      u[i] = detail::from_int<Real>(i) / detail::from_int<Real>(n - 1);
    return u;
  }
  if constexpr (std::floating_point<Real>) {
    for (std::size_t i = 1; i < n; ++i) {
      Real big(0), s(0);
      for (std::size_t c = 0; c < dim; ++c)
        big = std::max(big, std::abs(points[i * dim + c] - points[(i - 1) * dim + c]));
      if (!(big > Real(0)))
        throw invalid_input(detail::cat("points[", i - 1, "] and points[", i,
                                        "] are equal; chord-length and centripetal parameters "
                                        "need distinct consecutive points"));
      for (std::size_t c = 0; c < dim; ++c) {
        const Real r = (points[i * dim + c] - points[(i - 1) * dim + c]) / big;
        s += r * r;
      }
      const Real d = big * std::sqrt(s);
      u[i] = u[i - 1] + (kind == parameterization::chord_length ? d : std::sqrt(d));
    }
    const Real total = u[n - 1];
    for (std::size_t i = 1; i + 1 < n; ++i) u[i] /= total;
    u[n - 1] = Real(1);
    for (std::size_t i = 1; i < n; ++i)
      if (!(u[i] > u[i - 1]))
        throw numerical_error(detail::cat("points[", i - 1, "] and points[", i,
                                          "] are too close: their parameters ", u[i - 1], " and ",
                                          u[i], " coincide"));
    return u;
  } else {
    throw invalid_input(
        "chord-length and centripetal parameters need square roots: use a "
        "floating-point type or parameterization::uniform");
  }
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit
