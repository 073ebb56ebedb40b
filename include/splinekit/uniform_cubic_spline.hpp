// SPDX-License-Identifier: MIT
#pragma once
// Interpolating cubic splines on an equally spaced grid, held as uniform cubic B-spline
// coefficients (one per sample, plus one beyond each end): the B-spline form specialised to
// x_k = x0 + k h, located in O(1) and evaluated from four consecutive coefficients.

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/bspline.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/detail/batch_check.hpp>
#include <splinekit/detail/batch_table.hpp>
#include <splinekit/detail/form_verbs.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/ppoly.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/detail/threads.hpp>
#include <splinekit/detail/uniform_cubic_spline.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/ppoly.hpp>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace splinekit {

/// A C2 cubic spline through samples y_k at x_k = x0 + k h, k = 0 .. n-1, stored as the
/// coefficients c_{-1} .. c_n of the uniform cubic B-splines on that grid:
/// s(x0 + (k + f) h) = (c_{k-1} (1-f)^3 + c_k (4 - 6f^2 + 3f^3) + c_{k+1} (4 - 6(1-f)^2 +
/// 3(1-f)^3) + c_{k+2} f^3) / 6 for 0 <= f <= 1.
///
/// The same spline as cubic_spline on the same nodes and end conditions (natural,
/// first/second derivative, not-a-knot, periodic: cubic_end), in a form made for large
/// sampled signals: one coefficient per sample per column (8 bytes for a double signal, the
/// ppoly form needs 32 and the batch evaluator's records 64) and the sample itself, the span
/// found by one multiply and a floor, four neighbouring coefficients per point. Build O(n)
/// (one tridiagonal solve with the constant rows 1 4 1), evaluation O(1). `columns` signals
/// share one grid; y is row-major, y[k * columns + c].
///
/// Accuracy: at every grid point x0 + k h (breakpoints(), the last the domain's end) the
/// value is the sample y_k bit for bit, through every evaluation path and to_ppoly (issue
/// 19); elsewhere evaluation is a convex combination of the coefficients (the weights are
/// non-negative and sum to 6 inside the domain), so its rounding error is a few ulps of the
/// coefficients' magnitude; it differs from the ppoly form of the same spline in the last
/// bits, not more (tests/unit/uniform_cubic_spline_test.cpp bounds it at 1e-13 relative).
///
/// @throws invalid_input  fewer than 2 samples (3 for periodic), a
///         non-finite sample, x0 or h, h <= 0, an end value count other than `columns`,
///         periodic at one end only, or y_0 != y_{n-1} for periodic; for the constructor
///         from abscissas, abscissas that are not equally spaced (see there).
/// @throws out_of_domain  a parameter outside [x0, x0 + (n-1) h] with boundary::error, NaN.
///
///     std::vector<double> y{0, 1, 0, -1, 0};
///     splinekit::uniform_cubic_spline<double> s(0.0, 0.25, y);  // natural ends
///     double v = s.value(0.3), slope = s.value(0.3, 1);  // 1-D: numbers
///     std::vector<double> p = s(0.3);                     // any dim: dim() values
///
/// Reference: de Boor, "A Practical Guide to Splines", ch. IX (B-splines on a uniform mesh);
/// Unser, "Splines: a perfect fit for signal and image processing", IEEE SPM 16 (1999).
namespace detail {
struct uniform_batch_access;
}

template <std::floating_point Real>
class uniform_cubic_spline : public detail::form_verbs<uniform_cubic_spline<Real>, Real> {
  using verbs = detail::form_verbs<uniform_cubic_spline<Real>, Real>;
  friend struct detail::uniform_batch_access;

 public:
  using verbs::operator();

  /// From the grid start x0, the spacing h and n = y.size() / columns samples per column.
  uniform_cubic_spline(Real x0, Real h, std::span<const Real> y, std::size_t columns = 1,
                       const cubic_end<Real>& left = cubic_end<Real>::natural(),
                       const cubic_end<Real>& right = cubic_end<Real>::natural())
      : x0_(x0), h_(h), cols_(columns) {
    if (columns == 0) throw invalid_input("uniform_cubic_spline: columns = 0 must be >= 1");
    if (!detail::is_finite(x0)) throw invalid_input(detail::cat("x0 = ", x0, " is not finite"));
    if (!(h > Real(0)) || !detail::is_finite(h))
      throw invalid_input(detail::cat("h = ", h, " must be finite and > 0"));
    if (y.size() % columns != 0)
      throw invalid_input(
          detail::cat("y has ", y.size(), " values, not a multiple of columns = ", columns));
    n_ = y.size() / columns;
    build(y, left, right);
  }
  uniform_cubic_spline(Real x0, Real h, const std::vector<Real>& y, std::size_t columns = 1,
                       const cubic_end<Real>& left = cubic_end<Real>::natural(),
                       const cubic_end<Real>& right = cubic_end<Real>::natural())
      : uniform_cubic_spline(x0, h, std::span<const Real>(y), columns, left, right) {}

