// SPDX-License-Identifier: MIT
#pragma once
// bspline<Real>: a B-spline curve of any degree in any dimension — the B-spline form every
// approximating family ends up in. De Boor evaluation, derivatives of any order, knot
// insertion and refinement, splitting, Bézier extraction, degree elevation, knot removal,
// closed (periodic) curves.

#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/bezier_piece.hpp>
#include <splinekit/detail/bspline_algorithms.hpp>
#include <splinekit/detail/form_verbs.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/point.hpp>
#include <splinekit/scalar.hpp>
#include <utility>
#include <vector>

namespace splinekit {

template <scalar Real>
class bezier;

/// Result of bspline::remove_knot: the curve and how many times the knot was removed.
template <class Curve>
struct removal_result {
  Curve curve;
  std::size_t removed;
};

/// A B-spline curve C(u) = sum_i P_i B_{i,p}(u) with control points in `dim` dimensions.
///
/// Guarantees: C^{p-k} at a knot of multiplicity k; lies in the convex hull of the p + 1
/// active control points; affine invariant; with clamped knots it starts at the first and
/// ends exactly at the last control point. Exact for exact Real.
/// Evaluation O(p^2 dim + log n); no allocation in eval(u, out) beyond a reused scratch.
/// @throws invalid_input  bad knots (see knot_vector), a control-point count that does not
///         match the knots, a non-finite coordinate, dim == 0.
/// @throws out_of_domain  evaluation outside domain() with boundary::error, or a NaN u.
///
///     std::vector<std::array<double, 2>> p{{0, 0}, {1, 2}, {3, 2}, {4, 0}};
///     splinekit::bspline<double> c(splinekit::knot_vector<double>::clamped(4, 3), p);
///     auto mid = c(0.5);  // {2, 1.5}
///
/// Reference: Piegl & Tiller, "The NURBS Book", 2nd ed., ch. 2–5.
template <scalar Real>
class bspline : public detail::form_verbs<bspline<Real>, Real> {
  using verbs = detail::form_verbs<bspline<Real>, Real>;

 public:
  using verbs::operator();
  using verbs::eval;

  /// Flat control points: `dim` values per point, point i at [i*dim, (i+1)*dim).
  bspline(knot_vector<Real> knots, std::vector<Real> control_points, std::size_t dim)
      : t_(std::move(knots)), cp_(std::move(control_points)), dim_(dim) {
    validate();
  }
  bspline(int degree, std::vector<Real> knots, std::vector<Real> control_points, std::size_t dim)
      : bspline(knot_vector<Real>(std::move(knots), degree), std::move(control_points), dim) {}
  /// Control points of any point_like type (std::array<Real, N> or a user type).
  template <point_range R>
  bspline(knot_vector<Real> knots, const R& points)
      : bspline(std::move(knots), detail::flatten<Real>(points),
                point_traits<std::ranges::range_value_t<R>>::dim) {}

  /// A closed curve of degree p through the control polygon P_0..P_{m-1}, P_0: periodic
  /// uniform knots on [a, b] and the first p points repeated at the end, so the curve is
  /// C^{p-1} everywhere, including where it closes. Needs m >= max(2, p) points.
  [[nodiscard]] static bspline closed(int degree, std::vector<Real> control_points, std::size_t dim,
                                      Real a = Real(0), Real b = Real(1)) {
    const std::size_t m =
        detail::require_points(std::span<const Real>(control_points), dim, "control_points", 0);
    auto t = knot_vector<Real>::periodic(m, degree, a, b);
    for (std::size_t i = 0; i < static_cast<std::size_t>(degree) * dim; ++i)
      control_points.push_back(control_points[i]);
    bspline c(std::move(t), std::move(control_points), dim);
    c.closed_ = true;
    return c;
  }

