// SPDX-License-Identifier: MIT
#pragma once
// knot_vector<Real>: a validated, non-decreasing knot sequence together with the degree it
// serves; its domain [t_p, t_n], multiplicities, and the span lookup every B-spline
// algorithm starts from. Constructors for uniform, clamped, averaged and periodic knots.

#include <algorithm>
#include <cstddef>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/knot_span.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/scalar.hpp>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace splinekit {

/// The largest degree that degree elevation (elevate() of bspline, nurbs and bezier) builds.
/// Above it the binomial weights C(q, i) of a degree-q elevation, computed in Real, overflow
/// double near q = 1020 (C(1020, 510) * 510 > DBL_MAX), and the work grows like q^2 per
/// segment. Constructors are not limited by it: their degree is bounded by the knots given.
inline constexpr std::size_t max_elevated_degree = 1000;

/// The largest degree elevation builds in Real: max_elevated_degree, but 120 for float,
/// whose range the binomial weights leave above degree 124 (C(125, 62) * 125 > FLT_MAX).
template <scalar Real>
[[nodiscard]] constexpr std::size_t max_elevated_degree_for() noexcept {
  return std::is_same_v<Real, float> ? std::size_t{120} : max_elevated_degree;
}

namespace detail {
/// An invalid_input unless degree p raised by `times` stays within
/// max_elevated_degree_for<Real>() (checked without forming p + times, which wraps around
/// for huge counts).
template <scalar Real>
void check_elevation(std::size_t p, std::size_t times) {
  constexpr std::size_t most = max_elevated_degree_for<Real>();
  if (p > most || times > most - p) {
    if constexpr (most == max_elevated_degree)
      throw invalid_input(
          cat("elevating degree ", p, " by times = ", times,
              " exceeds the largest elevated degree, max_elevated_degree = ", most));
    else
      throw invalid_input(cat("elevating degree ", p, " by times = ", times,
                              " exceeds the largest elevated degree in float, ", most,
                              " (max_elevated_degree_for<float>(): above it the binomial "
                              "weights of elevation overflow float; use double)"));
  }
}

/// "inserting knot u N time(s) exceeds ...: it has multiplicity H, so at most M more fit", for
/// a knot of multiplicity `have` and at most `most` = p + 1 (no sum have + times is formed: for
/// huge counts it wraps around or means nothing).
template <scalar Real>
[[nodiscard]] std::string insertion_message(const Real& u, std::size_t times, std::size_t have,
                                            std::size_t most) {
  return cat("inserting knot ", u, " ", times,
             " time(s) exceeds the largest multiplicity, degree + 1 = ", most,
             ": it has multiplicity ", have, ", so at most ", most - have,
             " more insertion(s) fit");
}
}  // namespace detail

/// A knot vector t_0 <= t_1 <= ... <= t_{n+p} for n control points of degree p.
///
/// Guarantees: finite, non-decreasing, a finite range t_last - t_0, n >= p + 1, no knot of
/// multiplicity above p + 1 (interior knots of multiplicity p + 1 are allowed: the curve may
/// jump there), and a non-empty domain [t_p, t_n]. Knots are compared exactly: no epsilon snapping.
/// Spans are half-open [t_k, t_{k+1}); at the right end of the domain the last non-empty
/// span is used, so clamped curves end at their last control point.
/// @throws invalid_input  naming the offending value and its index.
///
///     splinekit::knot_vector<double> t({0, 1, 2, 3, 4}, 1);   // domain [1, 3]
///     auto c = splinekit::knot_vector<double>::clamped(5, 3);  // [0,0,0,0,.5,1,1,1,1]
///
/// Reference: Piegl & Tiller, "The NURBS Book", 2nd ed., ch. 2.
template <scalar Real>
class knot_vector {
 public:
  /// Validates `knots` for degree `degree`; the control point count is knots.size() - degree - 1.
  knot_vector(std::vector<Real> knots, int degree) : t_(std::move(knots)), p_(degree) {
    validate();
  }