  /// From abscissas that are equally spaced: h = (x_{n-1} - x_0) / (n - 1), and every x_k
  /// within `tolerance` of x_0 + k h (default: 64 ulps of max(|x_0|, |x_{n-1}|), room for
  /// grids made by k * step or by repeated addition). The domain is [x_0, x_{n-1}] exactly.
  /// @throws invalid_input  as above, x.size() != n, a non-finite abscissa, or the first
  ///         x_k off the grid (the message names k, x_k and x_0 + k h).
  uniform_cubic_spline(std::span<const Real> x, std::span<const Real> y, std::size_t columns = 1,
                       const cubic_end<Real>& left = cubic_end<Real>::natural(),
                       const cubic_end<Real>& right = cubic_end<Real>::natural(),
                       Real tolerance = Real(-1))
      : cols_(columns) {
    if (columns == 0) throw invalid_input("uniform_cubic_spline: columns = 0 must be >= 1");
    if (y.size() != x.size() * columns)
      throw invalid_input(detail::cat("y has ", y.size(), " values, but x has ", x.size(),
                                      " abscissas and columns = ", columns));
    if (x.size() < 2)
      throw invalid_input(detail::cat("x has ", x.size(), " abscissas; at least 2 are needed"));
    n_ = x.size();
    x0_ = x[0];
    hi_ = x[n_ - 1];
    h_ = (hi_ - x0_) / static_cast<Real>(n_ - 1);
    if (!(h_ > Real(0)) || !detail::is_finite(h_)) {
      detail::require_increasing(x, "x");  // names a non-finite, duplicate or unsorted x
      throw invalid_input(
          detail::cat("x is not increasing: x[0] = ", x[0], ", x[", n_ - 1, "] = ", hi_));
    }
    const Real tol = tolerance >= Real(0) ? tolerance
                                          : Real(64) * std::numeric_limits<Real>::epsilon() *
                                                std::max(std::fabs(x0_), std::fabs(hi_));
    // One pass over x (at 10^6 abscissas each pass costs a fifth of the build), no early
    // exit so that it vectorizes: each x on the grid (false for NaN and infinities too) and
    // above its left neighbour (a wide tolerance alone would let a duplicate through). The
    // messages come from a second pass, run only when this one found something: a non-finite,
    // duplicate or unsorted x is named as such, then the first x off the grid.
    bool off = false;
    for (std::size_t k = 1; k < n_; ++k) {
      off |= !(std::fabs(x[k] - (x0_ + static_cast<Real>(k) * h_)) <= tol);
      off |= !(x[k] > x[k - 1]);
    }
    if (off) detail::require_increasing(x, "x");
    if (off)
      for (std::size_t k = 0; k < n_; ++k) {
        const Real g = x0_ + static_cast<Real>(k) * h_;
        if (!(std::fabs(x[k] - g) <= tol))
          throw invalid_input(detail::cat("x is not equally spaced: x[", k, "] = ", x[k],
                                          " but x[0] + ", k, " h = ", g, " (h = ", h_,
                                          ", tolerance ", tol, ")"));
      }
    build(y, left, right, /*hi_known=*/true);
  }
  uniform_cubic_spline(const std::vector<Real>& x, const std::vector<Real>& y,
                       std::size_t columns = 1,
                       const cubic_end<Real>& left = cubic_end<Real>::natural(),
                       const cubic_end<Real>& right = cubic_end<Real>::natural(),
                       Real tolerance = Real(-1))
      : uniform_cubic_spline(std::span<const Real>(x), std::span<const Real>(y), columns, left,
                             right, tolerance) {}

  [[nodiscard]] interval<Real> domain() const { return {x0_, hi_}; }
  [[nodiscard]] Real start() const { return x0_; }
  [[nodiscard]] Real spacing() const { return h_; }
  [[nodiscard]] std::size_t samples() const { return n_; }
  /// The number of columns (signals sharing the grid): every point has dim() values.
  [[nodiscard]] std::size_t dim() const { return cols_; }
  [[nodiscard]] int degree() const { return 3; }
  /// The B-spline coefficients c_{-1} .. c_n, dim() values each ((n + 2) * dim() values): the
  /// control points of to_bspline(s).
  [[nodiscard]] std::span<const Real> control_points() const { return coef_; }
  /// The grid x0 + k h, k = 0 .. n-1 (the last one the domain's end exactly).
  [[nodiscard]] std::vector<Real> breakpoints() const {
    std::vector<Real> x(n_);
    for (std::size_t k = 0; k < n_; ++k) x[k] = x0_ + static_cast<Real>(k) * h_;
    x[n_ - 1] = hi_;
    return x;
  }

