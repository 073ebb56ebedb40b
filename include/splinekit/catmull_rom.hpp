// SPDX-License-Identifier: MIT
#pragma once
// Catmull–Rom splines with the alpha parameterization of Barry–Goldman / Yuksel et al.:
// key parameters advance by |P_{k+1} - P_k|^alpha (alpha = 0 uniform, 1/2 centripetal,
// 1 chordal) and each key's tangent is the Barry–Goldman one. Returns the hermite_spline form.

#include <cmath>
#include <concepts>
#include <cstddef>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/tangent_neighbours.hpp>
#include <splinekit/error.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/point.hpp>
#include <splinekit/scalar.hpp>
#include <type_traits>
#include <vector>

namespace splinekit {

/// Options of catmull_rom: the end handling of point_spline_options without keys (the keys
/// follow from alpha).
template <scalar Real>
struct catmull_rom_options {
  /// 0 uniform, 1/2 centripetal, 1 chordal; in [0, 1].
  Real alpha = Real(0);
  end_rule ends = end_rule::reflect;
  /// d/du at the first and last key (u: the alpha parameter); only with end_rule::tangent.
  std::vector<Real> start_tangent{}, end_tangent{};
  bool closed = false;
};

namespace detail {
/// |v| for a difference vector without overflow or underflow in the squares.
template <std::floating_point Real>
[[nodiscard]] Real scaled_norm(std::span<const Real> a, std::span<const Real> b) {
  Real big(0);
  for (std::size_t c = 0; c < a.size(); ++c) big = std::max(big, std::abs(a[c] - b[c]));
  if (big == Real(0)) return Real(0);
  Real s(0);
  for (std::size_t c = 0; c < a.size(); ++c) {
    const Real r = (a[c] - b[c]) / big;
    s += r * r;
  }
  return big * std::sqrt(s);
}
}  // namespace detail

/// The Catmull–Rom spline through `points` with parameterization exponent alpha.
///
/// Keys u_0 = 0, u_{k+1} = u_k + |P_{k+1} - P_k|^alpha. Tangent at key k (d/du), with
/// h_- = u_k - u_{k-1}, h_+ = u_{k+1} - u_k:
///   m_k = (P_k - P_{k-1}) / h_- - (P_{k+1} - P_{k-1}) / (h_- + h_+) + (P_{k+1} - P_k) / h_+,
/// the derivative of the Barry–Goldman pyramid at P_k. alpha = 0 gives (P_{k+1} - P_{k-1}) / 2,
/// the cardinal spline with t = 0. At open ends the phantom neighbour follows options.ends
/// and its parameter step equals the neighbouring one (for end_rule::reflect that is what
/// alpha gives anyway; for end_rule::duplicate it is the documented rule that keeps the
/// zero-length phantom chord finite, giving m_0 = (P_1 - P_0) / (2 h_+)).
/// Guarantees: passes through every point; C1 in u; with alpha = 1/2 no cusp or
/// self-intersection within a segment (Yuksel et al. 2011); alpha = 0 is exact for exact Real.
/// Build O(n dim).
/// @throws invalid_input   alpha outside [0, 1] or NaN; alpha != 0 with an exact Real (needs
///         square roots); for alpha > 0, two consecutive equal points (named by index);
///         too few points, non-finite values, bad end tangents.
/// @throws numerical_error  points so close that the key parameters cannot be told apart, or
///         a segment so short that its coefficients overflow (message gives the numbers).
///
///     std::vector<double> p{0, 0, 1, 1, 1.001, 1, 2, 0};
///     auto s = splinekit::catmull_rom<double>(p, 2, {.alpha = 0.5});
///     auto end = s(s.domain().hi);  // {2, 0}
///
/// Reference: P. J. Barry, R. N. Goldman, "A recursive evaluation algorithm for a class of
/// Catmull-Rom splines", SIGGRAPH 1988; C. Yuksel, S. Schaefer, J. Keyser, "Parameterization
/// and applications of Catmull-Rom curves", Computer-Aided Design 43 (2011) 747-755.
template <scalar Real>
[[nodiscard]] hermite_spline<Real> catmull_rom(
    std::span<const Real> points, std::size_t dim,
    const catmull_rom_options<std::type_identity_t<Real>>& options = {}) {
  detail::check_point_input(points, dim, 2, "Catmull-Rom", options.closed, options.ends,
                            options.start_tangent, options.end_tangent);
  const Real alpha = options.alpha;
  if (!(alpha >= Real(0) && alpha <= Real(1)))
    throw invalid_input(detail::cat("alpha = ", alpha, " must lie in [0, 1]"));
  const std::size_t n = points.size() / dim;
  const std::size_t nk = options.closed ? n + 1 : n;
  std::vector<Real> keys(nk, Real(0));
  if (alpha == Real(0)) {
    for (std::size_t i = 0; i < nk; ++i) keys[i] = detail::from_int<Real>(i);
  } else if constexpr (std::floating_point<Real>) {
    for (std::size_t i = 1; i < nk; ++i) {
      const std::size_t a = i - 1, b = i % n;
      const Real d =
          detail::scaled_norm(points.subspan(a * dim, dim), points.subspan(b * dim, dim));
      if (!(d > Real(0)))
        throw invalid_input(detail::cat("points[", a, "] and points[", b,
                                        "] are equal; Catmull-Rom with alpha = ", alpha,
                                        " divides by the distance between consecutive points"));
      const Real step = alpha == Real(1)     ? d
                        : alpha == Real(0.5) ? std::sqrt(d)
                                             : std::pow(d, alpha);
      keys[i] = keys[i - 1] + step;
      if (!(keys[i] > keys[i - 1]))
        throw numerical_error(detail::cat("points[", a, "] and points[", b, "] are ", d,
                                          " apart: the parameter step ", step,
                                          " vanishes next to the key ", keys[i - 1]));
    }
  } else {
    throw invalid_input(detail::cat(
        "alpha = ", alpha, " needs square roots: use a floating-point type, or alpha = 0"));
  }
  auto nb = detail::make_neighbours(points, dim, std::move(keys), options.closed, options.ends);
  std::vector<Real> m(n * dim);
  for (std::size_t k = 0; k < n; ++k) {
    const Real hm = nb.h_prev[k], hp = nb.h_next[k];
    for (std::size_t c = 0; c < dim; ++c) {
      const Real pk = points[k * dim + c], pm = nb.prev[k * dim + c], pp = nb.next[k * dim + c];
      m[k * dim + c] = (pk - pm) / hm - (pp - pm) / (hm + hp) + (pp - pk) / hp;
    }
  }
  std::vector<Real> in = m;
  const point_spline_options<Real> ends{
      {}, options.ends, options.start_tangent, options.end_tangent, options.closed};
  detail::apply_end_tangents(in, m, n, dim, ends);
  return hermite_spline<Real>(points, in, m, dim, {std::move(nb.keys), options.closed});
}

/// Points of any point_like type.
template <point_range R,
          scalar Real = typename point_traits<std::ranges::range_value_t<R>>::scalar_type>
[[nodiscard]] hermite_spline<Real> catmull_rom(const R& points,
                                               const catmull_rom_options<Real>& options = {}) {
  const auto flat = detail::flatten<Real>(points);
  return catmull_rom<Real>(std::span<const Real>(flat),
                           point_traits<std::ranges::range_value_t<R>>::dim, options);
}

/// catmull_rom deduces Real from a std::vector of flat points as well (docs/vocabulary.md).
template <scalar Real>
[[nodiscard]] hermite_spline<Real> catmull_rom(
    const std::vector<Real>& points, std::size_t dim,
    const catmull_rom_options<std::type_identity_t<Real>>& options = {}) {
  return catmull_rom(std::span<const Real>(points), dim, options);
}

}  // namespace splinekit