  [[nodiscard]] int degree() const noexcept { return t_.degree(); }
  [[nodiscard]] std::size_t dim() const noexcept { return dim_; }
  /// Number of control points.
  [[nodiscard]] std::size_t size() const noexcept { return cp_.size() / dim_; }
  [[nodiscard]] const knot_vector<Real>& knots() const& noexcept { return t_; }
  /// On a temporary the knots are moved out (a reference would dangle).
  [[nodiscard]] knot_vector<Real> knots() && noexcept { return std::move(t_); }
  /// The distinct knot values inside the domain, ends included: where the pieces meet.
  [[nodiscard]] std::vector<Real> breakpoints() const { return t_.breakpoints(); }
  /// All control points, flat (dim values each).
  [[nodiscard]] std::span<const Real> control_points() const noexcept { return cp_; }
  [[nodiscard]] std::span<const Real> control_point(std::size_t i) const {
    return std::span<const Real>(cp_).subspan(i * dim_, dim_);
  }
  [[nodiscard]] interval<Real> domain() const noexcept { return t_.domain(); }
  /// True for curves made by closed(): the last `degree` control points repeat the first.
  [[nodiscard]] bool is_closed() const noexcept { return closed_; }

  /// The k-th derivative C^(k)(u) (k = 0: the point) into out[0..dim); zero for k above the
  /// degree, without work proportional to k. No allocation after the first call on a thread
  /// (a thread-local scratch). At a knot the right-hand limit (the left one at the end of
  /// the domain).
  void eval(Real u, std::span<Real> out, int k = 0, boundary b = boundary::error) const {
    const std::size_t m = detail::derivative_order(k);
    detail::require_output(out, 1, dim_);
    u = detail::resolve_parameter(u, domain(), b);
    if (m == 0) {
      thread_local std::vector<Real> work;
      detail::de_boor(t_, std::span<const Real>(cp_), dim_, t_.find_span(u), u, out, work);
    } else if (m > static_cast<std::size_t>(degree())) {
      std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(dim_), Real(0));
    } else {
      thread_local std::vector<Real> all;
      all.resize((m + 1) * dim_);
      derivatives_at(u, m, all);
      std::copy(all.end() - static_cast<std::ptrdiff_t>(dim_), all.end(), out.begin());
    }
  }

  /// C(u), C'(u), ..., C^(n)(u) into out[k*dim + c] (out has (n + 1) * dim values). Derivatives
  /// above the degree are zero. At a knot the right-hand limit is returned (the left one at
  /// the end of the domain).
  void derivatives(Real u, int n, std::span<Real> out, boundary b = boundary::error) const {
    const std::size_t nn = detail::derivative_order(n);
    detail::require_output(out, nn + 1, dim_);
    u = detail::resolve_parameter(u, domain(), b);
    derivatives_at(u, nn, out);
    // order 0 by de Boor, as s(u) and derivative(u, 0) compute it: the same bits everywhere
    thread_local std::vector<Real> work;
    detail::de_boor(t_, std::span<const Real>(cp_), dim_, t_.find_span(u), u, out.first(dim_),
                    work);
  }

  /// The derivative as a curve of degree p - 1 on the knots without their first and last
  /// entry (The NURBS Book, eq. 3.8); a degree-0 curve gives the zero curve of degree 0.
  [[nodiscard]] bspline derivative_curve(int order = 1) const {
    const std::size_t m = detail::derivative_order(order);
    bspline c = *this;
    for (std::size_t k = 0; k < m; ++k) c = c.first_derivative_curve();
    return c;
  }

  /// The same curve with u inserted `times` times (Boehm). u must lie in the domain and
  /// its multiplicity stay <= degree + 1 (checked before anything is allocated, so a huge
  /// count is an invalid_input, not an allocation failure).
  [[nodiscard]] bspline insert_knot(Real u, std::size_t times = 1) const {
    check_insertion(u, times);
    return refine(std::vector<Real>(times, u));
  }

