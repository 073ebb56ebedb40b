// SPDX-License-Identifier: MIT
#pragma once
// The step every C1 piecewise cubic shares: values y_i and slopes s_i at strictly increasing
// x_i give, on each segment, the Hermite cubic in s = u - x_i (ascending powers). (The input
// checks of the function-data constructors live in validate.hpp.)

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/ppoly.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/scalar.hpp>
#include <string_view>
#include <utility>
#include <vector>

namespace splinekit::detail {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

/// Appends the four Hermite coefficients a_0..a_3 of one column of one segment of width h
/// (values y0, y1, end slopes s0, s1) to a[0], a[stride], a[2 stride], a[3 stride]. The one
/// formula every Hermite constructor uses, so that all of them round identically.
/// `slope` must be the chord slope (y1 - y0) / h, computed exactly so. One division (1 / h)
/// and products instead of three divisions: a long spline's build is bound by its divisions
/// (docs/benchmarks.md); each product differs from the quotient by at most an ulp, and
/// exact Real gives the same exact values. Where rh = 1 / h is not a normal number (h below
/// 1 / max, a subnormal width, or above 1 / min) the three divisions are used instead (a
/// flat segment would give 0 * inf): hermite_segment_from_slope chooses. The cubic spline's
/// lanes call hermite_segment_by_products alone (a branch there costs 15-40 % of the W3
/// build) and hand any non-finite result to the serial sweep, which chooses.
template <scalar Real>
[[nodiscard]] inline bool hermite_reciprocal_usable(const Real& rh) {
  if constexpr (std::floating_point<Real>) {
    // two compares, no short circuit (a loop over this vectorizes)
    const Real m = rh < Real(0) ? -rh : rh;
    return static_cast<bool>(static_cast<unsigned>(m >= std::numeric_limits<Real>::min()) &
                             static_cast<unsigned>(m <= std::numeric_limits<Real>::max()));
  } else {
    return true;
  }
}
/// True when v is a nonzero number below the normal range (exact types: never).
template <scalar Real>
[[nodiscard]] inline bool subnormal_nonzero(const Real& v) {
  if constexpr (std::floating_point<Real>) {
    const Real m = v < Real(0) ? -v : v;
    return static_cast<bool>(static_cast<unsigned>(m < std::numeric_limits<Real>::min()) &
                             static_cast<unsigned>(v != Real(0)));
  } else {
    (void)v;
    return false;
  }
}

/// True when q = num / d (|d| > 1) lost a normal, nonzero num to the subnormal range or zero.
template <scalar Real>
[[nodiscard]] inline bool quotient_underflowed(const Real& num, const Real& q) {
  // bitwise, not short-circuit: no branch in the loops that call this for every segment
  return static_cast<bool>(
      static_cast<unsigned>(!subnormal_nonzero(num)) & static_cast<unsigned>(num != Real(0)) &
      (static_cast<unsigned>(q == Real(0)) | static_cast<unsigned>(subnormal_nonzero(q))));
}

/// K8's underflow half (docs/robustness.md): whether the Hermite coefficients of a segment of
/// width h with chord slope `slope` and end slopes s0, s1 leave the normal range although
/// the data are normal numbers, i.e. whether a division by a wide span (h > 1) turns a
/// normal numerator into a subnormal or zero coefficient (a_3 ~ dy / h^3: keys {0, 1e110}
/// through 0 and 1 lose a_3 = -2e-330 and give 0.75 for 0.5 at the midpoint), or the chord
/// slope itself is subnormal. The constructors report it as numerical_error; exact types
/// never lose anything.
template <scalar Real>
[[nodiscard]] inline bool hermite_underflows(const Real& h, const Real& slope, const Real& s0,
                                             const Real& s1) {
  if constexpr (std::floating_point<Real>) {
    const Real tn = s0 + s1 - slope - slope, t = tn / h, q = slope - s0;
    return static_cast<bool>(static_cast<unsigned>(subnormal_nonzero(slope)) |
                             static_cast<unsigned>(quotient_underflowed(tn, t)) |
                             static_cast<unsigned>(quotient_underflowed(q, Real(q / h))) |
                             static_cast<unsigned>(quotient_underflowed(t, Real(t / h))));
  } else {
    (void)h, (void)slope, (void)s0, (void)s1;
    return false;
  }
}

/// The numerical_error of hermite_underflows for segment k of [x0, x1].
template <scalar Real>
[[noreturn]] void throw_hermite_underflow(std::string_view method, std::size_t k, const Real& x0,
                                          const Real& x1) {
  throw numerical_error(cat(method, ": segment ", k, " from x = ", x0, " to ", x1, " (width ",
                            Real(x1 - x0),
                            ") is so wide for its change of value that its cubic coefficients "
                            "(~ dy / width^3) underflow the double range; rescale x"));
}

template <scalar Real>
inline void hermite_segment_by_products(const Real& rh, const Real& y0, const Real& slope,
                                        const Real& s0, const Real& s1, Real* a,
                                        std::size_t stride) {
  const Real t = (s0 + s1 - slope - slope) * rh;
  a[0] = y0;
  a[stride] = s0;
  a[2 * stride] = (slope - s0) * rh - t;
  a[3 * stride] = t * rh;
}
template <scalar Real>
inline void hermite_segment_by_division(const Real& h, const Real& y0, const Real& slope,
                                        const Real& s0, const Real& s1, Real* a,
                                        std::size_t stride) {
  const Real t = (s0 + s1 - slope - slope) / h;
  a[0] = y0;
  a[stride] = s0;
  a[2 * stride] = (slope - s0) / h - t;
  a[3 * stride] = t / h;
}
template <scalar Real>
inline void hermite_segment_from_slope(const Real& h, const Real& y0, const Real& slope,
                                       const Real& s0, const Real& s1, Real* a,
                                       std::size_t stride) {
  const Real rh = Real(1) / h;
  if (hermite_reciprocal_usable(rh))
    hermite_segment_by_products(rh, y0, slope, s0, s1, a, stride);
  else
    hermite_segment_by_division(h, y0, slope, s0, s1, a, stride);
}
template <scalar Real>
inline void hermite_segment(const Real& h, const Real& y0, const Real& y1, const Real& s0,
                            const Real& s1, Real* a, std::size_t stride) {
  hermite_segment_from_slope(h, y0, Real((y1 - y0) / h), s0, s1, a, stride);
}

/// The checked ppoly of Hermite cubics (breakpoints x, `cols` columns) whose coefficients
/// may have overflowed for valid input: a large change of value over a tiny span makes
/// a_3 ~ dy / h^3 leave the double range although every value of the curve is representable
/// (K8, docs/robustness.md). That is numerical_error naming the segment, not the checked
/// constructor's invalid_input about a coefficient the caller never passed; any other
/// failure of the checked constructor (a span wider than the largest finite value) is its own.
template <scalar Real>
[[nodiscard]] ppoly<Real> checked_hermite_ppoly(uninit_vector<Real> x, uninit_vector<Real> coef,
                                                std::size_t cols, std::string_view method) {
  const std::size_t n = x.size() - 1, seg = 4 * cols;
  if (all_finite(std::span<const Real>(coef)))
    return ppoly<Real>(std::move(x), std::move(coef), 4, cols);
  bool widths = true;
  for (std::size_t k = 0; k < n && widths; ++k) widths = is_finite(Real(x[k + 1] - x[k]));
  if (widths)
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t j = 0; j < seg; ++j)
        if (!is_finite(coef[k * seg + j]))
          throw numerical_error(cat(method, ": segment ", k, " from x = ", x[k], " to ", x[k + 1],
                                    " (width ", Real(x[k + 1] - x[k]), ") gives ",
                                    coef[k * seg + j], " as its coefficient of power ", j / cols,
                                    ": the change of value over so short a span overflows the "
                                    "piecewise-polynomial form (~ dy / width^3); rescale x"));
  return ppoly<Real>(std::move(x), std::move(coef), 4, cols);
}