  /// `count + degree + 1` equally spaced knots start, start + step, ... (the scope text's
  /// [0,1,2,3,4] is uniform(3, 1)). The domain is [start + p*step, start + count*step].
  [[nodiscard]] static knot_vector uniform(std::size_t count, int degree, Real start = Real(0),
                                           Real step = Real(1)) {
    check_degree_and_count(count, degree);
    if (!(step > Real(0)) || !detail::is_finite(step))
      throw invalid_input(detail::cat("knot step = ", step, " must be positive and finite"));
    std::vector<Real> t(count + static_cast<std::size_t>(degree) + 1);
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = start + detail::from_int<Real>(i) * step;
    return knot_vector(std::move(t), degree);
  }

  /// Open uniform (clamped) knots on [a, b]: a and b repeated degree + 1 times, interior
  /// knots equally spaced, so the curve starts at its first and ends at its last control point.
  [[nodiscard]] static knot_vector clamped(std::size_t count, int degree, Real a = Real(0),
                                           Real b = Real(1)) {
    check_degree_and_count(count, degree);
    check_ends(a, b);
    const auto p = static_cast<std::size_t>(degree);
    const std::size_t segments = count - p;
    std::vector<Real> t;
    t.reserve(count + p + 1);
    for (std::size_t i = 0; i <= p; ++i) t.push_back(a);
    for (std::size_t j = 1; j < segments; ++j)
      t.push_back(a + (b - a) * detail::from_int<Real>(j) / detail::from_int<Real>(segments));
    for (std::size_t i = 0; i <= p; ++i) t.push_back(b);
    return knot_vector(std::move(t), degree);
  }

  /// Clamped knots averaged from interpolation parameters u_0 < ... < u_n (The NURBS Book,
  /// eq. 9.8): t_{j+p} = (u_j + ... + u_{j+p-1}) / p for j = 1..n-p. Degree 0 puts the knots
  /// at the midpoints between parameters.
  [[nodiscard]] static knot_vector averaging(std::span<const Real> params, int degree) {
    check_degree_and_count(params.size(), degree);
    detail::require_non_decreasing(params, "parameters");
    const auto p = static_cast<std::size_t>(degree);
    const std::size_t n = params.size() - 1;
    std::vector<Real> t;
    t.reserve(params.size() + p + 1);
    for (std::size_t i = 0; i <= p; ++i) t.push_back(params.front());
    if (p == 0) {
      for (std::size_t j = 1; j <= n; ++j) t.push_back((params[j - 1] + params[j]) / Real(2));
    } else {
      for (std::size_t j = 1; j + p <= n; ++j) {
        Real s(0);
        for (std::size_t i = j; i < j + p; ++i) s += params[i];
        t.push_back(s / detail::from_int<Real>(p));
      }
    }
    for (std::size_t i = 0; i <= p; ++i) t.push_back(params.back());
    return knot_vector(std::move(t), degree);
  }

  /// Knots for a closed (periodic) curve through `unique` distinct control points on [a, b]:
  /// uniform spacing h = (b - a) / unique, extended by degree knots on each side, for
  /// unique + degree control points whose last `degree` repeat the first (see bspline::closed).
  [[nodiscard]] static knot_vector periodic(std::size_t unique, int degree, Real a = Real(0),
                                            Real b = Real(1)) {
    if (degree < 0) throw invalid_input(detail::cat("degree = ", degree, " must be >= 0"));
    if (unique < 2 || unique < static_cast<std::size_t>(degree))
      throw invalid_input(detail::cat("a periodic knot vector of degree ", degree,
                                      " needs at least max(2, degree) points, got ", unique));
    check_ends(a, b);
    const auto p = static_cast<long long>(degree);
    const auto u = static_cast<long long>(unique);
    std::vector<Real> t;
    for (long long i = -p; i <= u + p; ++i)
      t.push_back(a + (b - a) * detail::from_int<Real>(i) / detail::from_int<Real>(u));
    t[static_cast<std::size_t>(p)] = a;  // exact ends even in floating point
    t[static_cast<std::size_t>(u + p)] = b;
    return knot_vector(std::move(t), degree);
  }

