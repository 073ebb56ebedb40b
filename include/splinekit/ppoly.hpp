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
#include <splinekit/bezier_piece.hpp>
#include <splinekit/detail/form_verbs.hpp>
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

template <scalar Real>
class ppoly;

namespace detail {
/// The interpolants' last-key rule (detail/ppoly.hpp): p's end expansion through y.
template <scalar Real>
void pin_last_key(ppoly<Real>& p, std::span<const Real> y);
template <scalar Real>
std::span<const Real> end_expansion(const ppoly<Real>& p) noexcept;

/// Tag of ppoly's unchecked constructor (not API; see there).
struct ppoly_trusted {
  explicit ppoly_trusted() = default;
};

/// Binomial coefficients C(p, j), j = 0..p, as Real (exact: integers).
template <scalar Real>
[[nodiscard]] std::vector<Real> binomial_row(std::size_t p) {
  std::vector<Real> row(p + 1, Real(1));
  for (std::size_t j = 1; j < p; ++j)  // C(p, j) = C(p, j - 1) (p - j + 1) / j, exact
    row[j] = row[j - 1] * from_int<Real>(p - j + 1) / from_int<Real>(j);
  return row;
}

/// Bernstein control points of one ppoly segment (local s in [0, h]) into out[order * dim].
template <scalar Real, class PP>
void segment_to_bernstein(const PP& pp, std::size_t k, std::span<Real> out) {
  const std::size_t ord = pp.order(), dim = pp.dim(), p = ord - 1;
  const auto bx = pp.breakpoints();
  const Real h = bx[k + 1] - bx[k];
  std::vector<Real> cp = binomial_row<Real>(p);
  std::fill(out.begin(), out.end(), Real(0));
  // P_i = sum_{j <= i} C(i, j) / C(p, j) * a_j h^j
  for (std::size_t c = 0; c < dim; ++c) {
    Real hj(1);
    for (std::size_t j = 0; j <= p; ++j) {
      const Real b = pp.coefficient(k, j, c) * hj / cp[j];
      Real cij(1);  // C(i, j), i = j, j + 1, ...
      for (std::size_t i = j; i <= p; ++i) {
        out[i * dim + c] += cij * b;
        cij = cij * from_int<Real>(i + 1) / from_int<Real>(i + 1 - j);
      }
      hj *= h;
    }
  }
}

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
/// The interpolating constructors (cubic splines, PCHIP, Akima, Hermite forms) also store the
/// last segment expanded about x_n with their last data point as its constant term, and
/// evaluate from x_n on with it: every key, the last included, comes back exactly (the
/// same polynomial; beyond x_n it extrapolates as the last segment does, to rounding).
/// @throws invalid_input  breakpoints not finite or not strictly increasing, fewer than 2,
///         two consecutive breakpoints further apart than the largest finite value,
///         a coefficient count other than segments * order * dim, a non-finite coefficient.
/// @throws out_of_domain  a parameter outside [x_0, x_n] with boundary::error, or NaN.
///
///     // Q(u) = (u, u^2 - u) on [0, 1], the scope text's boundary-condition example
///     splinekit::ppoly<double> q({0, 1}, {0, 0, 1, -1, 0, 1}, 3, 2);
///     auto p = q(0.5);  // {0.5, -0.25}
template <scalar Real>
class ppoly : public detail::form_verbs<ppoly<Real>, Real> {
  using verbs = detail::form_verbs<ppoly<Real>, Real>;
  using storage = detail::uninit_vector<Real>;
  template <class Alloc>
  static storage take(std::vector<Real, Alloc>&& v) {
    if constexpr (std::is_same_v<std::vector<Real, Alloc>, storage>)
      return std::move(v);
    else
      return storage(std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
  }

 public:
  using verbs::operator();
  using verbs::eval;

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

  /// The k-th derivative (k = 0: the value) at u into out[0..dim), without allocation. At a
  /// breakpoint the segment to the right (the last one at the end of the domain).
  void eval(Real u, std::span<Real> out, int k = 0, boundary b = boundary::error) const {
    const std::size_t m = detail::derivative_order(k);
    detail::require_output(out, 1, dim_);
    u = detail::resolve_parameter(u, domain(), b);
    if (!tail_.empty() && !(u < x_.back())) {  // the end expansion (detail/ppoly.hpp)
      horner_on(tail_.data(), u - x_.back(), out, m);
      return;
    }
    const std::size_t seg = find_segment(u);
    eval_segment(seg, u - x_[seg], out, m);
  }
  /// The m-th derivative of segment k at local s = u - x_k, without any domain check: for
  /// left limits at x_{k+1} (s = x_{k+1} - x_k) and for batch kernels.
  void eval_segment(std::size_t k, const Real& s, std::span<Real> out, std::size_t m = 0) const {
    horner_on(c_.data() + k * order_ * dim_, s, out, m);
  }

  /// The k-th derivative as a piecewise polynomial of order - k (at least order 1; orders
  /// beyond the degree give zeros).
  [[nodiscard]] ppoly derivative_curve(int k = 1) const {
    const std::size_t m = detail::derivative_order(k);
    ppoly r = *this;
    for (std::size_t i = 0; i < m; ++i) {
      if (r.order_ == 1) {
        std::fill(r.c_.begin(), r.c_.end(), Real(0));
        std::fill(r.tail_.begin(), r.tail_.end(), Real(0));
        break;
      }
      storage d(r.segments() * (r.order_ - 1) * dim_);  // every value written below
      for (std::size_t q = 0; q < r.segments(); ++q)
        for (std::size_t j = 1; j < r.order_; ++j)
          for (std::size_t c = 0; c < dim_; ++c)
            d[(q * (r.order_ - 1) + j - 1) * dim_ + c] =
                detail::from_int<Real>(j) * r.coefficient(q, j, c);
      storage t;  // the end expansion, differentiated the same way
      if (!r.tail_.empty()) {
        t.resize((r.order_ - 1) * dim_);
        for (std::size_t j = 1; j < r.order_; ++j)
          for (std::size_t c = 0; c < dim_; ++c)
            t[(j - 1) * dim_ + c] = detail::from_int<Real>(j) * r.tail_[j * dim_ + c];
      }
      r = ppoly(r.x_, std::move(d), r.order_ - 1, dim_);
      r.tail_ = std::move(t);
    }
    return r;
  }

  /// Two piecewise polynomials, on [x_0, u] and [u, x_n], that together are this one (u
  /// strictly inside the domain). The segment containing u is cut there: the right part's
  /// coefficients are its Taylor expansion at u (repeated synthetic division; exact for exact
  /// Real).
  [[nodiscard]] std::pair<ppoly, ppoly> split(Real u) const {
    const auto d = domain();
    if (!(d.lo < u && u < d.hi))
      throw invalid_input(detail::cat("split parameter u = ", u, " must lie strictly inside (",
                                      d.lo, ", ", d.hi, ")"));
    const std::size_t k = find_segment(u), w = order_ * dim_;
    const bool at_break = x_[k] == u;  // then segment k starts the right part as it is
    std::vector<Real> lx(x_.begin(), x_.begin() + static_cast<std::ptrdiff_t>(k + 1));
    std::vector<Real> lc(c_.begin(), c_.begin() + static_cast<std::ptrdiff_t>(k * w));
    if (!at_break) {
      lx.push_back(u);
      lc.insert(lc.end(), c_.begin() + static_cast<std::ptrdiff_t>(k * w),
                c_.begin() + static_cast<std::ptrdiff_t>((k + 1) * w));
    }
    std::vector<Real> rx{u};
    rx.insert(rx.end(), x_.begin() + static_cast<std::ptrdiff_t>(k + 1), x_.end());
    std::vector<Real> rc(c_.begin() + static_cast<std::ptrdiff_t>(k * w), c_.end());
    if (!at_break) {
      const Real s0 = u - x_[k];
      for (std::size_t c = 0; c < dim_; ++c)  // Taylor shift of segment k by s0
        for (std::size_t r = 0; r < order_; ++r)
          for (std::size_t j = order_ - 1; j > r; --j)
            rc[(j - 1) * dim_ + c] += s0 * rc[j * dim_ + c];
    }
    ppoly right(rx, rc, order_, dim_);
    right.tail_ = tail_;  // the same end
    return {ppoly(lx, lc, order_, dim_), std::move(right)};
  }

  /// The same piecewise polynomial with its order raised by `times` (zero coefficients on
  /// top): the values and every derivative are unchanged, bit for bit.
  [[nodiscard]] ppoly elevate(std::size_t times = 1) const {
    if (times == 0) return *this;
    if (times > std::numeric_limits<std::size_t>::max() / 2 - order_)
      throw invalid_input(detail::cat("elevate: times = ", times, " is too large"));
    const std::size_t o = order_ + times;
    std::size_t want = 0;
    if (!detail::mul_fits(segments(), o, want) || !detail::mul_fits(want, dim_, want))
      throw invalid_input(detail::cat("elevate: ", segments(), " segments of order ", o, " in ",
                                      dim_,
                                      " dimensions need more values than std::size_t counts"));
    storage c(want, Real(0));
    for (std::size_t q = 0; q < segments(); ++q)
      for (std::size_t j = 0; j < order_ * dim_; ++j)
        c[q * o * dim_ + j] = c_[(q * order_) * dim_ + j];
    ppoly r(x_, std::move(c), o, dim_);
    if (!tail_.empty()) {
      r.tail_.assign(o * dim_, Real(0));
      std::copy(tail_.begin(), tail_.end(), r.tail_.begin());
    }
    return r;
  }

  /// Segment k on [x_k, x_{k+1}] as the Bézier curve of the same degree on its own parameter
  /// t = (u - x_k) / (x_{k+1} - x_k) (P_i = sum_{j<=i} C(i,j)/C(p,j) a_j h^j; exact for exact
  /// Real). O(segments order^2 dim).
  [[nodiscard]] std::vector<bezier_piece<Real>> bezier_segments() const {
    std::vector<bezier_piece<Real>> out;
    out.reserve(segments());
    for (std::size_t k = 0; k < segments(); ++k) {
      std::vector<Real> cp(order_ * dim_);
      detail::segment_to_bernstein<Real>(*this, k, std::span<Real>(cp));
      out.push_back({{x_[k], x_[k + 1]}, dim_, std::move(cp), {}});
    }
    return out;
  }

 private:
  // Horner's rule on the order x dim coefficients a (m-th derivative) at local s.
  void horner_on(const Real* a, const Real& s, std::span<Real> out, std::size_t m) const {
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

  // The checked constructors' tests.
  void validate() const {
    detail::require_dim(dim_, "coefficients");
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

  template <scalar R>
  friend void detail::pin_last_key(ppoly<R>& p, std::span<const R> y);
  template <scalar R>
  friend std::span<const R> detail::end_expansion(const ppoly<R>& p) noexcept;

  storage x_;
  storage c_;
  std::size_t order_;
  std::size_t dim_;
  // The last segment expanded about x_n, the last key as its constant terms (order * dim
  // values, or none): the interpolants' exact last key (detail/ppoly.hpp).
  storage tail_;
};

}  // namespace splinekit
