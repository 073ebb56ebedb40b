// SPDX-License-Identifier: MIT
#pragma once
// nurbs<Real>: a rational B-spline curve, C(u) = sum w_i P_i B_i(u) / sum w_i B_i(u). Every
// operation runs the B-spline algorithm on the homogeneous curve (w P, w) and projects, so
// insertion, splitting, extraction and elevation are exact; conics such as the circle are
// represented exactly.

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/knots.hpp>
#include <type_traits>
#include <utility>
#include <vector>

namespace splinekit {

/// The highest derivative order of a rational curve (nurbs::derivative, derivatives and
/// batch_evaluator). Unlike a B-spline's, a rational curve's derivatives do not vanish above
/// the degree, and the quotient rule costs O(k^2 dim) with k + 1 points of scratch: an order
/// beyond this bound is invalid_input rather than a giant allocation (K11). The binomials
/// C(k, i) of the quotient rule leave double near k = 1030.
inline constexpr int max_rational_derivative_order = 1000;

namespace detail {
inline void check_rational_order(int n) {
  if (n < 0) throw invalid_input(cat("derivative order = ", n, " must be >= 0"));
  if (n > max_rational_derivative_order)
    throw invalid_input(cat("derivative order = ", n,
                            " of a rational curve exceeds max_rational_derivative_order = ",
                            max_rational_derivative_order));
}
}  // namespace detail

/// A NURBS curve: a B-spline with a positive weight per control point.
///
/// Guarantees: with all weights equal it is the B-spline with the same knots and points;
/// inside the convex hull of the active control points; invariant under projective maps of
/// the homogeneous points. Evaluation O(p^2 dim).
/// @throws invalid_input  as bspline, and for a weight that is not finite and positive or a
///         weight count that differs from the control point count.
/// @throws numerical_error  if extrapolation reaches a point where the weight sum is zero.
///
///     auto c = splinekit::nurbs<double>::circle({0, 0}, 2.0);  // exact circle, radius 2
///     auto p = c(0.125);                                       // on the circle
///
/// Reference: Piegl & Tiller, "The NURBS Book", 2nd ed., ch. 4 (A4.1, A4.2) and 7.
template <scalar Real>
class nurbs : public detail::form_verbs<nurbs<Real>, Real> {
  using verbs = detail::form_verbs<nurbs<Real>, Real>;

 public:
  using verbs::operator();
  using verbs::eval;

  nurbs(knot_vector<Real> knots, std::vector<Real> control_points, std::vector<Real> weights,
        std::size_t dim)
      : hom_(make_homogeneous(std::move(knots), control_points, weights, dim)),
        cp_(std::move(control_points)),
        w_(std::move(weights)),
        dim_(dim) {}
  nurbs(int degree, std::vector<Real> knots, std::vector<Real> control_points,
        std::vector<Real> weights, std::size_t dim)
      : nurbs(knot_vector<Real>(std::move(knots), degree), std::move(control_points),
              std::move(weights), dim) {}
  /// From the homogeneous curve (w x_1, ..., w x_d, w), dim + 1 coordinates per point.
  explicit nurbs(bspline<Real> homogeneous) : hom_(std::move(homogeneous)), dim_(hom_.dim() - 1) {
    if (hom_.dim() < 2) throw invalid_input("a homogeneous curve needs at least 2 coordinates");
    const std::size_t d = hom_.dim();
    for (std::size_t i = 0; i < hom_.size(); ++i) {
      const Real w = hom_.control_points()[i * d + dim_];
      if (!(w > Real(0)))
        throw invalid_input(detail::cat("weights[", i, "] = ", w, " must be positive"));
      w_.push_back(w);
      for (std::size_t c = 0; c < dim_; ++c) cp_.push_back(hom_.control_points()[i * d + c] / w);
    }
  }

