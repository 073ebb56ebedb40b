// SPDX-License-Identifier: MIT
#pragma once
// Batch evaluation: values or derivatives of a bspline, nurbs, ppoly or bezier at many
// parameters into a caller-provided array, checked once per batch, with fast paths for
// sorted parameters, uniform knots and random parameters, and optional threads.

#include <algorithm>
#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/batch_options.hpp>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/batch_kernels.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/detail/threads.hpp>
#include <splinekit/error.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/scalar.hpp>
#include <splinekit/uniform_cubic_spline.hpp>
#include <type_traits>
#include <vector>

namespace splinekit {

/// A reusable evaluator of one curve (or one of its derivatives) at many parameters.
///
/// It holds the curve as a table of per-segment polynomials in the local variable
/// s = u - x_k (the ppoly layout) and a segment locator over the domain, so each point
/// costs O(1) to locate plus one Horner step per coefficient. Blocks of non-decreasing
/// parameters walk the segments instead (no search at all). Kernels are specialised for
/// cubic pieces in 1..4 dimensions and quadratic ones in 3 (derivatives of cubic curves);
/// other orders and dimensions use a generic loop.
///
/// Guarantees:
/// - ppoly: bit-for-bit the values of ppoly::eval (same Horner sequence, same coefficient
///   products j!/(j-m)! * a_j), up to the sign of a zero.
/// - bspline: the span polynomials are the curve's Taylor expansions at each span's left
///   knot, computed once from basis_derivatives (A2.3); values agree with de Boor's
///   algorithm to a few ulps of the control points' magnitude (the tests hold them to
///   1e-13 * max|P| * h^-k for the k-th derivative on spans of width h) up to degree
///   max_taylor_degree = 10. The power form's rounding grows like 3^p eps max|P| (degree
///   12: 4.6e-13, 16: 4.6e-12, 20: 5.8e-11 max|P|; K12 in docs/robustness.md), so curves of
///   higher degree are evaluated by the curve itself on every span (below): slower, as
///   accurate as bspline::operator(). A span whose expansion would leave the
///   floating-point range (coefficients ~ P / h^j: spans a few ulps wide, or far wider than
///   the data's scale; detail::taylor_span_widths) is evaluated by the curve itself
///   instead: de Boor's algorithm for values, bspline::derivatives for derivatives, exactly
///   bspline::operator() / derivative() there (K10). fallback_segments() counts such spans;
///   for most curves it is 0 and the fast path is all there is.
/// - nurbs: the homogeneous curve as above (with the same fallback), then divided by the
///   weight.
/// Build O(n p^2 dim); the evaluator does not allocate when called (except for points on
/// fallback spans: derivatives there use bspline::derivatives, which allocates, and values
/// de Boor's thread-local scratch). It owns everything it reads (a copy of the ppoly's
/// coefficients or of the span polynomials, and, with fallback spans, of the curve), so it
/// may outlive the curve it was built from, a temporary included.
/// @throws invalid_input  a negative derivative order; out.size() < u.size() * dim().
/// @throws out_of_domain  a parameter outside the domain under boundary::error, or NaN
///         (the contents of `out` are then unspecified).
/// @throws numerical_error  (nurbs) a weight sum <= 0 when extrapolating.
///
///     splinekit::batch_evaluator<double> ev(curve);        // once
///     std::vector<double> out(u.size() * ev.dim());
///     ev(u, out);                                          // many times, no allocation
///     ev(u, out, {.threads = 2});
template <std::floating_point Real>
class batch_evaluator {
 public:
  /// The m-th derivative (m = 0: values) of a piecewise polynomial.
  explicit batch_evaluator(const ppoly<Real>& p, int derivative = 0)
      : dom_(p.domain()), dim_(p.dim()) {
    const std::size_t m = check_order(derivative);
    const std::size_t o = p.order(), d = p.dim();
    x_.reserve(p.breakpoints().size() + 1);  // room for extend_table's breakpoint
    x_.assign(p.breakpoints().begin(), p.breakpoints().end());
    // An interpolant's end expansion (detail/ppoly.hpp) becomes one more table segment from
    // x_n on, as ppoly::eval uses it: its last key exactly, here too.
    const auto tail = detail::end_expansion(p);
    const bool extended = !tail.empty() && extend_table(x_);
    const std::size_t s = x_.size() - 1, n = p.segments();
    // coefficient j of coordinate cc on table segment k (k = n: the end expansion)
    auto coef = [&](std::size_t k, std::size_t j, std::size_t cc) -> const Real& {
      return k < n ? p.coefficient(k, j, cc) : tail[j * d + cc];
    };
    if (m == 0) {
      // A copy, not a pointer into p: the evaluator must not outlive what it reads
      // (batch_evaluator<double> ev(natural_cubic_spline(x, y)) binds a temporary).
      own_.reserve(s * o * d);
      own_.assign(p.coefficients().begin(), p.coefficients().end());
      if (extended) own_.insert(own_.end(), tail.begin(), tail.end());
      table_.order = o;
    } else if (m >= o) {
      own_.assign(s * d, Real(0));
      table_.order = 1;
    } else {
      own_.resize(s * (o - m) * d);
      for (std::size_t k = 0; k < s; ++k)
        for (std::size_t j = m; j < o; ++j) {
          Real f(1);  // j! / (j - m)!, exact in Real, multiplied in the order ppoly uses
          for (std::size_t q = j; q > j - m; --q) f *= static_cast<Real>(q);
          for (std::size_t cc = 0; cc < d; ++cc)
            own_[(k * (o - m) + j - m) * d + cc] = f * coef(k, j, cc);
        }
      table_.order = o - m;
    }
    finish(s, d);
  }