  /// The same curve with all of `knots` (any order, repeats allowed) inserted at once.
  [[nodiscard]] bspline refine(std::vector<Real> knots) const {
    std::sort(knots.begin(), knots.end());
    for (std::size_t i = 0; i < knots.size();) {  // check multiplicities before the work
      std::size_t j = i;
      while (j < knots.size() && knots[j] == knots[i]) ++j;
      check_insertion(knots[i], j - i);
      i = j;
    }
    knot_vector<Real> t = t_;
    auto q = detail::refine(t, std::span<const Real>(cp_), dim_, std::span<const Real>(knots));
    bspline c(std::move(t), std::move(q), dim_);
    c.closed_ = closed_;
    return c;
  }

  /// Two curves, on [lo, u] and [u, hi], that together are this curve (u strictly inside).
  [[nodiscard]] std::pair<bspline, bspline> split(Real u) const {
    const auto d = domain();
    if (!(d.lo < u && u < d.hi))
      throw invalid_input(detail::cat("split parameter u = ", u, " must lie strictly inside (",
                                      d.lo, ", ", d.hi, ")"));
    const auto p = static_cast<std::size_t>(degree());
    const std::size_t have = t_.multiplicity(u);
    const bspline r = have >= p + 1 ? *this : insert_knot(u, p + 1 - have);
    const auto& t = r.knots();
    const auto tv = t.values();
    const auto first_u = static_cast<std::size_t>(std::lower_bound(tv.begin(), tv.end(), u) -
                                                  tv.begin());  // first index of u
    // Left: knots [0, first_u + p], control points [0, first_u); right: from first_u.
    std::vector<Real> lk(tv.begin(), tv.begin() + static_cast<std::ptrdiff_t>(first_u + p + 1));
    std::vector<Real> rk(tv.begin() + static_cast<std::ptrdiff_t>(first_u), tv.end());
    const auto cp = r.control_points();
    std::vector<Real> lc(cp.begin(), cp.begin() + static_cast<std::ptrdiff_t>(first_u * dim_));
    std::vector<Real> rc(cp.begin() + static_cast<std::ptrdiff_t>(first_u * dim_), cp.end());
    return {bspline(degree(), std::move(lk), std::move(lc), dim_),
            bspline(degree(), std::move(rk), std::move(rc), dim_)};
  }

  /// The Bézier segments of the curve over its domain, one per non-empty knot span, in order,
  /// each with its parameter interval (the segment's own parameter runs over [0, 1]).
  [[nodiscard]] std::vector<bezier_piece<Real>> bezier_segments() const {
    const auto p = static_cast<std::size_t>(degree());
    const bspline r = bezier_refined();
    std::vector<bezier_piece<Real>> out;
    const auto& t = r.knots();
    const auto cp = r.control_points();
    const auto d = domain();
    for (std::size_t k = p; k + 1 < t.size() - p; ++k) {
      if (!(t[k] < t[k + 1]) || t[k] < d.lo || t[k + 1] > d.hi) continue;
      out.push_back({{t[k], t[k + 1]},
                     dim_,
                     std::vector<Real>(cp.begin() + static_cast<std::ptrdiff_t>((k - p) * dim_),
                                       cp.begin() + static_cast<std::ptrdiff_t>((k + 1) * dim_)),
                     {}});
    }
    return out;
  }

