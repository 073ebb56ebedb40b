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
#include <splinekit/batch.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/detail/batch_kernels.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/detail/tridiagonal.hpp>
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
/// ppoly form needs 32 and the batch evaluator's records 64), the span found by one multiply
/// and a floor, four neighbouring coefficients per point. Build O(n) (one tridiagonal solve
/// with the constant rows 1 4 1), evaluation O(1). `columns` signals share one grid; y is
/// row-major, y[k * columns + c].
///
/// Accuracy: evaluation is a convex combination of the coefficients (the weights are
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
///     double v = s(0.3), slope = s.derivative(0.3);
///
/// Reference: de Boor, "A Practical Guide to Splines", ch. IX (B-splines on a uniform mesh);
/// Unser, "Splines: a perfect fit for signal and image processing", IEEE SPM 16 (1999).
template <std::floating_point Real>
class uniform_cubic_spline {
 public:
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
    detail::require_increasing(x, "x");  // a duplicate or unsorted x is named as such
    n_ = x.size();
    x0_ = x[0];
    hi_ = x[n_ - 1];
    h_ = (hi_ - x0_) / static_cast<Real>(n_ - 1);
    if (!(h_ > Real(0)) || !detail::is_finite(h_))
      throw invalid_input(
          detail::cat("x is not increasing: x[0] = ", x[0], ", x[", n_ - 1, "] = ", hi_));
    const Real tol = tolerance >= Real(0) ? tolerance
                                          : Real(64) * std::numeric_limits<Real>::epsilon() *
                                                std::max(std::fabs(x0_), std::fabs(hi_));
    // one compare per abscissa, the message only for the first bad one
    bool off = false;
    for (std::size_t k = 0; k < n_; ++k)
      off |= !(std::fabs(x[k] - (x0_ + static_cast<Real>(k) * h_)) <= tol);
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
  [[nodiscard]] std::size_t columns() const { return cols_; }
  [[nodiscard]] int degree() const { return 3; }
  /// c_{-1} .. c_n, columns values each: (n + 2) * columns values.
  [[nodiscard]] std::span<const Real> coefficients() const { return coef_; }

  /// The m-th derivative (m = 0: the value; m >= 4: zero) at u into out[0..columns).
  void eval(Real u, std::span<Real> out, int m = 0, boundary b = boundary::error) const {
    if (m < 0) throw invalid_input(detail::cat("derivative order = ", m, " must be >= 0"));
    if (out.size() < cols_)
      throw invalid_input(detail::cat("out has ", out.size(), " values, but columns = ", cols_));
    u = resolve(u, b);
    std::size_t k;
    const Real f = local(u, k);
    for (std::size_t c = 0; c < cols_; ++c)
      out[c] = point(coef_.data() + k * cols_ + c, cols_, f, static_cast<unsigned>(m));
  }
  /// The value at u (one column; for more, eval).
  [[nodiscard]] Real operator()(Real u, boundary b = boundary::error) const {
    return scalar_at(u, 0, b);
  }
  /// The derivative of order `order` at u (one column; for more, eval).
  [[nodiscard]] Real derivative(Real u, int order = 1, boundary b = boundary::error) const {
    return scalar_at(u, order, b);
  }

  /// The m-th derivative at every u[i] into out[i * columns + c] (m in 0..3; higher orders
  /// are zero), no allocation. Parameters are checked per block of 2048 (NaN throws,
  /// outside the domain as `o.policy`), the exception naming the index; `o.threads` share a
  /// large batch. Random parameters: the coefficients of the point 64 ahead are prefetched,
  /// so that misses overlap. Results equal eval's at the same u bit for bit.
  /// @throws invalid_input  out.size() != u.size() * columns, m < 0
  void eval(std::span<const Real> u, std::span<Real> out, int m = 0, batch_options o = {}) const {
    if (m < 0) throw invalid_input(detail::cat("derivative order = ", m, " must be >= 0"));
    if (out.size() != u.size() * cols_)
      throw invalid_input(detail::cat("out has ", out.size(), " values, but ", u.size(),
                                      " parameters need ", u.size() * cols_));
    if (u.empty()) return;
    const unsigned d = static_cast<unsigned>(m);
    detail::parallel_chunks(u.size(), o.threads, [&](std::size_t begin, std::size_t end) {
      std::array<Real, detail::batch_block> tmp;
      for (std::size_t i = begin; i < end; i += detail::batch_block) {
        const std::size_t cnt = std::min(detail::batch_block, end - i);
        bool sorted = false;
        const Real* ub =
            detail::check_block(u.data() + i, cnt, domain(), o.policy, tmp.data(), i, sorted);
        if (cols_ == 1)
          sorted ? block<false>(ub, cnt, out.data() + i, d)
                 : block<true>(ub, cnt, out.data() + i, d);
        else
          for (std::size_t q = 0; q < cnt; ++q) {
            std::size_t k;
            const Real f = local(ub[q], k);
            for (std::size_t c = 0; c < cols_; ++c)
              out[(i + q) * cols_ + c] = point(coef_.data() + k * cols_ + c, cols_, f, d);
          }
      }
    });
  }
  void eval(const std::vector<Real>& u, std::vector<Real>& out, int m = 0,
            batch_options o = {}) const {
    eval(std::span<const Real>(u), std::span<Real>(out), m, o);
  }