  /// The m-th derivative of a Hermite spline (its piecewise polynomial, bit for bit).
  explicit batch_evaluator(const hermite_spline<Real>& h, int derivative = 0)
      : batch_evaluator(to_ppoly(h), derivative) {}

  /// The m-th derivative of a B-spline curve.
  explicit batch_evaluator(const bspline<Real>& c, int derivative = 0)
      : dom_(c.domain()), dim_(c.dim()) {
    build_from_bspline(c, check_order(derivative));
  }

  /// The m-th derivative of a NURBS curve (quotient rule on the homogeneous derivatives).
  explicit batch_evaluator(const nurbs<Real>& c, int derivative = 0)
      : dom_(c.domain()), dim_(c.dim()), rational_(true) {
    detail::check_rational_order(derivative);
    rational_order_ = check_order(derivative);
    build_from_bspline(c.homogeneous(), 0);
  }

  /// Copies refer to their own tables.
  batch_evaluator(const batch_evaluator& o)
      : dom_(o.dom_),
        dim_(o.dim_),
        rational_(o.rational_),
        rational_order_(o.rational_order_),
        x_(o.x_),
        own_(o.own_),
        extended_(o.extended_),
        below_(o.below_),
        fallback_(o.fallback_),
        fallback_count_(o.fallback_count_),
        curve_(o.curve_),
        curve_order_(o.curve_order_),
        table_(o.table_) {
    repoint(o);
  }
  batch_evaluator& operator=(const batch_evaluator& o) {
    if (this != &o) {
      batch_evaluator c(o);
      *this = std::move(c);
    }
    return *this;
  }
  batch_evaluator(batch_evaluator&&) noexcept = default;  // vectors keep their buffers
  batch_evaluator& operator=(batch_evaluator&&) noexcept = default;
  ~batch_evaluator() = default;

  [[nodiscard]] std::size_t dim() const noexcept { return dim_; }
  [[nodiscard]] interval<Real> domain() const noexcept { return dom_; }
  /// Number of polynomial segments (non-empty knot spans).
  [[nodiscard]] std::size_t segments() const noexcept { return table_.segments - extended_; }
  /// True when the breakpoints are uniform enough for the two-compare locator.
  [[nodiscard]] bool uniform() const noexcept { return table_.uniform; }
  /// Number of segments evaluated by the curve itself (de Boor) because their Taylor
  /// coefficients would overflow or underflow, or the degree exceeds max_taylor_degree
  /// (B-spline and NURBS curves only; see above).
  [[nodiscard]] std::size_t fallback_segments() const noexcept { return fallback_count_; }