  [[nodiscard]] int degree() const noexcept { return p_; }
  [[nodiscard]] std::size_t size() const noexcept { return t_.size(); }
  /// Number of basis functions (control points): size() - degree() - 1.
  [[nodiscard]] std::size_t count() const noexcept { return t_.size() - deg() - 1; }
  [[nodiscard]] const Real& operator[](std::size_t i) const noexcept { return t_[i]; }
  [[nodiscard]] std::span<const Real> values() const noexcept { return t_; }
  [[nodiscard]] const std::vector<Real>& vector() const noexcept { return t_; }
  /// [t_p, t_n]: where the basis functions sum to one.
  [[nodiscard]] interval<Real> domain() const noexcept { return {t_[deg()], t_[count()]}; }

  /// How many knots equal u exactly (0 if u is not a knot).
  [[nodiscard]] std::size_t multiplicity(const Real& u) const {
    const auto r = std::equal_range(t_.begin(), t_.end(), u);
    return static_cast<std::size_t>(r.second - r.first);
  }

  /// True when the first and last p + 1 knots are equal (the curve interpolates its ends).
  [[nodiscard]] bool is_clamped() const noexcept {
    return multiplicity(t_.front()) == deg() + 1 && multiplicity(t_.back()) == deg() + 1;
  }

  /// Distinct knot values inside the domain, ends included (the curve's breakpoints).
  [[nodiscard]] std::vector<Real> breakpoints() const {
    std::vector<Real> b;
    const auto d = domain();
    for (const auto& x : t_)
      if (d.contains(x) && (b.empty() || b.back() != x)) b.push_back(x);
    return b;
  }

  /// The span k with t_k <= u < t_{k+1} and p <= k < n, always non-empty. At u = t_n the last
  /// non-empty span is returned; below or above the domain the first or last span (for
  /// extrapolation). Callers decide beforehand whether u may lie outside. O(log n).
  [[nodiscard]] std::size_t find_span(const Real& u) const {
    return detail::span_between(std::span<const Real>(t_), first_span_, last_span_, u);
  }

  /// The knot vector with u inserted `times` times.
  /// @throws invalid_input  if u is outside the domain or its multiplicity would exceed p + 1.
  [[nodiscard]] knot_vector inserted(const Real& u, std::size_t times = 1) const {
    // The domain check the contract promises (it was missing: a knot beyond the ends was
    // silently accepted and changed which knots bound the domain's spans).
    if (!domain().contains(u))
      throw invalid_input(detail::cat("knot to insert ", u, " is outside the domain [", domain().lo,
                                      ", ", domain().hi, "]"));
    // Checked before inserting, so a huge count is an invalid_input, not an allocation failure.
    const std::size_t have = multiplicity(u);
    if (times > deg() + 1 - have)
      throw invalid_input(detail::insertion_message(u, times, have, deg() + 1));
    std::vector<Real> t(t_);
    t.insert(std::upper_bound(t.begin(), t.end(), u), times, u);
    return knot_vector(std::move(t), p_);
  }

  friend bool operator==(const knot_vector& a, const knot_vector& b) {
    return a.p_ == b.p_ && a.t_ == b.t_;
  }

 private:
  [[nodiscard]] std::size_t deg() const noexcept { return static_cast<std::size_t>(p_); }

  static void check_degree_and_count(std::size_t count, int degree) {
    if (degree < 0) throw invalid_input(detail::cat("degree = ", degree, " must be >= 0"));
    if (count < static_cast<std::size_t>(degree) + 1)
      throw invalid_input(detail::cat("degree ", degree, " needs at least ", degree + 1,
                                      " control points, got ", count));
  }
  static void check_ends(const Real& a, const Real& b) {
    if (!detail::is_finite(a) || !detail::is_finite(b) || !(a < b))
      throw invalid_input(
          detail::cat("the interval [", a, ", ", b, "] must be finite with start < end"));
  }