  /// The k-th derivative (k = 0: the value; k >= 4: zero) at u into out[0..dim()).
  void eval(Real u, std::span<Real> out, int k = 0, boundary b = boundary::error) const {
    const auto m = static_cast<unsigned>(detail::derivative_order(k));
    detail::require_output(out, 1, cols_);
    u = detail::resolve_parameter(u, domain(), b);
    std::size_t span;
    const auto g = grid();
    const Real f = g.local(u, span);
    for (std::size_t c = 0; c < cols_; ++c)
      out[c] = m == 0 ? g.value(u, span, f, c, cols_)
                      : g.point(coef_.data() + span * cols_ + c, cols_, f, m);
  }

  /// The k-th derivative at every u[i] into out[i * dim() + c] (k in 0..3; higher orders are
  /// zero), no allocation, bit for bit eval(u[i], ...). Parameters are checked per block of
  /// 2048 (NaN throws, outside the domain as `b`), the exception naming the index. Random
  /// parameters: the coefficients of the point 64 ahead are prefetched, so that misses
  /// overlap. Threads: eval_batch(s, u, out, k, batch_options) (batch.hpp).
  /// @throws invalid_input  out.size() < u.size() * dim(), k < 0
  void eval(std::span<const Real> u, std::span<Real> out, int k = 0,
            boundary b = boundary::error) const {
    const auto m = static_cast<unsigned>(detail::derivative_order(k));
    detail::require_output(out, u.size(), cols_);
    eval_range(u.data(), 0, u.size(), out.data(), m, b);
  }

  /// The derivative of order k as a B-spline (of degree 3 - k: not a uniform cubic spline).
  [[nodiscard]] bspline<Real> derivative_curve(int k = 1) const {
    return to_bspline(*this).derivative_curve(k);
  }
  /// The cubic spans as Bézier pieces (one per grid interval).
  [[nodiscard]] std::vector<bezier_piece<Real>> bezier_segments() const {
    return to_bspline(*this).bezier_segments();
  }

  /// The same spline as a B-spline of degree 3 with the uniform knots x0 + (j - 3) h,
  /// j = 0 .. n + 5 (domain [x0, x0 + (n - 1) h]; the knots as computed in Real).
  template <std::floating_point R>
  friend bspline<R> to_bspline(const uniform_cubic_spline<R>& s);
  /// The same spline as piecewise cubics on the breakpoints x0 + k h (the last one the
  /// domain's end), coefficients from the B-spline coefficients in closed form.
  template <std::floating_point R>
  friend ppoly<R> to_ppoly(const uniform_cubic_spline<R>& s);

 private:
  // u[begin, end) into out (indices into both; errors name them), one thread.
  void eval_range(const Real* u, std::size_t begin, std::size_t end, Real* out, unsigned d,
                  boundary policy) const {
    grid().range(u, begin, end, out, d, domain(), policy, cols_);  // at the dispatcher's level
  }