  /// Evaluates at every u[i] into out[i * dim() + c].
  void operator()(std::span<const Real> u, std::span<Real> out, batch_options o = {}) const {
    check_out(u.size(), out);
    if (u.empty()) return;
    const bool stream = stream_output(u.size(), o);
    detail::parallel_chunks(u.size(), o.threads, [&](std::size_t b, std::size_t e) {
      eval_span(u.data(), b, e, out.data(), o.policy, stream);
    });
  }

  /// Evaluates at m equally spaced parameters over `range` into out[i * dim() + c], without a
  /// parameter array: u_i = lo + (hi - lo) * (i / (m - 1)) for i < m - 1 (one division, one
  /// multiplication, one addition, in that order; for lo = 0 this is the benchmark workloads'
  /// hi * (i / (m - 1)) bit for bit) and u_{m-1} = hi exactly; m = 1 gives u_0 = lo. The
  /// values are those of operator() at the same parameters, bit for bit; the parameters are
  /// generated block by block, so there is no 8 m-byte array to write and read back.
  /// @throws invalid_input  lo or hi not finite, lo > hi, hi - lo overflows, or out too small
  /// @throws out_of_domain  policy error and the range leaves the domain
  void eval_grid(interval<Real> range, std::size_t m, std::span<Real> out,
                 batch_options o = {}) const {
    const Real lo = range.lo, hi = range.hi;
    if (!detail::is_finite(lo) || !detail::is_finite(hi) || !(lo <= hi) ||
        !detail::is_finite(Real(hi - lo)))
      throw invalid_input(detail::cat("eval_grid: the range [", lo, ", ", hi,
                                      "] must be finite, with lo <= hi and hi - lo finite"));
    check_out(m, out);
    if (o.policy == boundary::error && !(dom_.contains(lo) && dom_.contains(hi)))
      throw out_of_domain(detail::cat("eval_grid: the range [", lo, ", ", hi,
                                      "] is outside the domain [", dom_.lo, ", ", dom_.hi, "]"));
    if (m == 0) return;
    const bool stream = stream_output(m, o);
    const Real width = hi - lo;
    const Real last = static_cast<Real>(m - 1);
    detail::parallel_chunks(m, o.threads, [&](std::size_t b, std::size_t e) {
      // 64-byte aligned: fill_grid and the kernels run at the dispatcher's level (v4: 64-byte
      // vectors), while this frame is compiled for the build's (16-byte stack alignment at
      // the x86-64 baseline), and a misaligned block splits every load and store in two
      alignas(64) std::array<Real, detail::batch_block> u;
      for (std::size_t i0 = b; i0 < e; i0 += detail::batch_block) {
        const std::size_t n = std::min(detail::batch_block, e - i0);
        detail::fill_grid(u.data(), i0, n, lo, width, last);  // at the dispatcher's level
        if (i0 + n == m) u[n - 1] = m == 1 ? lo : hi;         // m = 1: not 0 / 0
        eval_span(u.data(), 0, n, out.data() + i0 * dim_, o.policy, stream);
      }
    });
  }

  /// The highest B-spline/NURBS degree evaluated through span Taylor polynomials (above it,
  /// every span is evaluated by the curve itself: see the class comment, K12).
  static constexpr std::size_t max_taylor_degree = 10;

 private:
  // Whether a batch of m points writes with streaming stores (batch_stores).
  [[nodiscard]] bool stream_output(std::size_t m, const batch_options& o) const noexcept {
    return o.stores == batch_stores::streaming ||
           (o.stores == batch_stores::automatic && m * dim_ * sizeof(Real) >= batch_stream_bytes);
  }

  // out must hold n points.
  void check_out(std::size_t n, std::span<Real> out) const {
    if (out.size() / dim_ < n)
      throw invalid_input(detail::cat("out has ", out.size(), " values; ", n, " parameters in ",
                                      dim_, " dimensions need ", n * dim_));
  }

  // u[begin, end) into out (indices into both; errors name them).
  void eval_span(const Real* u, std::size_t begin, std::size_t end, Real* out, boundary policy,
                 bool stream) const {
    if (rational_) {
      eval_rational(u, begin, end, out, policy);
    } else {
      detail::eval_table(table_, u, begin, end, out, dom_, policy, stream);
      if (fallback_count_ != 0) redo_fallback(u, begin, end, out, policy);
    }
  }

  static std::size_t check_order(int m) { return detail::derivative_order(m); }