  /// The same spline as a B-spline of degree 3 with the uniform knots x0 + (j - 3) h,
  /// j = 0 .. n + 5 (domain [x0, x0 + (n - 1) h]; the knots as computed in Real).
  [[nodiscard]] bspline<Real> to_bspline() const {
    std::vector<Real> knots(n_ + 6);
    for (std::size_t j = 0; j < knots.size(); ++j)
      knots[j] = x0_ + (static_cast<Real>(j) - Real(3)) * h_;
    knots[n_ + 2] = hi_;  // the domain's end exactly (from abscissas it need not be x0 + (n-1) h)
    return bspline<Real>(3, std::move(knots), std::vector<Real>(coef_.begin(), coef_.end()), cols_);
  }
  /// The same spline as piecewise cubics on the breakpoints x0 + k h (the last one the
  /// domain's end), coefficients from the B-spline coefficients in closed form.
  [[nodiscard]] ppoly<Real> to_ppoly() const {
    std::vector<Real> x(n_), a((n_ - 1) * 4 * cols_);
    for (std::size_t k = 0; k < n_; ++k) x[k] = x0_ + static_cast<Real>(k) * h_;
    x[n_ - 1] = hi_;
    for (std::size_t k = 0; k + 1 < n_; ++k) {
      // the local variable is s = u - x_k, f = s / h
      const Real hk = h_;
      for (std::size_t c = 0; c < cols_; ++c) {
        const Real* p = coef_.data() + k * cols_ + c;
        const Real p0 = p[0], p1 = p[cols_], p2 = p[2 * cols_], p3 = p[3 * cols_];
        Real* r = a.data() + k * 4 * cols_ + c;
        r[0] = (p0 + Real(4) * p1 + p2) / Real(6);
        r[cols_] = (p2 - p0) / (Real(2) * hk);
        r[2 * cols_] = (p0 - Real(2) * p1 + p2) / (Real(2) * hk * hk);
        r[3 * cols_] = (p3 - p0 + Real(3) * (p1 - p2)) / (Real(6) * hk * hk * hk);
      }
    }
    return ppoly<Real>(std::move(x), std::move(a), 4, cols_);
  }

  /// Parameter u checked against the domain and mapped by the boundary policy.
  [[nodiscard]] Real resolve(Real u, boundary b) const {
    if (u >= x0_ && u <= hi_) return u;
    if (!detail::is_finite(u)) throw out_of_domain(detail::cat("u = ", u, " is not finite"));
    if (b == boundary::clamp) return u < x0_ ? x0_ : hi_;
    if (b == boundary::extrapolate) return u;
    throw out_of_domain(detail::cat("u = ", u, " is outside the domain [", x0_, ", ", hi_, "]"));
  }

 private:
  [[nodiscard]] Real scalar_at(Real u, int m, boundary b) const {
    if (cols_ != 1)
      throw invalid_input(
          detail::cat("this spline has ", cols_, " columns: evaluate it with eval(u, out)"));
    Real v;
    eval(u, std::span<Real>(&v, 1), m, b);
    return v;
  }

  /// The span k (clamped to [0, n-2]) and the local f = t - k of u (f outside [0, 1] only
  /// when extrapolating).
  [[nodiscard]] Real local(Real u, std::size_t& k) const noexcept {
    const Real t = (u - x0_) * inv_h_;
    const Real top = static_cast<Real>(n_ - 2);
    const Real kf = span_of(t, top);
    k = static_cast<std::size_t>(kf);
    return t - kf;
  }