  /// Checks the inputs and solves for the coefficients (detail::uniform_cubic_solver).
  void build(std::span<const Real> y, const cubic_end<Real>& left, const cubic_end<Real>& right,
             bool hi_known = false) {
    using K = cubic_end_kind;
    const std::size_t n = n_, C = cols_;
    if ((left.kind == K::periodic) != (right.kind == K::periodic))
      throw invalid_input("periodic end condition at one end only: give it at both");
    const bool nak = left.kind == K::not_a_knot || right.kind == K::not_a_knot;
    const std::size_t need = left.kind == K::periodic ? 3 : 2;
    if (n < need)
      throw invalid_input(detail::cat("uniform_cubic_spline: ", n, n == 1 ? " sample" : " samples",
                                      " given; these end conditions need at least ", need));
    if (!hi_known) {
      hi_ = x0_ + static_cast<Real>(n - 1) * h_;
      if (!detail::is_finite(hi_))
        throw invalid_input(detail::cat("x0 + (n - 1) h = ", hi_, " is not finite"));
    }
    inv_h_ = Real(1) / h_;
    if (!detail::is_finite(inv_h_))
      throw invalid_input(detail::cat("h = ", h_, " is too small: 1 / h is not finite"));
    {
      // How far t = (u - x0) / h, as the kernels compute it, lies from k at the grid point
      // u = x0 + k h (breakpoints()) or from n - 1 at hi: the roundings of k h, of the sum and
      // of u - x0 are each at most eps/2 of M = max(|x0|, |hi|) + (n - 1) h, 1 / h and the
      // product add eps/2 of t each, and hi may be off x0 + (n - 1) h (the constructor from
      // abscissas). A factor of 8 above that: the kernels test a point for being a grid point
      // only when its local f is within near_ of 0 or 1 (a superset, so a cheap prefilter).
      const Real eps = std::numeric_limits<Real>::epsilon();
      const Real nm = static_cast<Real>(n - 1);
      const Real M = std::max(std::fabs(x0_), std::fabs(hi_)) + nm * h_;
      near_ = Real(8) * (eps * (M * inv_h_ + nm) + std::fabs(hi_ - (x0_ + nm * h_)) * inv_h_);
    }
    detail::require_end_value(left, C, "left");
    detail::require_end_value(right, C, "right");
    detail::require_finite(y, "y");
    coef_.resize((n + 2) * C);
    y_.resize(n * C);
    std::copy(y.begin(), y.end(), y_.begin());
    if (left.kind == K::periodic) {
      for (std::size_t c = 0; c < C; ++c)
        if (!(y[c] == y[(n - 1) * C + c]))
          throw invalid_input(detail::cat("periodic: y[0] = ", y[c], " but y[", n - 1,
                                          "] = ", y[(n - 1) * C + c], " (column ", c, ")"));
      solver().build_periodic(y);
      return;
    }
    if (nak && n < 4) {
      solver().build_from_ppoly(y, left,
                                right);  // a line or a parabola: cubic_spline's special cases
      return;
    }
    for (std::size_t c = 0; c < C; ++c) solver().build_column(y, c, left, right);
  }
  /// The evaluation kernels and the solvers (detail/uniform_cubic_spline.hpp) on this grid.
  [[nodiscard]] detail::uniform_cubic_eval<Real> grid() const noexcept {
    return {x0_, inv_h_, n_, coef_.data(), h_, hi_, y_.data(), near_};
  }
  [[nodiscard]] detail::uniform_cubic_solver<Real> solver() noexcept {
    return {x0_, h_, hi_, n_, cols_, coef_};
  }

  Real x0_ = Real(0), h_ = Real(1), inv_h_ = Real(1), hi_ = Real(0), near_ = Real(1);
  std::size_t n_ = 0, cols_ = 1;
  detail::uninit_vector<Real> coef_;  // every value written by build
  detail::uninit_vector<Real> y_;     // the samples, returned exactly at the grid points
};

// Conversions (friends of the class, declared there: found by qualified lookup too).
template <std::floating_point Real>
[[nodiscard]] bspline<Real> to_bspline(const uniform_cubic_spline<Real>& s) {
  std::vector<Real> knots(s.n_ + 6);
  for (std::size_t j = 0; j < knots.size(); ++j)
    knots[j] = s.x0_ + (static_cast<Real>(j) - Real(3)) * s.h_;
  knots[s.n_ + 2] = s.hi_;  // the domain's end exactly (from abscissas: not x0 + (n-1) h)
  return bspline<Real>(3, std::move(knots), std::vector<Real>(s.coef_.begin(), s.coef_.end()),
                       s.cols_);
}

template <std::floating_point Real>
[[nodiscard]] ppoly<Real> to_ppoly(const uniform_cubic_spline<Real>& s) {
  // locals without the members' trailing _ (Clang's -Wshadow counts a friend's locals)
  const std::size_t n = s.n_, cols = s.cols_;
  const Real x0 = s.x0_, h = s.h_, hi = s.hi_;
  const auto& coef = s.coef_;
  std::vector<Real> x(n), a((n - 1) * 4 * cols);
  for (std::size_t k = 0; k < n; ++k) x[k] = x0 + static_cast<Real>(k) * h;
  x[n - 1] = hi;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    // the local variable is s = u - x_k, f = s / h
    const Real hk = h;
    for (std::size_t c = 0; c < cols; ++c) {
      const Real* p = coef.data() + k * cols + c;
      const Real p0 = p[0], p1 = p[cols], p2 = p[2 * cols], p3 = p[3 * cols];
      Real* r = a.data() + k * 4 * cols + c;
      r[0] = s.y_[k * cols + c];  // the sample itself: (p0 + 4 p1 + p2) / 6 is it to rounding
      r[cols] = (p2 - p0) / (Real(2) * hk);
      r[2 * cols] = (p0 - Real(2) * p1 + p2) / (Real(2) * hk * hk);
      r[3 * cols] = (p3 - p0 + Real(3) * (p1 - p2)) / (Real(6) * hk * hk * hk);
    }
  }
  ppoly<Real> p(std::move(x), std::move(a), 4, cols);
  // the last sample as the interpolants' end expansion's constant term (detail/ppoly.hpp)
  detail::pin_last_key(p, std::span<const Real>(s.y_.data() + (n - 1) * cols, cols));
  return p;
}

}  // namespace splinekit