  void validate() {
    if (p_ < 0) throw invalid_input(detail::cat("degree = ", p_, " must be >= 0"));
    detail::require_non_decreasing(std::span<const Real>(t_), "knots");
    const std::size_t p = deg();
    if (t_.size() < 2 * p + 2)
      throw invalid_input(detail::cat("degree ", p_, " needs at least ", 2 * p + 2,
                                      " knots (degree + 1 control points), got ", t_.size()));
    for (std::size_t i = 0; i < t_.size();) {
      std::size_t j = i;
      while (j < t_.size() && t_[j] == t_[i]) ++j;
      if (j - i > p + 1)
        throw invalid_input(detail::cat("knots[", i, "] = ", t_[i], " has multiplicity ", j - i,
                                        ", above degree + 1 = ", p + 1));
      i = j;
    }
    const std::size_t n = count();
    if (!(t_[p] < t_[n]))
      throw invalid_input(detail::cat("the domain [knots[", p, "], knots[", n, "]] = [", t_[p],
                                      ", ", t_[n], "] is empty"));
    // de Boor's and Cox-de Boor's ratios divide by differences of knots up to p + 1 apart;
    // a knot range beyond the largest finite value makes them inf / inf (K13).
    if (!detail::is_finite(Real(t_.back() - t_.front())))
      throw invalid_input(detail::cat("the knot range knots[0] = ", t_.front(), " to knots[",
                                      t_.size() - 1, "] = ", t_.back(),
                                      " is wider than the largest finite value"));
    first_span_ = detail::first_nonempty_from(std::span<const Real>(t_), p);
    last_span_ = detail::last_nonempty_to(std::span<const Real>(t_), n);
  }

  std::vector<Real> t_;
  int p_ = 0;
  std::size_t first_span_ = 0;
  std::size_t last_span_ = 0;
};

/// The knot interval k of a raw knot sequence t (any finite non-decreasing values) on which
/// the basis functions of degree p are evaluated at u: the one rule that basis functions and
/// curves share. Inside the domain [t_p, t_n] (n = t.size() - p - 1, when t_p < t_n) it is the
/// curve's span, find_span: t_k <= u < t_{k+1} with p <= k < n, and at u = t_n the last
/// non-empty span of the domain, so that sum_i P_i B_i(u) is the curve's value there.
/// Outside the domain, in [t_0, t_m]: the half-open interval holding u, the last non-empty one
/// closed at t_m. npos (std::size_t(-1)) below t_0, above t_m, for NaN or when all knots are
/// equal. Only B_{k-p,p}, ..., B_{k,p} can be non-zero at u. O(log m + p); no validation.
///
///     std::vector<double> t{0, 1, 2, 3, 4, 5, 6, 7};
///     splinekit::knot_interval(std::span<const double>(t), 3, 4.0);  // 3: the domain is [3, 4]
///     splinekit::knot_interval(std::span<const double>(t), 3, 4.5);  // 4
template <scalar Real>
[[nodiscard]] std::size_t knot_interval(std::span<const Real> t, int degree, const Real& u) {
  constexpr auto npos = static_cast<std::size_t>(-1);
  const std::size_t first = detail::first_nonempty_from(t, 0);
  const std::size_t last = detail::last_nonempty_to(t, t.size() - 1);
  if (first >= t.size() || !(u >= t[first]) || !(u <= t[last + 1])) return npos;
  const auto p = degree < 0 ? std::size_t{0} : static_cast<std::size_t>(degree);
  if (t.size() > 2 * p + 1) {
    const std::size_t n = t.size() - p - 1;
    if (t[p] < t[n] && t[p] <= u && u <= t[n])
      return detail::span_between(t, detail::first_nonempty_from(t, p),
                                  detail::last_nonempty_to(t, n), u);
  }
  return detail::span_between(t, first, last, u);
}

}  // namespace splinekit