/// Whether the product form of a Hermite segment (hermite_segment_by_products with rh = 1/h)
/// may have met K8's underflow (hermite_underflows) or a non-finite coefficient; false
/// guarantees neither (floating point; exact types: false). A superset of hermite_underflows
/// without its three divisions: a quotient num / h (|h| > 1) that leaves the normal range has
/// a product num * rh below 2^-1000 (the two differ by a few ulps while normal, and the
/// margin 2^22 over the smallest normal number covers that), so every segment that
/// hermite_underflows would flag is flagged here; hermite_ppoly's second pass then decides
/// exactly. Bitwise, no branch: the loop over it vectorizes.
template <scalar Real>
using hermite_flag = std::conditional_t<sizeof(Real) == 8, std::uint64_t, std::uint32_t>;
/// (The flag is as wide as Real: a 32-bit flag beside 64-bit compares keeps GCC from
/// vectorizing the loop's reduction, "reduc op not supported by target".)
template <scalar Real>
[[nodiscard]] inline hermite_flag<Real> hermite_product_suspect(const Real& rh, const Real& slope,
                                                                const Real& s0, const Real& s1) {
  using flag = hermite_flag<Real>;
  if constexpr (std::floating_point<Real>) {
    const Real tiny = Real(0x1p-1000), big = std::numeric_limits<Real>::max();
    const auto mag = [](const Real& v) { return v < Real(0) ? -v : v; };
    const auto lost = [&](const Real& num, const Real& p) {  // num != 0, |p| < 2^-1000
      return static_cast<flag>(num != Real(0)) & static_cast<flag>(mag(p) < tiny);
    };
    // the same operations as hermite_segment_by_products (a_2 = q rh - t, a_3 = t rh)
    const Real tn = s0 + s1 - slope - slope, t = tn * rh, q = slope - s0;
    const Real a2 = q * rh - t, a3 = t * rh;
    // !(|v| <= max) is true for an infinity and for NaN
    const flag nonfinite = static_cast<flag>(!(mag(s0) <= big)) |
                           static_cast<flag>(!(mag(a2) <= big)) |
                           static_cast<flag>(!(mag(a3) <= big));
    const Real mrh = mag(rh), mslope = mag(slope);
    const flag unusable = static_cast<flag>(!(mrh >= std::numeric_limits<Real>::min())) |
                          static_cast<flag>(!(mrh <= big));  // !hermite_reciprocal_usable
    const flag subnormal_slope = static_cast<flag>(mslope < std::numeric_limits<Real>::min()) &
                                 static_cast<flag>(slope != Real(0));
    return unusable | nonfinite | subnormal_slope | lost(tn, t) | lost(q, Real(q * rh)) |
           lost(t, Real(t * rh));
  } else {
    (void)rh, (void)slope, (void)s0, (void)s1;
    return flag(0);
  }
}