  // Appends the breakpoint that closes the end segment [x_n, x_n + (x_n - x_{n-1})] (its
  // width keeps a uniform table uniform; the locator sends every u >= x_n there). False,
  // and nothing appended, when that breakpoint is not finite.
  bool extend_table(detail::uninit_vector<Real>& x) {
    const Real next = x.back() + (x.back() - x[x.size() - 2]);
    if (!detail::is_finite(next) || !(next > x.back())) return false;
    x.push_back(next);
    extended_ = 1;
    return true;
  }

  void build_from_bspline(const bspline<Real>& c, std::size_t m) {
    const auto& t = c.knots();
    const auto p = static_cast<std::size_t>(t.degree());
    const std::size_t d = c.dim(), w = p + 1;
    {
      const auto bp = t.breakpoints();
      x_.assign(bp.begin(), bp.end());
    }
    const std::size_t s = x_.size() - 1;
    const std::size_t o = m > p ? 1 : p + 1 - m;
    own_.assign(s * o * d, Real(0));
    std::vector<Real> ders((p + 1) * w);
    const auto cp = c.control_points();
    Real pmax(0);
    for (const Real& v : cp) pmax = std::max(pmax, v < Real(0) ? -v : v);
    const auto widths = detail::taylor_span_widths(pmax, p, m);
    for (std::size_t k = 0; k < s && m <= p; ++k) {
      const std::size_t span = t.find_span(x_[k]);
      const Real* first = cp.data() + (span - p) * d;  // the span's p + 1 control points
      Real* a = own_.data() + k * o * d;
      bool fits = p <= max_taylor_degree && widths.contains(x_[k + 1] - x_[k]);
      if (fits) {
        basis_derivatives(t, span, x_[k], static_cast<int>(p), std::span<Real>(ders));
        Real fact(1);  // i!
        Real zero(0);  // stays 0 while every coefficient is finite (inf * 0 = NaN)
        for (std::size_t i = 0; i < o; ++i) {
          if (i > 0) fact *= static_cast<Real>(i);
          for (std::size_t cc = 0; cc < d; ++cc) {
            Real v(0);
            for (std::size_t j = 0; j <= p; ++j) v += ders[(i + m) * w + j] * first[j * d + cc];
            a[i * d + cc] = v / fact;  // C^(m+i)(x_k) / i!
            zero += a[i * d + cc] * Real(0);
          }
        }
        fits = zero == Real(0);  // a belt to the braces of `widths`
      }
      if (!fits) {  // K10: this span is evaluated by the curve (redo_fallback), not by Taylor
        std::fill(a, a + o * d, Real(0));
        if (fallback_.empty()) fallback_.assign(s, 0);
        fallback_[k] = 1;
        ++fallback_count_;
      }
    }
    // The domain's start: the curve's own value there (de Boor's, what c(x_0) returns: an
    // interpolant's first point), not the Taylor sum's rounding of it.
    if (m == 0 && (fallback_.empty() || fallback_[0] == 0))
      c.eval(x_[0], std::span<Real>(own_.data(), d));
    // The end expansion: the curve's Taylor polynomial at x_n, with the curve's own value
    // there (de Boor's: what c(x_n) returns, the interpolant's last point), as one more table
    // segment from x_n on (extend_table); spans evaluated by the curve need none.
    if (m <= p && p <= max_taylor_degree && (fallback_.empty() || fallback_[s - 1] == 0)) {
      const std::size_t span = t.find_span(x_[s]);
      const Real* first = cp.data() + (span - p) * d;
      std::vector<Real> tail(o * d);
      basis_derivatives(t, span, x_[s], static_cast<int>(p), std::span<Real>(ders));
      Real fact(1);
      bool finite = true;
      for (std::size_t i = 0; i < o; ++i) {
        if (i > 0) fact *= static_cast<Real>(i);
        for (std::size_t cc = 0; cc < d; ++cc) {
          Real v(0);
          for (std::size_t j = 0; j <= p; ++j) v += ders[(i + m) * w + j] * first[j * d + cc];
          tail[i * d + cc] = v / fact;
          finite = finite && detail::is_finite(tail[i * d + cc]);
        }
      }
      if (m == 0) c.eval(x_[s], std::span<Real>(tail.data(), d));
      if (finite && extend_table(x_)) {
        own_.insert(own_.end(), tail.begin(), tail.end());
        if (!fallback_.empty()) fallback_.push_back(0);
      }
    }
    if (fallback_count_ != 0) {
      curve_.emplace(c);
      curve_order_ = m;
    }
    table_.order = o;
    finish(x_.size() - 1, d);
  }