  /// The same curve, degree raised by `times`: each knot's multiplicity rises by `times`, so
  /// the continuity at every knot is kept. Knots outside the domain are dropped: the result
  /// is clamped at the domain's ends. (Bézier extraction, elevation, knot removal:
  /// The NURBS Book, sec. 5.5.)
  /// @throws invalid_input  if degree() + times exceeds max_elevated_degree_for<Real>()
  ///         (knots.hpp: 1000, float 120).
  [[nodiscard]] bspline elevate(std::size_t times = 1) const {
    if (times == 0) return *this;
    const auto p = static_cast<std::size_t>(degree());
    detail::check_elevation<Real>(p, times);
    const std::size_t q = p + times;
    const auto segments = bezier_segments();
    std::vector<Real> knots, cp;
    for (std::size_t i = 0; i <= q; ++i) knots.push_back(segments.front().range.lo);
    for (std::size_t s = 0; s < segments.size(); ++s) {
      auto e =
          detail::elevate_bezier(std::span<const Real>(segments[s].control_points), dim_, p, times);
      const bool joined =
          s > 0 && std::equal(e.begin(), e.begin() + static_cast<std::ptrdiff_t>(dim_),
                              cp.end() - static_cast<std::ptrdiff_t>(dim_));
      const bool jump = s > 0 && t_.multiplicity(segments[s].range.lo) >= p + 1;
      if (s > 0) {
        for (std::size_t i = 0; i < (jump ? q + 1 : q); ++i) knots.push_back(segments[s].range.lo);
      }
      const std::size_t skip = (s > 0 && !jump && joined) ? 1 : 0;
      if (s > 0 && !jump && !joined) cp.resize(cp.size() - dim_);  // rounding: keep the new one
      cp.insert(cp.end(), e.begin() + static_cast<std::ptrdiff_t>(skip * dim_), e.end());
    }
    for (std::size_t i = 0; i <= q; ++i) knots.push_back(segments.back().range.hi);
    // Bring each interior knot down to its original multiplicity + times (exact removal),
    // in one O(n q^2) pass.
    std::vector<Real> us;
    std::vector<std::size_t> want;
    for (std::size_t s = 1; s < segments.size(); ++s) {
      us.push_back(segments[s].range.lo);
      want.push_back(std::min(t_.multiplicity(us.back()) + times, q + 1));
    }
    detail::remove_knots_in_windows(knots, cp, dim_, static_cast<int>(q), std::span<const Real>(us),
                                    std::span<const std::size_t>(want));
    return bspline(knot_vector<Real>(std::move(knots), static_cast<int>(q)), std::move(cp), dim_);
  }

  /// Removes the interior knot u up to `times` times, as long as the curve moves by at most
  /// `tolerance` (0 for exact arithmetic; in floating point a small multiple of the data's
  /// scale times epsilon). Reports how many removals succeeded (possibly 0).
  /// @throws invalid_input  if u is not an interior knot, `times` exceeds its multiplicity,
  ///         or the tolerance is negative or NaN.
  [[nodiscard]] removal_result<bspline> remove_knot(Real u, std::size_t times,
                                                    Real tolerance) const {
    const auto d = domain();
    const std::size_t have = t_.multiplicity(u);
    if (!(d.lo < u && u < d.hi) || have == 0)
      throw invalid_input(detail::cat("u = ", u, " is not an interior knot of the domain (", d.lo,
                                      ", ", d.hi, ")"));
    if (times > have)
      throw invalid_input(detail::cat("times = ", times, " exceeds the multiplicity ", have,
                                      " of the knot u = ", u, " to remove"));
    if (!(tolerance >= Real(0)) || !detail::is_finite(tolerance))
      throw invalid_input(detail::cat("tolerance = ", tolerance, " must be finite and >= 0"));
    knot_vector<Real> t = t_;
    std::vector<Real> cp = cp_;
    const std::size_t removed = detail::remove_knot(t, cp, dim_, u, times, tolerance, false);
    return {bspline(std::move(t), std::move(cp), dim_), removed};
  }

  /// The curve with every breakpoint inside the domain (and both domain ends) raised to
  /// multiplicity p: control points then come in Bézier groups.
  [[nodiscard]] bspline bezier_refined() const {
    const auto p = static_cast<std::size_t>(degree());
    std::vector<Real> extra;
    for (const auto& x : t_.breakpoints()) {
      const std::size_t have = t_.multiplicity(x);
      for (std::size_t i = have; i < p; ++i) extra.push_back(x);
    }
    return refine(std::move(extra));
  }