/// The piecewise cubic Hermite interpolant of (x_i, y_i) with slopes s_i (both point-major,
/// `cols` values per point), taking the breakpoints by value (moved in, not copied, when the
/// caller owns them). Inputs already validated (x finite and strictly increasing, at least 2
/// points, y finite). `chord`, when not empty, holds the n chord slopes (y_{k+1} - y_k) /
/// (x_{k+1} - x_k) of a single column (cols == 1), computed exactly so: they are not divided
/// again. Exact for exact Real. O(n cols) time.
///
/// One pass without a branch writes every segment by products with 1/h and gathers one
/// flag (hermite_product_suspect): a reciprocal that is not a normal number (a span below
/// ~1e-308 or above ~1e308), a coefficient that may have underflowed (K8) or is not finite.
/// Only when the flag is up does a second pass redo those segments by division, throw at
/// the first that underflows, and check every coefficient (checked_hermite_ppoly); the
/// result is the one of deciding per segment (the same bits). Without the flag the ppoly is
/// built unchecked: the caller's checks and the pass's flag are every guarantee the checked
/// constructor would test again (three more passes over x and the coefficients).
template <scalar Real>
[[nodiscard]] ppoly<Real> hermite_ppoly(uninit_vector<Real> x, std::span<const Real> y,
                                        std::span<const Real> s, std::size_t cols,
                                        std::string_view method, std::span<const Real> chord = {}) {
  const std::size_t n = x.size() - 1, seg = 4 * cols;
  uninit_vector<Real> coef(n * seg);  // every value written below
  Real* const a = coef.data();
  const Real* const xs = x.data();
  const Real* const ys = y.data();
  const Real* const ss = s.data();
  const Real* const ch = chord.data();
  const bool one = cols == 1 && !chord.empty();
  const auto pass = [&]() {
    hermite_flag<Real> flag = 0;
    if (one) {
      for (std::size_t k = 0; k < n; ++k) {
        const Real rh = Real(1) / Real(xs[k + 1] - xs[k]);
        hermite_segment_by_products(rh, ys[k], ch[k], ss[k], ss[k + 1], a + 4 * k, 1);
        flag |= hermite_product_suspect(rh, ch[k], ss[k], ss[k + 1]);
      }
    } else {
      for (std::size_t k = 0; k < n; ++k) {
        const Real h = xs[k + 1] - xs[k], rh = Real(1) / h;
        for (std::size_t c = 0; c < cols; ++c) {
          const Real y0 = ys[k * cols + c], s0 = ss[k * cols + c], s1 = ss[(k + 1) * cols + c];
          const Real slope = (ys[(k + 1) * cols + c] - y0) / h;
          Real* const ak = a + k * seg + c;
          hermite_segment_by_products(rh, y0, slope, s0, s1, ak, cols);
          flag |= hermite_product_suspect(rh, slope, s0, s1);
        }
      }
    }
    return flag;
  };
  // floating point: the pass compiled for the CPU's level (dispatch.hpp; the same bits)
  hermite_flag<Real> rare = 0;
  if constexpr (std::floating_point<Real>)
    rare = isa_invoke(pass);
  else
    rare = pass();
  if (rare == 0) {
    ppoly<Real> p(ppoly_trusted{}, std::move(x), std::move(coef), 4, cols);
    pin_last_key(p, y.subspan(n * cols, cols));  // the last key exactly (detail/ppoly.hpp)
    return p;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Real h = x[k + 1] - x[k];
    for (std::size_t c = 0; c < cols; ++c) {
      const Real y0 = y[k * cols + c], s0 = s[k * cols + c], s1 = s[(k + 1) * cols + c];
      const Real slope = (y[(k + 1) * cols + c] - y0) / h;
      if (!hermite_reciprocal_usable(Real(Real(1) / h)))
        hermite_segment_by_division(h, y0, slope, s0, s1, a + k * seg + c, cols);
      if (hermite_underflows(h, slope, s0, s1)) throw_hermite_underflow(method, k, x[k], x[k + 1]);
    }
  }
  auto p = checked_hermite_ppoly(std::move(x), std::move(coef), cols, method);
  pin_last_key(p, y.subspan(n * cols, cols));  // the last key exactly (detail/ppoly.hpp)
  return p;
}

/// hermite_ppoly for breakpoints the caller keeps (copied once).
template <scalar Real>
[[nodiscard]] ppoly<Real> hermite_ppoly(std::span<const Real> x, std::span<const Real> y,
                                        std::span<const Real> s, std::size_t cols,
                                        std::string_view method, std::span<const Real> chord = {}) {
  return hermite_ppoly(uninit_vector<Real>(x.begin(), x.end()), y, s, cols, method, chord);
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