  // The points of u[begin, end) that lie on fallback segments, again by the curve itself
  // (the kernel checked the parameters already and wrote the Taylor value, zero, there).
  void redo_fallback(const Real* u, std::size_t begin, std::size_t end, Real* out,
                     boundary policy) const {
    for (std::size_t i = begin; i < end; ++i) {
      const Real v = policy == boundary::clamp      ? std::clamp(u[i], dom_.lo, dom_.hi)
                     : policy == boundary::periodic ? detail::wrap_periodic(u[i], dom_)
                                                    : u[i];
      if (fallback_[table_.locate(v)] == 0) continue;
      fallback_point(v, curve_order_, out + i * dim_);
    }
  }

  // Derivatives 0..m (m = 0: the value only) of the curve at v into out (m + 1 points).
  void fallback_point(Real v, std::size_t m, Real* out) const {
    const std::size_t d = curve_->dim();
    if (m == 0) {
      curve_->eval(v, std::span<Real>(out, d), 0, boundary::extrapolate);
    } else if (rational_) {
      curve_->derivatives(v, static_cast<int>(m), std::span<Real>(out, (m + 1) * d),
                          boundary::extrapolate);
    } else {
      const auto r = curve_->derivative(v, static_cast<int>(m), boundary::extrapolate);
      std::copy(r.begin(), r.end(), out);
    }
  }

  void finish(std::size_t s, std::size_t d) {
    table_.x = x_.data();
    table_.a = own_.data();
    table_.segments = s;
    table_.dim = d;
    detail::build_locator(table_, below_);
    // Random access into a table beyond the caches: one record per segment (see
    // build_records); small tables stay in cache in the ppoly layout.
    if (table_.order == 4 && d <= 4 && s * 4 * d > (std::size_t{1} << 15))
      detail::build_records(table_, records_);
  }

  // Re-points the table at this object's own storage after a copy.
  void repoint(const batch_evaluator& o) {
    table_.x = x_.data();
    table_.a = own_.data();
    table_.below = below_.empty() ? nullptr : below_.data();
    if (o.table_.rec) detail::build_records(table_, records_);  // realigned
  }

  // NURBS: homogeneous Taylor coefficients -> derivatives 0..m of (wP, w) -> quotient rule.
  void eval_rational(const Real* u, std::size_t begin, std::size_t end, Real* out,
                     boundary policy) const {
    constexpr std::size_t cap = 64;  // stack scratch; larger cases use one vector per call
    const std::size_t hd = table_.dim, o = table_.order, m = rational_order_;
    const std::size_t need = (m + 1) * hd + (m + 1) * dim_;
    std::array<Real, cap> stack{};
    std::vector<Real> heap(need > cap ? need : 0);
    Real* h = need > cap ? heap.data() : stack.data();
    Real* c = h + (m + 1) * hd;
    std::array<Real, detail::batch_block> tmp;
    for (std::size_t i0 = begin; i0 < end; i0 += detail::batch_block) {
      const std::size_t n = std::min(detail::batch_block, end - i0);
      bool sorted = false;
      const Real* ub = detail::check_block(u + i0, n, dom_, policy, tmp.data(), i0, sorted);
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = table_.locate(ub[i]);
        const Real s = ub[i] - table_.x[k];
        const Real* a = table_.a + k * o * hd;
        if (fallback_count_ != 0 && fallback_[k] != 0) {
          fallback_point(ub[i], m, h);  // homogeneous derivatives 0..m from the curve
        } else {
          for (std::size_t q = 0; q <= m; ++q)  // q-th derivative of the homogeneous curve
            for (std::size_t cc = 0; cc < hd; ++cc) {
              Real v(0);
              for (std::size_t j = o; j-- > q;) {
                Real f(1);
                for (std::size_t r = j; r > j - q; --r) f *= static_cast<Real>(r);
                v = v * s + f * a[j * hd + cc];
              }
              h[q * hd + cc] = v;
            }
        }
        const Real w0 = h[dim_];
        if (!(w0 > Real(0)))
          throw numerical_error(detail::cat("the weight sum at u = ", ub[i], " is ", w0,
                                            " (extrapolated too far from the domain)"));
        for (std::size_t q = 0; q <= m; ++q)
          for (std::size_t cc = 0; cc < dim_; ++cc) {
            Real v = h[q * hd + cc];
            Real binom(1);
            for (std::size_t r = 1; r <= q; ++r) {
              binom = binom * static_cast<Real>(q + 1 - r) / static_cast<Real>(r);
              v -= binom * h[r * hd + dim_] * c[(q - r) * dim_ + cc];
            }
            c[q * dim_ + cc] = v / w0;
          }
        for (std::size_t cc = 0; cc < dim_; ++cc) out[(i0 + i) * dim_ + cc] = c[m * dim_ + cc];
      }
    }
  }

