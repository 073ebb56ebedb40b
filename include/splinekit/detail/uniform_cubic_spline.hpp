// SPDX-License-Identifier: MIT
#pragma once
// The algorithms of uniform_cubic_spline.hpp: evaluation on the grid (span, local variable,
// the four B-spline weights, the block loops; AVX2 and AVX-512 groups in batch_avx2.hpp and
// batch_avx512.hpp) and the solvers for the coefficients (Thomas' algorithm on the rows 1 4 1
// with settled pivots, periodic, and the short not-a-knot cases through cubic_spline). The
// block loop and the column solver run at the dispatcher's level (detail/dispatch.hpp).
// Not API.

#include <algorithm>
#include <array>
#include <concepts>
#include <cstddef>
#include <span>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/detail/batch_avx2.hpp>
#include <splinekit/detail/batch_avx512.hpp>
#include <splinekit/detail/batch_check.hpp>
#include <splinekit/detail/platform.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/detail/tridiagonal.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/ppoly.hpp>
#include <type_traits>
#include <utility>
#include <vector>

namespace splinekit::detail {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

/// Evaluation of a uniform cubic spline: grid start x0_, 1 / h inv_h_, n_ samples, the
/// coefficients c_ (c_{-1} at c_[0]); for the values at the grid points the spacing h_, the
/// domain's end hi_ and the samples y_ (y_[k * cols + c]); a view, made on the fly by the
/// spline's members.
template <std::floating_point Real>
struct uniform_cubic_eval {
  Real x0_, inv_h_;
  std::size_t n_;
  const Real* c_;
  Real h_, hi_;
  const Real* y_;
  Real near_;  // |t - k| at a grid point is at most this (uniform_cubic_spline::build)

  /// Whether u, at span k (clamped to [0, n-2]) and local f (local(u, k)), is a grid point:
  /// x0 + r h for r = k + (f >= 1/2) <= n-2 (as breakpoints() computes it) or the domain's
  /// end hi (r = n-1, where k = n-2 and f ~ 1). r then indexes the sample that u returns
  /// exactly (issue 19: the kernel's (c_{k-1} + 4 c_k + c_{k+1}) / 6 is y_k only to rounding).
  /// The same operations in the vector kernels (batch_avx2.hpp, batch_avx512.hpp), so that
  /// every level selects alike.
  [[nodiscard]] bool key(Real u, std::size_t k, Real f, std::size_t& r) const noexcept {
    const bool up = f >= Real(0.5);
    r = k + (up ? 1 : 0);
    const Real top = static_cast<Real>(n_ - 2);
    const Real rf = static_cast<Real>(k) + (up ? Real(1) : Real(0));
    return u == x0_ + (rf < top ? rf : top) * h_ || u == hi_;
  }