  /// floor(t) clamped to [0, top], for finite t: truncation, which equals floor for t >= 0,
  /// after the clamps, so that huge t cannot overflow the conversion (one instruction in
  /// every SSE2 build; std::floor is a library call without SSE4.1).
  [[nodiscard]] static Real span_of(Real t, Real top) noexcept {
    const Real c = t < top ? t : top;
    return c > Real(0) ? static_cast<Real>(static_cast<long long>(c)) : Real(0);
  }

  /// The m-th derivative from the four coefficients p[0], p[s], p[2s], p[3s] at local f.
  [[nodiscard]] Real point(const Real* p, std::size_t s, Real f, unsigned m) const noexcept {
    const Real p0 = p[0], p1 = p[s], p2 = p[2 * s], p3 = p[3 * s];
    const Real g = Real(1) - f;
    switch (m) {
      case 0: {
        const Real f2 = f * f, g2 = g * g;
        const Real w1 = Real(4) - Real(6) * f2 + Real(3) * f2 * f;
        const Real w2 = Real(4) - Real(6) * g2 + Real(3) * g2 * g;
        return (p0 * (g2 * g) + p1 * w1 + p2 * w2 + p3 * (f2 * f)) * Real(1.0 / 6.0);
      }
      case 1: {
        const Real w1 = f * (Real(9) * f - Real(12)), w2 = g * (Real(12) - Real(9) * g);
        return (p3 * (Real(3) * f * f) - p0 * (Real(3) * g * g) + p1 * w1 + p2 * w2) *
               (Real(1.0 / 6.0) * inv_h_);
      }
      case 2:
        return (p0 * g + p1 * (Real(3) * f - Real(2)) + p2 * (Real(3) * g - Real(2)) + p3 * f) *
               (inv_h_ * inv_h_);
      case 3:
        return (p3 - p0 + Real(3) * (p1 - p2)) * (inv_h_ * inv_h_ * inv_h_);
      default:
        return Real(0);
    }
  }