  interval<Real> dom_;
  std::size_t dim_;
  bool rational_ = false;
  std::size_t rational_order_ = 0;
  // Huge-page storage when large (memory.hpp's threshold): at 10^6 cubic segments these are
  // 40 MB, whose 4 KB first-touch faults cost more than building the spline (Zen 5 VM:
  // batch_evaluator of a 10^6-point natural cubic 90-180 ms with std::vector).
  detail::uninit_vector<Real> x_;
  detail::uninit_vector<Real> own_;
  std::size_t extended_ = 0;  // 1: the table's last segment is the end expansion (x_n on)
  std::vector<std::uint32_t> below_;
  std::vector<std::uint8_t> fallback_;  // per segment: 1 = evaluated by curve_ (empty: none)
  std::size_t fallback_count_ = 0;
  std::optional<bspline<Real>> curve_;  // the curve (homogeneous for nurbs) if any fallback
  std::size_t curve_order_ = 0;         // the derivative order redo_fallback evaluates
  detail::record_buffer<Real> records_;
  detail::segment_table<Real> table_;
};

namespace detail {
// Exact scalars: the form's own span evaluation (point by point, same checks).
template <scalar Real, class Curve>
void plain_batch(const Curve& c, std::span<const Real> u, int m, std::span<Real> out,
                 batch_options o) {
  c.eval(u, out, m, o.policy);
}

template <std::floating_point Real, std::size_t N>
void de_casteljau_run(const Real* cp, std::size_t npts, std::size_t dim, const Real* u,
                      std::size_t m, Real* out, Real* w) {
  const std::size_t n = N ? N : npts;
  for (std::size_t i = 0; i < m; ++i) {
    const Real t = u[i];
    for (std::size_t q = 0; q < n * dim; ++q) w[q] = cp[q];
    for (std::size_t r = 1; r < n; ++r)
      for (std::size_t j = 0; j + r < n; ++j)
        for (std::size_t c = 0; c < dim; ++c)
          w[j * dim + c] = (Real(1) - t) * w[j * dim + c] + t * w[(j + 1) * dim + c];
    for (std::size_t c = 0; c < dim; ++c) out[i * dim + c] = w[c];
  }
}
}  // namespace detail