  /// The value at u (span k, local f from local(u, k)) of column `col` of `cols`: the sample
  /// at a grid point, else the kernel's.
  [[nodiscard]] Real value(Real u, std::size_t k, Real f, std::size_t col,
                           std::size_t cols) const noexcept {
    const Real v = point(c_ + k * cols + col, cols, f, 0);
    if (!(f <= near_ || f >= Real(1) - near_)) return v;  // far from every grid point
    std::size_t r;
    return key(u, k, f, r) ? y_[r * cols + col] : v;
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

  /// The m-th derivative at u[begin, end) into out (`cols` values per point; indices into
  /// both, errors name them), checked block by block against `dom` under `policy`, at the
  /// active level (the checks and the block loops alike).
  void range(const Real* u, std::size_t begin, std::size_t end, Real* out, unsigned m,
             interval<Real> dom, boundary policy, std::size_t cols) const {
#if defined(SPLINEKIT_DISPATCH)
    if constexpr (std::is_same_v<Real, double> || std::is_same_v<Real, float>) {
      switch (active_isa()) {
        case isa::v4:
          return range_v4(u, begin, end, out, m, dom, policy, cols);
        case isa::v3:
          return range_v3(u, begin, end, out, m, dom, policy, cols);
        default:
          break;
      }
    }
#endif
    range_at<static_cast<isa>(SPLINEKIT_NATIVE_ISA)>(u, begin, end, out, m, dom, policy, cols);
  }
#if defined(SPLINEKIT_DISPATCH)
  SPLINEKIT_KERNEL_V3 void range_v3(const Real* u, std::size_t begin, std::size_t end, Real* out,
                                    unsigned m, interval<Real> dom, boundary policy,
                                    std::size_t cols) const {
    range_at<isa::v3>(u, begin, end, out, m, dom, policy, cols);
  }
  SPLINEKIT_KERNEL_V4 void range_v4(const Real* u, std::size_t begin, std::size_t end, Real* out,
                                    unsigned m, interval<Real> dom, boundary policy,
                                    std::size_t cols) const {
    range_at<isa::v4>(u, begin, end, out, m, dom, policy, cols);
  }
#endif
  template <isa L>
  void range_at(const Real* u, std::size_t begin, std::size_t end, Real* out, unsigned m,
                interval<Real> dom, boundary policy, std::size_t cols) const {
    std::array<Real, batch_block> tmp;
    for (std::size_t i = begin; i < end; i += batch_block) {
      const std::size_t cnt = std::min(batch_block, end - i);
      bool sorted = false;
      const Real* ub = check_block(u + i, cnt, dom, policy, tmp.data(), i, sorted);
      if (cols == 1)
        sorted ? block_at<false, L>(ub, cnt, out + i, m) : block_at<true, L>(ub, cnt, out + i, m);
      else
        for (std::size_t q = 0; q < cnt; ++q) {
          std::size_t k;
          const Real f = local(ub[q], k);
          for (std::size_t c = 0; c < cols; ++c)
            out[(i + q) * cols + c] =
                m == 0 ? value(ub[q], k, f, c, cols) : point(c_ + k * cols + c, cols, f, m);
        }
    }
  }

  /// One block of one-column points at level L (Random: prefetch the coefficients `ahead`
  /// points on): values of doubles go 8 (v4: permutes for sorted groups, gathers
  /// otherwise) or 4 (v3: broadcasts for sorted groups in one span, gathers otherwise) at a
  /// time first; the scalar loop takes the rest.
  template <bool Random, isa L>
  void block_at(const Real* u, std::size_t cnt, Real* out, unsigned m) const noexcept {
    constexpr std::size_t ahead = 64;
    const Real* c = c_;
    std::size_t i = 0;
#if defined(SPLINEKIT_AVX512_KERNELS)
    if constexpr (L == isa::v4 && std::is_same_v<Real, double>)
      if (m == 0) i = uniform_cubic_values8<Random>(*this, c, u, cnt, out);
#endif
#if defined(SPLINEKIT_AVX2_KERNELS)
    if constexpr (L == isa::v3 && std::is_same_v<Real, double>)
      if (m == 0) i = uniform_cubic_values4<Random>(*this, c, u, cnt, out);
#endif
    // the rest (and every point of derivatives, of other types, of the baseline)
    for (; i < cnt; ++i) {
      if constexpr (Random) {
        if (i + ahead < cnt) {
          std::size_t kp;
          (void)local(u[i + ahead], kp);
          prefetch_read(c + kp);
          prefetch_read(c + kp + 3);  // the fourth may sit on the next line
        }
      }
      std::size_t k;
      const Real f = local(u[i], k);
      out[i] = m == 0 ? value(u[i], k, f, 0, 1) : point(c + k, 1, f, m);
    }
  }
};

/// The coefficient solvers of uniform_cubic_spline: on grid x0_ + k h_ (the domain's end hi_)
/// with n_ samples of cols_ columns, into coef_ ((n_ + 2) cols_ values, sized by the caller).
template <std::floating_point Real>
struct uniform_cubic_solver {
  Real x0_, h_, hi_;
  std::size_t n_, cols_;
  uninit_vector<Real>& coef_;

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
#if defined(SPLINEKIT_DISPATCH)
    switch (active_isa()) {
      case isa::v4:
        return build_column_v4(y, c, left, right);
      case isa::v3:
        return build_column_v3(y, c, left, right);
      default:
        break;
    }
#endif
    build_column_at(y, c, left, right);
  }
#if defined(SPLINEKIT_DISPATCH)
  SPLINEKIT_KERNEL_V3 void build_column_v3(std::span<const Real> y, std::size_t c,
                                           const cubic_end<Real>& left,
                                           const cubic_end<Real>& right) {
    build_column_at(y, c, left, right);
  }
  SPLINEKIT_KERNEL_V4 void build_column_v4(std::span<const Real> y, std::size_t c,
                                           const cubic_end<Real>& left,
                                           const cubic_end<Real>& right) {
    build_column_at(y, c, left, right);
  }
#endif
  /// build_column compiled for the caller's level (no intrinsics: the settled sweeps'
  /// interleaved chains vectorize).
  void build_column_at(std::span<const Real> y, std::size_t c, const cubic_end<Real>& left,
                       const cubic_end<Real>& right) {
    using K = cubic_end_kind;
    const std::size_t n = n_, C = cols_;
    auto Y = [&](std::size_t k) { return y[k * C + c]; };
    auto Z = [&](std::size_t k) -> Real& { return coef_[(k + 1) * C + c]; };
    const Real h = h_, h2 = h_ * h_;
    const Real lv = end_value(left, c), rv = end_value(right, c);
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
    solve_cyclic_tridiagonal(std::move(lo), std::move(di), std::move(up), std::span<Real>(r), C);
    for (std::size_t c = 0; c < C; ++c) {
      for (std::size_t k = 0; k < m; ++k) coef_[(k + 1) * C + c] = r[k * C + c];
      coef_[n_ * C + c] = r[c];            // z_{n-1} = z_0
      coef_[c] = r[(m - 1) * C + c];       // c_{-1} = z_{n-2}
      coef_[(n_ + 1) * C + c] = r[C + c];  // c_n = z_1
    }
  }
};

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