  /// One block of one-column points. Random: prefetch the coefficients `ahead` points on.
  /// Values of doubles in AVX-512 builds go 8 at a time first (permutes for sorted groups,
  /// gathers otherwise); the scalar loop takes the rest.
  template <bool Random>
  void block(const Real* u, std::size_t cnt, Real* out, unsigned m) const noexcept {
    constexpr std::size_t ahead = 64;
    const Real* c = coef_.data();
    std::size_t i = 0;
#if defined(SPLINEKIT_AVX512_KERNELS)
    if (m == 0) {
      if constexpr (std::is_same_v<Real, double>) {
        const Real x0 = x0_, ih = inv_h_, top = static_cast<Real>(n_ - 2);
        // 8 points at a time, the coefficients by four gathers; the same operations as
        // point(., 0) in the scalar loop below (vector operators: the build contracts them alike)
        const __m512d vx0 = _mm512_set1_pd(x0), vih = _mm512_set1_pd(ih);
        const __m512d vtop = _mm512_set1_pd(top), zero = _mm512_setzero_pd();
        const __m512d one = _mm512_set1_pd(1.0), four = _mm512_set1_pd(4.0);
        const __m512d six = _mm512_set1_pd(6.0), three = _mm512_set1_pd(3.0);
        const __m512d sixth = _mm512_set1_pd(1.0 / 6.0);
        for (; i + 8 <= cnt; i += 8) {
          if constexpr (Random) {
            for (std::size_t q = i + ahead; q < i + ahead + 8 && q < cnt; ++q) {
              std::size_t kp;
              (void)local(u[q], kp);
              __builtin_prefetch(c + kp, 0, 3);
              __builtin_prefetch(c + kp + 3, 0, 3);
            }
          }
          const __m512d t = (_mm512_loadu_pd(u + i) - vx0) * vih;
          // the masked forms with explicit sources: GCC 12 warns about the unmasked ones'
          // undefined source operands (-Wmaybe-uninitialized)
          __m512d kf =
              _mm512_mask_roundscale_pd(zero, 0xFF, t, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
          kf = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(kf, zero, _CMP_LT_OQ), kf, zero);
          kf = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(kf, vtop, _CMP_GT_OQ), kf, vtop);
          const __m512i k = _mm512_mask_cvttpd_epi64(_mm512_setzero_si512(), 0xFF, kf);
          __m512d p0, p1, p2, p3;
          bool gather = true;
          if constexpr (!Random) {
            // sorted: when the 8 points lie within 5 spans, their coefficients are all in
            // c[k0 .. k0 + 7], one load, and each lane's four come by permutes
            std::size_t k0, k7;  // the spans of lanes 0 and 7, as the lanes compute them
            (void)local(u[i], k0);
            (void)local(u[i + 7], k7);
            if (k7 - k0 <= 4 && k0 + 8 <= n_ + 2) {
              const __m512d win = _mm512_loadu_pd(c + k0);
              const __m512i d = _mm512_sub_epi64(k, _mm512_set1_epi64(static_cast<long long>(k0)));
              const __m512i o1 = _mm512_set1_epi64(1);
              p0 = _mm512_mask_permutexvar_pd(zero, 0xFF, d, win);
              p1 = _mm512_mask_permutexvar_pd(zero, 0xFF, _mm512_add_epi64(d, o1), win);
              p2 = _mm512_mask_permutexvar_pd(zero, 0xFF, _mm512_add_epi64(d, _mm512_set1_epi64(2)),
                                              win);
              p3 = _mm512_mask_permutexvar_pd(zero, 0xFF, _mm512_add_epi64(d, _mm512_set1_epi64(3)),
                                              win);
              gather = false;
            }
          }
          if (gather) {
            p0 = _mm512_mask_i64gather_pd(zero, 0xFF, k, c, 8);
            p1 = _mm512_mask_i64gather_pd(zero, 0xFF, k, c + 1, 8);
            p2 = _mm512_mask_i64gather_pd(zero, 0xFF, k, c + 2, 8);
            p3 = _mm512_mask_i64gather_pd(zero, 0xFF, k, c + 3, 8);
          }
          const __m512d f = t - kf, g = one - f;
          const __m512d f2 = f * f, g2 = g * g;
          const __m512d w1 = four - six * f2 + three * f2 * f;
          const __m512d w2 = four - six * g2 + three * g2 * g;
          _mm512_storeu_pd(out + i, (p0 * (g2 * g) + p1 * w1 + p2 * w2 + p3 * (f2 * f)) * sixth);
        }
      }
    }
#endif
    // the rest (and every point of derivatives, of other types, of builds without AVX-512)
    for (; i < cnt; ++i) {
      if constexpr (Random) {
        if (i + ahead < cnt) {
          std::size_t kp;
          (void)local(u[i + ahead], kp);
          __builtin_prefetch(c + kp, 0, 3);
          __builtin_prefetch(c + kp + 3, 0, 3);  // the fourth may sit on the next line
        }
      }
      std::size_t k;
      const Real f = local(u[i], k);
      out[i] = point(c + k, 1, f, m);
    }
  }

  /// Solves for the coefficients (detail: the rows below) and checks the inputs.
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
    detail::require_end_value(left, C, "left");
    detail::require_end_value(right, C, "right");
    detail::require_finite(y, "y");
    coef_.resize((n + 2) * C);
    if (left.kind == K::periodic) {
      for (std::size_t c = 0; c < C; ++c)
        if (!(y[c] == y[(n - 1) * C + c]))
          throw invalid_input(detail::cat("periodic: y[0] = ", y[c], " but y[", n - 1,
                                          "] = ", y[(n - 1) * C + c], " (column ", c, ")"));
      build_periodic(y);
      return;
    }
    if (nak && n < 4) {
      build_from_ppoly(y, left, right);  // a line or a parabola: cubic_spline's special cases
      return;
    }
    for (std::size_t c = 0; c < C; ++c) build_column(y, c, left, right);
  }

  // Any C2 cubic spline on the grid from its second derivatives M_k at the nodes:
  // c_k = y_k - h^2 M_k / 6, c_{-1} = 2 c_0 - c_1 + h^2 M_0, c_n = 2 c_{n-1} - c_{n-2} + h^2
  // M_{n-1}.
  void build_from_ppoly(std::span<const Real> y, const cubic_end<Real>& left,
                        const cubic_end<Real>& right) {
    const std::size_t n = n_, C = cols_;
    std::vector<Real> x(n);
    for (std::size_t k = 0; k < n; ++k) x[k] = x0_ + static_cast<Real>(k) * h_;
    x[n - 1] = hi_;
    const ppoly<Real> p = cubic_spline(std::span<const Real>(x), y, C, left, right);
    const Real h2 = h_ * h_;
    std::vector<Real> m(C);
    for (std::size_t k = 0; k < n; ++k) {
      p.eval(x[k], m, 2);
      for (std::size_t c = 0; c < C; ++c)
        coef_[(k + 1) * C + c] = y[k * C + c] - h2 * m[c] / Real(6);
      if (k == 0)
        for (std::size_t c = 0; c < C; ++c) coef_[c] = h2 * m[c];  // completed below
      if (k == n - 1)
        for (std::size_t c = 0; c < C; ++c) coef_[(n + 1) * C + c] = h2 * m[c];
    }
    for (std::size_t c = 0; c < C; ++c) {
      coef_[c] += Real(2) * coef_[C + c] - coef_[2 * C + c];
      coef_[(n + 1) * C + c] += Real(2) * coef_[n * C + c] - coef_[(n - 1) * C + c];
    }
  }

  // Unknowns z_k = c_k, k = 0 .. n-1 (stored at coef_[(k + 1) * C + c]); interior rows
  // z_{k-1} + 4 z_k + z_{k+1} = 6 y_k. End rows, from s(x_0) = y_0 and the condition:
  //   natural / s'' = v:  z_0 = y_0 - h^2 v / 6;              c_{-1} = 2 z_0 - z_1 + h^2 v
  //   s' = v:             4 z_0 + 2 z_1 = 6 y_0 + 2 h v;      c_{-1} = z_1 - 2 h v
  //   not-a-knot:         z_1 = (8 y_1 - y_0 - y_2) / 6 (s''' continuous at x_1 with row 1),
  //                       then z_0 = y_0 - 2 y_1 + y_2 + 2 z_1 - z_2, c_{-1} = 6 y_0 - 4 z_0 - z_1
  // and the mirror images at the right end. Thomas' algorithm on the rows between the known
  // unknowns; its pivots tend to 2 + sqrt(3), so they stop being recomputed once they repeat.
  void build_column(std::span<const Real> y, std::size_t c, const cubic_end<Real>& left,
                    const cubic_end<Real>& right) {
    using K = cubic_end_kind;
    const std::size_t n = n_, C = cols_;
    auto Y = [&](std::size_t k) { return y[k * C + c]; };
    auto Z = [&](std::size_t k) -> Real& { return coef_[(k + 1) * C + c]; };
    const Real h = h_, h2 = h_ * h_;
    const Real lv = detail::end_value(left, c), rv = detail::end_value(right, c);
    // rows [a, b] are solved; each end row: (diag, off, rhs) with off the coefficient of the
    // inner neighbour; a known unknown is a row (1, 0, value)
    std::size_t a = 0, b = n - 1;
    Real d0, e0, r0, d1, e1, r1;
    auto end_row = [&](K kind, Real v, Real y0, Real& d, Real& e, Real& r, Real y1, Real y2,
                       bool lo, std::size_t& at) {
      switch (kind) {
        case K::natural:
        case K::second_derivative:
          d = Real(1), e = Real(0), r = y0 - h2 * v / Real(6);
          return;
        case K::first_derivative:
          // right end: s'(x_{n-1}) = v gives 2 z_{n-2} + 4 z_{n-1} = 6 y_{n-1} - 2 h v
          d = Real(4), e = Real(2), r = Real(6) * y0 + (lo ? Real(2) : Real(-2)) * h * v;
          return;
        default:  // not-a-knot: the row of z_1 (z_{n-2}), z_0 (z_{n-1}) after the solve
          d = Real(1), e = Real(0), r = (Real(8) * y1 - y0 - y2) / Real(6);
          at = lo ? 1 : n - 2;
          return;
      }
    };
    end_row(left.kind, lv, Y(0), d0, e0, r0, Y(1), Y(std::min<std::size_t>(2, n - 1)), true, a);
    end_row(right.kind, rv, Y(n - 1), d1, e1, r1, Y(n - 2), Y(n >= 3 ? n - 3 : 0), false, b);
    {
      // (a < b: not-a-knot needs n >= 4, so its known rows 1 and n-2 differ)
      // forward: z_k' = (rhs_k - lower_k z_{k-1}') / p_k, ratio_k = upper_k / p_k
      // rows a (d0, upper e0), a+1 .. b-1 (1, 4, 1), b (lower e1, d1)
      Real p = d0, ratio = e0 / p;
      Z(a) = r0 / p;
      // the interior pivots 4 - ratio converge to 2 + sqrt(3): recomputed until they repeat
      bool settled = false;
      std::vector<Real> ratios;  // the unsettled rows' ratios (a few dozen)
      std::size_t k = a + 1;
      for (; k < b && !settled; ++k) {
        const Real nr = Real(1) / (Real(4) - ratio);
        settled = nr == ratio || ratios.size() >= 63;  // (a 2-cycle of roundings ends too)
        ratio = nr;
        ratios.push_back(ratio);
        Z(k) = (Real(6) * Y(k) - Z(k - 1)) * ratio;
      }
      // settled rows: one multiply-add on the chain per row (6 y_k / p off it)
      const Real* yc = y.data() + c;
      Real* zc = coef_.data() + C + c;  // zc[k * C] = z_k
      if (k < b) forward_settled(yc, zc, C, k, b, Real(6) * ratio, ratio, Z(k - 1));
      p = d1 - e1 * ratio;  // >= 3: the rows are diagonally dominant, no pivot can fail
      Z(b) = (r1 - e1 * Z(b - 1)) / p;
      // back: z_k = z_k' - ratio_k z_{k+1}; ratio_a = e0 / d0, ratio_{a+1+j} = ratios[j]
      // until settled, then the settled ratio
      const std::size_t unsettled_end = a + 1 + ratios.size();  // first row of the settled ratio
      const std::size_t lo = std::max(unsettled_end, a + 1);
      if (lo < b) back_settled(zc, C, lo, b, ratio, Z(b));
      for (k = std::min(lo, b) - 1; k > a; --k) Z(k) -= ratios[k - a - 1] * Z(k + 1);
      Z(a) -= (e0 / d0) * Z(a + 1);
    }
    // the ends: not-a-knot's outer unknowns, then the coefficients beyond the grid
    if (left.kind == K::not_a_knot) Z(0) = Y(0) - Real(2) * Y(1) + Y(2) + Real(2) * Z(1) - Z(2);
    if (right.kind == K::not_a_knot)
      Z(n - 1) = Y(n - 1) - Real(2) * Y(n - 2) + Y(n - 3) + Real(2) * Z(n - 2) - Z(n - 3);
    Real& cm = coef_[c];
    Real& cp = coef_[(n + 1) * C + c];
    switch (left.kind) {
      case K::first_derivative:
        cm = Z(1) - Real(2) * h * lv;
        break;
      case K::not_a_knot:
        cm = Real(6) * Y(0) - Real(4) * Z(0) - Z(1);
        break;
      default:
        cm = Real(2) * Z(0) - Z(1) + h2 * lv;
        break;
    }
    switch (right.kind) {
      case K::first_derivative:
        cp = Z(n - 2) + Real(2) * h * rv;
        break;
      case K::not_a_knot:
        cp = Real(6) * Y(n - 1) - Real(4) * Z(n - 1) - Z(n - 2);
        break;
      default:
        cp = Real(2) * Z(n - 1) - Z(n - 2) + h2 * rv;
        break;
    }
  }

  // The settled part of Thomas' sweeps is a linear recurrence whose memory decays by the
  // settled ratio r = 2 - sqrt(3) ~ 0.268 per row. Long runs are cut into `lanes` pieces
  // that run interleaved (independent multiply-add chains instead of one); a piece other
  // than the first starts `warm` rows early from 0, which leaves an error of r^warm ~ 1e-146
  // of the values `warm` rows away: nothing in double unless the data spans 146 decades
  // within 256 samples. Results depend on n only, not on the machine or the threads.
  static constexpr std::size_t lanes = 8, warm = 256;

  /// z'_k = s y_k - r z'_{k-1} for k in [k0, b), z'_{k0-1} = zp given; y[k * C], z[k * C].
  static void forward_settled(const Real* y, Real* z, std::size_t C, std::size_t k0, std::size_t b,
                              Real s, Real r, Real zp) {
    const std::size_t len = b - k0;
    if (len < lanes * 4 * warm) {
      for (std::size_t k = k0; k < b; ++k) z[k * C] = zp = s * y[k * C] - r * zp;
      return;
    }
    const std::size_t L = len / lanes;  // the last piece takes the remainder too
    std::array<Real, lanes> acc{};
    acc[0] = zp;
    for (std::size_t w = warm; w > 0; --w)
      for (std::size_t j = 1; j < lanes; ++j) {
        const std::size_t k = k0 + j * L - w;
        acc[j] = s * y[k * C] - r * acc[j];
      }
    for (std::size_t i = 0; i < L; ++i)
      for (std::size_t j = 0; j < lanes; ++j) {
        const std::size_t k = k0 + j * L + i;
        z[k * C] = acc[j] = s * y[k * C] - r * acc[j];
      }
    Real t = acc[lanes - 1];
    for (std::size_t k = k0 + lanes * L; k < b; ++k) z[k * C] = t = s * y[k * C] - r * t;
  }

  /// z_k = z'_k - r z_{k+1} for k from b - 1 down to lo, in place, z_b = zn given.
  static void back_settled(Real* z, std::size_t C, std::size_t lo, std::size_t b, Real r, Real zn) {
    const std::size_t len = b - lo;
    if (len < lanes * 4 * warm) {
      for (std::size_t k = b; k-- > lo;) z[k * C] = zn = z[k * C] - r * zn;
      return;
    }
    const std::size_t L = len / lanes;  // pieces [lo + jL, lo + (j+1)L); the last to b
    std::array<Real, lanes> acc{};
    // the last piece's extra rows first (its top; the warm-ups below read its bottom)
    for (std::size_t k = b; k-- > lo + lanes * L;) z[k * C] = zn = z[k * C] - r * zn;
    acc[lanes - 1] = zn;
    // warm-ups from 0, `warm` rows above each lower piece, on the rows' z' values
    for (std::size_t w = warm; w > 0; --w)
      for (std::size_t j = 0; j + 1 < lanes; ++j) {
        const std::size_t k = lo + (j + 1) * L + w - 1;
        acc[j] = z[k * C] - r * acc[j];
      }
    for (std::size_t i = L; i-- > 0;)
      for (std::size_t j = 0; j < lanes; ++j) {
        const std::size_t k = lo + j * L + i;
        z[k * C] = acc[j] = z[k * C] - r * acc[j];
      }
  }

  // Periodic: z_0 .. z_{n-2} on the cyclic rows z_{k-1} + 4 z_k + z_{k+1} = 6 y_k (indices
  // mod n - 1); z_{n-1} = z_0, c_{-1} = z_{n-2}, c_n = z_1.
  void build_periodic(std::span<const Real> y) {
    const std::size_t m = n_ - 1, C = cols_;
    if (m == 2) {
      // two unknowns, each row z_0 + 4 z_1 + z_0: the 2x2 system [4 2; 2 4]
      for (std::size_t c = 0; c < C; ++c) {
        const Real y0 = y[c], y1 = y[C + c];
        const Real z0 = (Real(4) * y0 - Real(2) * y1) / Real(2),
                   z1 = (Real(4) * y1 - Real(2) * y0) / Real(2);
        coef_[C + c] = z0, coef_[2 * C + c] = z1, coef_[3 * C + c] = z0;
        coef_[c] = z1, coef_[(n_ + 1) * C + c] = z1;
      }
      return;
    }
    std::vector<Real> lo(m, Real(1)), di(m, Real(4)), up(m, Real(1)), r(m * C);
    for (std::size_t k = 0; k < m; ++k)
      for (std::size_t c = 0; c < C; ++c) r[k * C + c] = Real(6) * y[k * C + c];
    detail::solve_cyclic_tridiagonal(std::move(lo), std::move(di), std::move(up),
                                     std::span<Real>(r), C);
    for (std::size_t c = 0; c < C; ++c) {
      for (std::size_t k = 0; k < m; ++k) coef_[(k + 1) * C + c] = r[k * C + c];
      coef_[n_ * C + c] = r[c];            // z_{n-1} = z_0
      coef_[c] = r[(m - 1) * C + c];       // c_{-1} = z_{n-2}
      coef_[(n_ + 1) * C + c] = r[C + c];  // c_n = z_1
    }
  }

  Real x0_ = Real(0), h_ = Real(1), inv_h_ = Real(1), hi_ = Real(0);
  std::size_t n_ = 0, cols_ = 1;
  detail::uninit_vector<Real> coef_;  // every value written by build
};

}  // namespace splinekit