  /// The full circle of radius r about `center` (2-D) from 9 control points and knots
  /// {0,0,0,1/4,1/4,1/2,1/2,3/4,3/4,1,1,1}; weights 1 and sqrt(2)/2. Exact up to rounding of
  /// sqrt(2)/2; u = 0 at (cx + r, cy), counter-clockwise.
  // A member template, so that an explicit instantiation of nurbs<rational> skips it (Clang 14
  // instantiates constrained non-template members regardless of [temp.explicit]/10).
  template <class R = Real>
  requires std::floating_point<R> && std::same_as<R, Real>
  [[nodiscard]] static nurbs circle(std::array<std::type_identity_t<R>, 2> center,
                                    std::type_identity_t<R> r) {
    if (!(r > Real(0)) || !std::isfinite(r))
      throw invalid_input(detail::cat("radius = ", r, " must be positive and finite"));
    const Real h = std::numbers::sqrt2_v<Real> / 2;
    const Real xs[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1}, ys[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
    std::vector<Real> cp, w;
    for (int i = 0; i < 9; ++i) {
      cp.push_back(center[0] + r * xs[i]);
      cp.push_back(center[1] + r * ys[i]);
      w.push_back(i % 2 == 1 ? h : Real(1));
    }
    const Real q = Real(0.25), half = Real(0.5), tq = Real(0.75);
    return nurbs(2, {0, 0, 0, q, q, half, half, tq, tq, 1, 1, 1}, std::move(cp), std::move(w), 2);
  }

  [[nodiscard]] int degree() const noexcept { return hom_.degree(); }
  [[nodiscard]] std::size_t dim() const noexcept { return dim_; }
  [[nodiscard]] std::size_t size() const noexcept { return hom_.size(); }
  [[nodiscard]] const knot_vector<Real>& knots() const& noexcept { return hom_.knots(); }
  /// On a temporary the knots are moved out (a reference would dangle).
  [[nodiscard]] knot_vector<Real> knots() && noexcept { return std::move(hom_).knots(); }
  /// The distinct knot values inside the domain, ends included.
  [[nodiscard]] std::vector<Real> breakpoints() const { return hom_.breakpoints(); }
  [[nodiscard]] std::span<const Real> control_points() const noexcept { return cp_; }
  [[nodiscard]] std::span<const Real> weights() const noexcept { return w_; }
  [[nodiscard]] interval<Real> domain() const noexcept { return hom_.domain(); }
  /// The homogeneous B-spline (w P, w) in dim + 1 dimensions.
  [[nodiscard]] const bspline<Real>& homogeneous() const& noexcept { return hom_; }
  /// On a temporary the homogeneous curve is moved out (a reference would dangle).
  [[nodiscard]] bspline<Real> homogeneous() && noexcept { return std::move(hom_); }

  /// The k-th derivative (k = 0: the point) at u into out[0..dim). No allocation after the
  /// first call on a thread (thread-local scratch).
  /// @throws invalid_input  k < 0 or k > max_rational_derivative_order, out too small
  /// @throws numerical_error  a derivative overflows
  void eval(Real u, std::span<Real> out, int k = 0, boundary b = boundary::error) const {
    detail::check_rational_order(k);
    detail::require_output(out, 1, dim_);
    if (k == 0) {
      thread_local std::vector<Real> h;
      h.resize(dim_ + 1);
      hom_.eval(u, h, 0, b);
      const Real w = check_weight(h[dim_], u);
      for (std::size_t c = 0; c < dim_; ++c) out[c] = h[c] / w;
      return;
    }
    thread_local std::vector<Real> all;
    all.resize((static_cast<std::size_t>(k) + 1) * dim_);
    derivatives(u, k, all, b);
    std::copy(all.end() - static_cast<std::ptrdiff_t>(dim_), all.end(), out.begin());
  }

  /// C(u) and its derivatives up to order n into out[k*dim + c] (A4.2: from the homogeneous
  /// derivatives by the quotient rule, C^(k) = (A^(k) - sum_i C(k,i) w^(i) C^(k-i)) / w).
  /// @throws invalid_input  n < 0 or n > max_rational_derivative_order.
  /// @throws numerical_error  a derivative overflows (they grow like k! r^-k).
  void derivatives(Real u, int n, std::span<Real> out, boundary b = boundary::error) const {
    detail::check_rational_order(n);
    const std::size_t d = dim_ + 1, nn = static_cast<std::size_t>(n);
    detail::require_output(out, nn + 1, dim_);
    thread_local std::vector<Real> h;
    h.resize((nn + 1) * d);
    hom_.derivatives(u, n, h, b);
    const Real w0 = check_weight(h[dim_], u);
    for (std::size_t k = 0; k <= nn; ++k) {
      for (std::size_t c = 0; c < dim_; ++c) {
        Real v = h[k * d + c];
        Real binom(1);
        for (std::size_t i = 1; i <= k; ++i) {
          binom = binom * detail::from_int<Real>(k + 1 - i) / detail::from_int<Real>(i);
          v -= binom * h[i * d + dim_] * out[(k - i) * dim_ + c];
        }
        out[k * dim_ + c] = v / w0;
        if (!detail::is_finite(out[k * dim_ + c]))  // a rational curve's derivatives grow like k!
          throw numerical_error(detail::cat("derivative of order ", k, " at u = ", u,
                                            " overflows (component ", c, ")"));
      }
    }
  }
  [[nodiscard]] nurbs insert_knot(Real u, std::size_t times = 1) const {
    return nurbs(hom_.insert_knot(u, times));
  }
  [[nodiscard]] nurbs refine(std::vector<Real> knots) const {
    return nurbs(hom_.refine(std::move(knots)));
  }
  [[nodiscard]] std::pair<nurbs, nurbs> split(Real u) const {
    auto [l, r] = hom_.split(u);
    return {nurbs(std::move(l)), nurbs(std::move(r))};
  }
  /// @throws invalid_input  if degree() + times exceeds max_elevated_degree_for<Real>()
  ///         (knots.hpp: 1000, float 120).
  [[nodiscard]] nurbs elevate(std::size_t times = 1) const { return nurbs(hom_.elevate(times)); }
  /// Knot removal on the homogeneous curve; the tolerance applies to homogeneous points
  /// (for a bound on the curve, divide by (1 + max |P|) / min w: The NURBS Book, eq. 5.30).
  [[nodiscard]] removal_result<nurbs> remove_knot(Real u, std::size_t times, Real tolerance) const {
    auto r = hom_.remove_knot(u, times, tolerance);
    return {nurbs(std::move(r.curve)), r.removed};
  }
  /// The rational Bézier segments, one per non-empty knot span: Cartesian control points and
  /// their weights.
  [[nodiscard]] std::vector<bezier_piece<Real>> bezier_segments() const {
    auto out = hom_.bezier_segments();
    for (auto& piece : out) {
      const std::vector<Real> hom = std::move(piece.control_points);
      const std::size_t n = hom.size() / (dim_ + 1);
      piece.dim = dim_;
      piece.control_points.resize(n * dim_);
      piece.weights.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const Real w = hom[i * (dim_ + 1) + dim_];
        piece.weights[i] = w;
        for (std::size_t c = 0; c < dim_; ++c)
          piece.control_points[i * dim_ + c] = hom[i * (dim_ + 1) + c] / w;
      }
    }
    return out;
  }