 private:
  // Derivatives 0..n at a resolved u (the scratch for the basis derivatives is thread-local).
  void derivatives_at(const Real& u, std::size_t n, std::span<Real> out) const {
    const std::size_t k = t_.find_span(u);
    const auto p = static_cast<std::size_t>(degree());
    const std::size_t w = p + 1;
    // Orders above p are zero: scratch for orders 0..min(n, p) only (K5).
    const std::size_t top = std::min(n, p);
    thread_local std::vector<Real> ders;
    ders.resize((top + 1) * w);
    basis_derivatives(t_, k, u, static_cast<int>(top), std::span<Real>(ders));
    for (std::size_t d = 0; d <= top; ++d)
      for (std::size_t c = 0; c < dim_; ++c) {
        Real s(0);
        for (std::size_t j = 0; j <= p; ++j) s += ders[d * w + j] * cp_[(k - p + j) * dim_ + c];
        out[d * dim_ + c] = s;
      }
    std::fill(out.begin() + static_cast<std::ptrdiff_t>((top + 1) * dim_),
              out.begin() + static_cast<std::ptrdiff_t>((n + 1) * dim_), Real(0));
  }

  void validate() {
    (void)detail::require_points(std::span<const Real>(cp_), dim_, "control_points", 0);
    if (size() != t_.count())
      throw invalid_input(detail::cat(t_.size(), " knots of degree ", degree(), " need ",
                                      t_.count(), " control points, got ", size()));
  }

  // u inside the domain, and its multiplicity after `times` insertions <= degree + 1 (without
  // computing a sum that could wrap around).
  void check_insertion(const Real& u, std::size_t times) const {
    const auto d = domain();
    if (!d.contains(u))
      throw invalid_input(
          detail::cat("knot to insert ", u, " is outside the domain [", d.lo, ", ", d.hi, "]"));
    const std::size_t have = t_.multiplicity(u), most = static_cast<std::size_t>(degree()) + 1;
    if (times > most - have) throw invalid_input(detail::insertion_message(u, times, have, most));
  }

  [[nodiscard]] bspline first_derivative_curve() const {
    const auto p = static_cast<std::size_t>(degree());
    const auto tv = t_.values();
    if (p == 0) return bspline(t_, std::vector<Real>(cp_.size(), Real(0)), dim_);
    const std::size_t n = size();
    std::vector<Real> q((n - 1) * dim_);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const Real den = tv[i + p + 1] - tv[i + 1];
      for (std::size_t c = 0; c < dim_; ++c)
        q[i * dim_ + c] =
            den == Real(0)  // 0/0 := 0: that basis function is identically zero
                ? Real(0)
                : detail::from_int<Real>(p) * (cp_[(i + 1) * dim_ + c] - cp_[i * dim_ + c]) / den;
    }
    std::vector<Real> k(tv.begin() + 1, tv.end() - 1);
    // Where t_{i+1} = ... = t_{i+p+1} (a knot of multiplicity p + 1, where the curve may jump)
    // the derivative's basis function i is identically zero: drop it and one copy of the knot,
    // so the derivative's knots keep multiplicity <= its degree + 1.
    for (std::size_t i = n - 1; i-- > 0;) {
      if (tv[i + p + 1] != tv[i + 1]) continue;
      k.erase(k.begin() + static_cast<std::ptrdiff_t>(i));
      q.erase(q.begin() + static_cast<std::ptrdiff_t>(i * dim_),
              q.begin() + static_cast<std::ptrdiff_t>((i + 1) * dim_));
    }
    return bspline(static_cast<int>(p - 1), std::move(k), std::move(q), dim_);
  }

  knot_vector<Real> t_;
  std::vector<Real> cp_;
  std::size_t dim_;
  bool closed_ = false;
};

}  // namespace splinekit
