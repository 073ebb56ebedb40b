// SPDX-License-Identifier: MIT
#pragma once
// ppoly<Real>: the piecewise-polynomial form every interpolating family ends up in —
// strictly increasing breakpoints x_0 < ... < x_n and, on each segment [x_k, x_{k+1}], a
// polynomial in the local variable s = u - x_k, in any dimension. The scope text's
// Q(u) = a u^3 + b u^2 + c u + d on [0, 1] is a segment of unit length.

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <limits>
#include <memory>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/knot_span.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/scalar.hpp>
#include <type_traits>
#include <utility>
#include <vector>

namespace splinekit {

namespace detail {
/// Tag of ppoly's unchecked constructor (not API; see there).
struct ppoly_trusted {
  explicit ppoly_trusted() = default;
};
/// out = a * b when the product fits in std::size_t; false (out untouched) when it wraps.
[[nodiscard]] constexpr bool mul_fits(std::size_t a, std::size_t b, std::size_t& out) noexcept {
  if (b != 0 && a > std::numeric_limits<std::size_t>::max() / b) return false;
  out = a * b;
  return true;
}
}  // namespace detail

/// A piecewise polynomial of order `order` (degree order - 1) in `dim` dimensions.
///
/// Coefficients are stored segment by segment, ascending powers of s = u - x_k, each power
/// holding dim values: coefficient(k, j, c) = coefficients()[(k * order + j) * dim + c].
/// (SciPy's PPoly uses the same local variable with descending powers.)
/// Guarantees: evaluation by Horner's rule, exact for exact Real; at a breakpoint the segment
/// to its right is used, at the last breakpoint the last segment. No continuity is implied:
/// constructors state what they guarantee. Evaluation O(log n + order dim).
/// @throws invalid_input  breakpoints not finite or not strictly increasing, fewer than 2,
///         two consecutive breakpoints further apart than the largest finite value,
///         a coefficient count other than segments * order * dim, a non-finite coefficient.
/// @throws out_of_domain  a parameter outside [x_0, x_n] with boundary::error, or NaN.
///
///     // Q(u) = (u, u^2 - u) on [0, 1], the scope text's boundary-condition example
///     splinekit::ppoly<double> q({0, 1}, {0, 0, 1, -1, 0, 1}, 3, 2);
///     auto p = q(0.5);  // {0.5, -0.25}
template <scalar Real>
class ppoly {
  using storage = detail::uninit_vector<Real>;
  template <class Alloc>
  static storage take(std::vector<Real, Alloc>&& v) {
    if constexpr (std::is_same_v<std::vector<Real, Alloc>, storage>)
      return std::move(v);
    else
      return storage(std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
  }

 public:
  /// The breakpoints and coefficients are copied once into the object's storage (whose
  /// growth does not zero-fill, and which puts large arrays on huge pages: the library's own
  /// constructors build it in place and move it in through the overloads below).
  ppoly(const std::vector<Real>& breakpoints, const std::vector<Real>& coefficients,
        std::size_t order, std::size_t dim)
      : ppoly(storage(breakpoints.begin(), breakpoints.end()),
              storage(coefficients.begin(), coefficients.end()), order, dim) {}
  /// Breakpoints or coefficients in vectors with another allocator: moved when they are the
  /// storage's own type (detail::uninit_vector), copied once otherwise.
  template <class XAlloc, class Alloc>
  requires(!std::is_same_v<XAlloc, std::allocator<Real>> ||
           !std::is_same_v<Alloc, std::allocator<Real>>)
      ppoly(std::vector<Real, XAlloc> breakpoints, std::vector<Real, Alloc> coefficients,
            std::size_t order, std::size_t dim)
      : x_(take(std::move(breakpoints))),
        c_(take(std::move(coefficients))),
        order_(order),
        dim_(dim) {
    validate();
  }

  /// Not API: for constructors that have already established every guarantee the checked
  /// constructor tests (dim, order >= 1; at least 2 finite, strictly increasing breakpoints;
  /// segments * order * dim finite coefficients). Nothing is checked again.
  ppoly(detail::ppoly_trusted t, const std::vector<Real>& breakpoints,
        const std::vector<Real>& coefficients, std::size_t order, std::size_t dim)
      : ppoly(t, storage(breakpoints.begin(), breakpoints.end()),
              storage(coefficients.begin(), coefficients.end()), order, dim) {}
  template <class XAlloc, class Alloc>
  requires(!std::is_same_v<XAlloc, std::allocator<Real>> ||
           !std::is_same_v<Alloc, std::allocator<Real>>)
      ppoly(detail::ppoly_trusted, std::vector<Real, XAlloc> breakpoints,
            std::vector<Real, Alloc> coefficients, std::size_t order, std::size_t dim)
      : x_(take(std::move(breakpoints))),
        c_(take(std::move(coefficients))),
        order_(order),
        dim_(dim) {}

  [[nodiscard]] std::size_t segments() const noexcept { return x_.size() - 1; }
  [[nodiscard]] std::size_t order() const noexcept { return order_; }
  [[nodiscard]] int degree() const noexcept { return static_cast<int>(order_) - 1; }
  [[nodiscard]] std::size_t dim() const noexcept { return dim_; }
  [[nodiscard]] std::span<const Real> breakpoints() const noexcept { return x_; }
  [[nodiscard]] std::span<const Real> coefficients() const noexcept { return c_; }
  [[nodiscard]] const Real& coefficient(std::size_t k, std::size_t j, std::size_t c) const {
    return c_[(k * order_ + j) * dim_ + c];
  }
  [[nodiscard]] interval<Real> domain() const noexcept { return {x_.front(), x_.back()}; }

  /// The segment k with x_k <= u < x_{k+1} (the last one at u = x_n; the first or last for
  /// parameters outside, for extrapolation). O(log n).
  [[nodiscard]] std::size_t find_segment(const Real& u) const {
    return detail::span_between(std::span<const Real>(x_), 0, segments() - 1, u);
  }

  /// The m-th derivative (m = 0: the value) at u into out[0..dim).
  void eval(Real u, std::span<Real> out, int m = 0, boundary b = boundary::error) const {
    if (m < 0) throw invalid_input(detail::cat("derivative order = ", m, " must be >= 0"));
    u = resolve(u, b);
    const std::size_t k = find_segment(u);
    eval_segment(k, u - x_[k], out, static_cast<std::size_t>(m));
  }
  [[nodiscard]] std::vector<Real> operator()(Real u, boundary b = boundary::error) const {
    std::vector<Real> out(dim_);
    eval(u, out, 0, b);
    return out;
  }
  [[nodiscard]] std::vector<Real> derivative(Real u, int order = 1,
                                             boundary b = boundary::error) const {
    std::vector<Real> out(dim_);
    eval(u, out, order, b);
    return out;
  }
  /// The m-th derivative of segment k at local s = u - x_k, without any domain check: for
  /// left limits at x_{k+1} (s = x_{k+1} - x_k) and for batch kernels.
  void eval_segment(std::size_t k, const Real& s, std::span<Real> out, std::size_t m = 0) const {
    const Real* a = c_.data() + k * order_ * dim_;
    for (std::size_t c = 0; c < dim_; ++c) {
      Real v(0);
      for (std::size_t j = order_; j-- > m;) {
        Real f(1);  // j! / (j - m)!
        for (std::size_t q = j; q > j - m; --q) f *= detail::from_int<Real>(q);
        v = v * s + f * a[j * dim_ + c];
      }
      out[c] = v;
    }
  }

  /// The derivative as a piecewise polynomial of order - 1 (order 1 gives zeros).
  [[nodiscard]] ppoly derivative_ppoly(int order = 1) const {
    if (order < 0) throw invalid_input(detail::cat("derivative order = ", order, " must be >= 0"));
    ppoly r = *this;
    for (int i = 0; i < order; ++i) {
      if (r.order_ == 1) {
        std::fill(r.c_.begin(), r.c_.end(), Real(0));
        continue;
      }
      storage d(r.segments() * (r.order_ - 1) * dim_);  // every value written below
      for (std::size_t k = 0; k < r.segments(); ++k)
        for (std::size_t j = 1; j < r.order_; ++j)
          for (std::size_t c = 0; c < dim_; ++c)
            d[(k * (r.order_ - 1) + j - 1) * dim_ + c] =
                detail::from_int<Real>(j) * r.coefficient(k, j, c);
      r = ppoly(r.x_, std::move(d), r.order_ - 1, dim_);
    }
    return r;
  }

  /// Parameter u checked against the domain and mapped by the boundary policy.
  [[nodiscard]] Real resolve(const Real& u, boundary b) const {
    const auto d = domain();
    if (d.contains(u)) return u;
    if (!detail::is_finite(u)) throw out_of_domain(detail::cat("u = ", u, " is not finite"));
    if (b == boundary::clamp) return u < d.lo ? d.lo : d.hi;
    if (b == boundary::extrapolate) return u;
    throw out_of_domain(detail::cat("u = ", u, " is outside the domain [", d.lo, ", ", d.hi, "]"));
  }

 private:
  // The checked constructors' tests.
  void validate() const {
    if (dim_ == 0) throw invalid_input("dim = 0: a polynomial needs at least one coordinate");
    if (order_ == 0) throw invalid_input("order = 0: a polynomial needs at least one coefficient");
    if (x_.size() < 2)
      throw invalid_input(
          detail::cat("a piecewise polynomial needs at least 2 breakpoints, got ", x_.size()));
    detail::require_increasing(std::span<const Real>(x_), "breakpoints");
    // Horner's rule runs in s = u - x_k; a segment wider than the largest finite value
    // makes s infinite inside the domain (K13).
    for (std::size_t k = 0; k + 1 < x_.size(); ++k)
      if (!detail::is_finite(Real(x_[k + 1] - x_[k])))
        throw invalid_input(detail::cat("breakpoints[", k, "] = ", x_[k], " and breakpoints[",
                                        k + 1, "] = ", x_[k + 1],
                                        " are further apart than the largest finite value"));
    // segments * order * dim, refused when it does not fit in std::size_t (it would wrap
    // to a small count and pass the comparison below)
    std::size_t want = 0;
    if (!detail::mul_fits(segments(), order_, want) || !detail::mul_fits(want, dim_, want))
      throw invalid_input(detail::cat("coefficients: ", segments(), " segments of order ", order_,
                                      " in ", dim_,
                                      " dimensions need more values than std::size_t counts"));
    if (c_.size() != want)
      throw invalid_input(detail::cat("coefficients has ", c_.size(), " values; ", segments(),
                                      " segments of order ", order_, " in ", dim_,
                                      " dimensions need ", want));
    detail::require_finite(std::span<const Real>(c_), "coefficients");
  }

  storage x_;
  storage c_;
  std::size_t order_;
  std::size_t dim_;
};

}  // namespace splinekit