/// The k-th derivative (k = 0: values) of `p` at every u[i] into out[i * dim + c].
/// Builds a batch_evaluator per call (O(segments)); reuse one for repeated batches.
/// Exact types (rational) are evaluated point by point with the same checks.
/// The arrays are not deduced (std::type_identity_t): std::vector, std::array and spans
/// all convert, Real comes from the form.
template <scalar Real>
void eval_batch(const ppoly<Real>& p, std::span<const std::type_identity_t<Real>> u,
                std::span<std::type_identity_t<Real>> out, int derivative = 0,
                batch_options o = {}) {
  if constexpr (std::floating_point<Real>)
    batch_evaluator<Real>(p, derivative)(u, out, o);
  else
    detail::plain_batch(p, u, derivative, out, o);
}
template <scalar Real>
void eval_batch(const bspline<Real>& c, std::span<const std::type_identity_t<Real>> u,
                std::span<std::type_identity_t<Real>> out, int derivative = 0,
                batch_options o = {}) {
  if constexpr (std::floating_point<Real>)
    batch_evaluator<Real>(c, derivative)(u, out, o);
  else
    detail::plain_batch(c, u, derivative, out, o);
}
template <scalar Real>
void eval_batch(const nurbs<Real>& c, std::span<const std::type_identity_t<Real>> u,
                std::span<std::type_identity_t<Real>> out, int derivative = 0,
                batch_options o = {}) {
  if constexpr (std::floating_point<Real>)
    batch_evaluator<Real>(c, derivative)(u, out, o);
  else
    detail::plain_batch(c, u, derivative, out, o);
}
/// A Hermite spline through its piecewise polynomial (bit for bit hermite_spline::eval).
template <scalar Real>
void eval_batch(const hermite_spline<Real>& h, std::span<const std::type_identity_t<Real>> u,
                std::span<std::type_identity_t<Real>> out, int derivative = 0,
                batch_options o = {}) {
  if constexpr (std::floating_point<Real>)
    batch_evaluator<Real>(h, derivative)(u, out, o);
  else
    detail::plain_batch(h, u, derivative, out, o);
}

namespace detail {
struct uniform_batch_access {
  template <class Real>
  static void run(const uniform_cubic_spline<Real>& s, const Real* u, std::size_t begin,
                  std::size_t end, Real* out, unsigned d, boundary policy) {
    s.eval_range(u, begin, end, out, d, policy);
  }
};
}  // namespace detail

/// A uniform cubic spline's own O(1) kernel (bit for bit uniform_cubic_spline::eval), with
/// `o.threads` sharing a large batch.
template <std::floating_point Real>
void eval_batch(const uniform_cubic_spline<Real>& s, std::span<const std::type_identity_t<Real>> u,
                std::span<std::type_identity_t<Real>> out, int derivative = 0,
                batch_options o = {}) {
  const auto d = static_cast<unsigned>(detail::derivative_order(derivative));
  detail::require_output(out, u.size(), s.dim());
  detail::parallel_chunks(u.size(), o.threads, [&](std::size_t begin, std::size_t end) {
    detail::uniform_batch_access::run(s, u.data(), begin, end, out.data(), d, o.policy);
  });
}

/// Bézier curve at many parameters: de Casteljau per point, bit for bit bezier::operator()
/// (and bezier::derivative for derivative > 0, through the derivative curve); no allocation
/// for degree * dim < 64, one scratch vector per call otherwise.
template <scalar Real>
void eval_batch(const bezier<Real>& b, std::span<const std::type_identity_t<Real>> u,
                std::span<std::type_identity_t<Real>> out, int derivative = 0,
                batch_options o = {}) {
  if constexpr (!std::floating_point<Real>) {
    detail::plain_batch(b, u, derivative, out, o);
  } else {
    (void)detail::derivative_order(derivative);
    const bezier<Real> c = derivative == 0 ? b : b.derivative_curve(derivative);
    const std::size_t d = c.dim(), n = c.size();
    if (out.size() / d < u.size())
      throw invalid_input(detail::cat("out has ", out.size(), " values; ", u.size(),
                                      " parameters in ", d, " dimensions need ", u.size() * d));
    const interval<Real> dom{Real(0), Real(1)};
    const Real* cp = c.control_points().data();
    detail::parallel_chunks(u.size(), o.threads, [&](std::size_t begin, std::size_t end) {
      constexpr std::size_t cap = 64;
      std::array<Real, cap> stack{};
      std::vector<Real> heap(n * d > cap ? n * d : 0);
      Real* w = n * d > cap ? heap.data() : stack.data();
      std::array<Real, detail::batch_block> tmp;
      for (std::size_t i0 = begin; i0 < end; i0 += detail::batch_block) {
        const std::size_t m = std::min(detail::batch_block, end - i0);
        bool sorted = false;
        const Real* ub =
            detail::check_block(u.data() + i0, m, dom, o.policy, tmp.data(), i0, sorted);
        if (n == 4)
          detail::de_casteljau_run<Real, 4>(cp, n, d, ub, m, out.data() + i0 * d, w);
        else
          detail::de_casteljau_run<Real, 0>(cp, n, d, ub, m, out.data() + i0 * d, w);
      }
    });
  }
}

}  // namespace splinekit