 private:
  static bspline<Real> make_homogeneous(knot_vector<Real> knots, const std::vector<Real>& cp,
                                        const std::vector<Real>& w, std::size_t dim) {
    const std::size_t n =
        detail::require_points(std::span<const Real>(cp), dim, "control_points", 0);
    if (w.size() != n)
      throw invalid_input(
          detail::cat("weights has ", w.size(), " values for ", n, " control points"));
    detail::require_positive(std::span<const Real>(w), "weights");
    std::vector<Real> h;
    h.reserve(w.size() * (dim + 1));
    for (std::size_t i = 0; i < w.size(); ++i) {
      for (std::size_t c = 0; c < dim; ++c) h.push_back(w[i] * cp[i * dim + c]);
      h.push_back(w[i]);
    }
    return bspline<Real>(std::move(knots), std::move(h), dim + 1);
  }

  [[nodiscard]] static Real check_weight(const Real& w, const Real& u) {
    if (!(w > Real(0)))
      throw numerical_error(detail::cat("the weight sum at u = ", u, " is ", w,
                                        " (extrapolated too far from the domain)"));
    return w;
  }

  bspline<Real> hom_;
  std::vector<Real> cp_;
  std::vector<Real> w_;
  std::size_t dim_;
};

}  // namespace splinekit
