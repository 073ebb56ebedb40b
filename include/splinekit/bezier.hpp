// SPDX-License-Identifier: MIT
#pragma once
// bezier<Real>: a polynomial Bézier curve on [0, 1] in any dimension: de Casteljau
// evaluation, derivatives (as values and as a curve), subdivision, degree elevation, and
// conversion to the B-spline form. Rational Bézier curves are nurbs with clamped knots.

#include <cstddef>
#include <span>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/bspline_algorithms.hpp>
#include <splinekit/detail/form_verbs.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/point.hpp>
#include <utility>
#include <vector>

namespace splinekit {

/// B(u) = sum_i P_i C(n,i) u^i (1-u)^(n-i), u in [0, 1], with n + 1 control points.
///
/// Guarantees: B(0) = P_0, B(1) = P_n, inside the convex hull of its control points; exact
/// for exact Real. Evaluation O(n^2 dim).
/// @throws invalid_input  no control points, dim == 0, a non-finite coordinate.
///
///     splinekit::bezier<double> b({0, 0, 1, 2, 2, 0}, 2);  // quadratic in 2-D
///     auto p = b(0.5);                                     // {1, 1}
///
/// Reference: Farin, "Curves and Surfaces for CAGD", ch. 4–5.
template <scalar Real>
class bezier : public detail::form_verbs<bezier<Real>, Real> {
  using verbs = detail::form_verbs<bezier<Real>, Real>;

 public:
  using verbs::operator();
  using verbs::eval;

  bezier(std::vector<Real> control_points, std::size_t dim)
      : cp_(std::move(control_points)), dim_(dim) {
    (void)detail::require_points(std::span<const Real>(cp_), dim_, "control_points", 1);
  }
  template <point_range R>
  explicit bezier(const R& points)
      : bezier(detail::flatten<Real>(points), point_traits<std::ranges::range_value_t<R>>::dim) {}

  [[nodiscard]] int degree() const noexcept { return static_cast<int>(size()) - 1; }
  [[nodiscard]] std::size_t dim() const noexcept { return dim_; }
  [[nodiscard]] std::size_t size() const noexcept { return cp_.size() / dim_; }
  [[nodiscard]] std::span<const Real> control_points() const noexcept { return cp_; }
  [[nodiscard]] std::span<const Real> control_point(std::size_t i) const {
    return std::span<const Real>(cp_).subspan(i * dim_, dim_);
  }
  [[nodiscard]] interval<Real> domain() const noexcept { return {Real(0), Real(1)}; }

  /// The parameters where the pieces meet: {0, 1} (a Bézier curve is one piece).
  [[nodiscard]] std::vector<Real> breakpoints() const { return {Real(0), Real(1)}; }

  /// The k-th derivative (k = 0: the point) at u into out[0..dim), by de Casteljau's
  /// algorithm on the k-th difference points (the control points of derivative_curve(k), in
  /// the same order of operations: the same bits). No allocation after the first call on a
  /// thread (thread-local scratch).
  void eval(Real u, std::span<Real> out, int k = 0, boundary b = boundary::error) const {
    const std::size_t m = detail::derivative_order(k);
    detail::require_output(out, 1, dim_);
    u = detail::resolve_parameter(u, domain(), b);
    std::size_t n = size();
    if (m >= n) {
      std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(dim_), Real(0));
      return;
    }
    thread_local std::vector<Real> w;
    w.assign(cp_.begin(), cp_.end());
    for (std::size_t q = 0; q < m; ++q, --n) {
      const Real deg = detail::from_int<Real>(n - 1);
      for (std::size_t i = 0; i + 1 < n; ++i)
        for (std::size_t c = 0; c < dim_; ++c)
          w[i * dim_ + c] = deg * (w[(i + 1) * dim_ + c] - w[i * dim_ + c]);
    }
    for (std::size_t r = 1; r < n; ++r)
      for (std::size_t i = 0; i + r < n; ++i)
        for (std::size_t c = 0; c < dim_; ++c)
          w[i * dim_ + c] = (Real(1) - u) * w[i * dim_ + c] + u * w[(i + 1) * dim_ + c];
    std::copy(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(dim_), out.begin());
  }

  /// The k-th derivative as a Bézier curve of degree n - k (the zero curve when k > n).
  [[nodiscard]] bezier derivative_curve(int order = 1) const {
    const std::size_t m = detail::derivative_order(order);
    std::vector<Real> w = cp_;
    std::size_t n = size();
    for (std::size_t k = 0; k < m; ++k) {
      if (n == 1) return bezier(std::vector<Real>(dim_, Real(0)), dim_);
      const Real deg = detail::from_int<Real>(n - 1);
      for (std::size_t i = 0; i + 1 < n; ++i)
        for (std::size_t c = 0; c < dim_; ++c)
          w[i * dim_ + c] = deg * (w[(i + 1) * dim_ + c] - w[i * dim_ + c]);
      --n;
      w.resize(n * dim_);
    }
    return bezier(std::move(w), dim_);
  }

  /// The two halves on [0, u] and [u, 1], each reparameterized to [0, 1] (de Casteljau).
  [[nodiscard]] std::pair<bezier, bezier> split(Real u) const {
    if (!(Real(0) < u && u < Real(1)))
      throw invalid_input(
          detail::cat("split parameter u = ", u, " must lie strictly inside (0, 1)"));
    const std::size_t n = size();
    std::vector<Real> w = cp_, left(n * dim_), right(n * dim_);
    for (std::size_t c = 0; c < dim_; ++c) {
      left[c] = w[c];
      right[(n - 1) * dim_ + c] = w[(n - 1) * dim_ + c];
    }
    for (std::size_t r = 1; r < n; ++r) {
      for (std::size_t i = 0; i + r < n; ++i)
        for (std::size_t c = 0; c < dim_; ++c)
          w[i * dim_ + c] = (Real(1) - u) * w[i * dim_ + c] + u * w[(i + 1) * dim_ + c];
      for (std::size_t c = 0; c < dim_; ++c) {
        left[r * dim_ + c] = w[c];
        right[(n - 1 - r) * dim_ + c] = w[(n - 1 - r) * dim_ + c];
      }
    }
    return {bezier(std::move(left), dim_), bezier(std::move(right), dim_)};
  }

  /// The same curve with its degree raised by `times`.
  /// @throws invalid_input  if degree() + times exceeds max_elevated_degree_for<Real>()
  ///         (knots.hpp: 1000, float 120).
  [[nodiscard]] bezier elevate(std::size_t times = 1) const {
    if (times == 0) return *this;
    detail::check_elevation<Real>(size() - 1, times);
    return bezier(detail::elevate_bezier(std::span<const Real>(cp_), dim_, size() - 1, times),
                  dim_);
  }

  /// The curve as its one Bézier piece on [0, 1].
  [[nodiscard]] std::vector<bezier_piece<Real>> bezier_segments() const {
    return {bezier_piece<Real>{{Real(0), Real(1)}, dim_, cp_, {}}};
  }

 private:
  std::vector<Real> cp_;
  std::size_t dim_;
};

/// The same curve as a clamped B-spline on [lo, hi] (default [0, 1]).
template <scalar Real>
[[nodiscard]] bspline<Real> to_bspline(const bezier<Real>& b, Real lo = Real(0),
                                       Real hi = Real(1)) {
  std::vector<Real> t(b.size(), lo);
  t.insert(t.end(), b.size(), hi);
  const auto cp = b.control_points();
  return bspline<Real>(b.degree(), std::move(t), std::vector<Real>(cp.begin(), cp.end()), b.dim());
}

}  // namespace splinekit
