// SPDX-License-Identifier: MIT
#pragma once
// PCHIP of one column in one streaming pass (floating point): the chord slopes, the node
// slopes and the Hermite coefficients of a block of segments are computed in buffers that
// stay in L1, and the block's coefficients and breakpoints are written to the output once,
// with streaming stores (stream_store.hpp). The general path of monotone.hpp makes three
// passes over memory with two n-value temporaries (16 MB of fresh pages at 10^6 points);
// this one makes none. The same operations in the same order as that path (the same bits).
// Not API.

#include <algorithm>
#include <array>
#include <concepts>
#include <cstddef>
#include <span>
#include <splinekit/detail/cubic_hermite.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/detail/stream_store.hpp>
#include <splinekit/isa.hpp>

namespace splinekit::detail {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

/// The interior PCHIP slope at a node between chords of widths h0, h1 and slopes m0, m1:
/// the weighted harmonic mean when both slopes have one strict sign, else 0; both computed
/// and one selected, so that a loop over it has no branch (a zero slope gives an unused inf).
template <std::floating_point Real>
[[nodiscard]] inline Real pchip_interior_slope(const Real& h0, const Real& h1, const Real& m0,
                                               const Real& m1) {
  const Real two(2);
  const Real w1 = two * h1 + h0, w2 = h1 + two * h0;
  // flags as wide as Real, bitwise: the loop vectorizes (cubic_hermite.hpp)
  using flag = hermite_flag<Real>;
  const flag same = (static_cast<flag>(m0 > Real(0)) & static_cast<flag>(m1 > Real(0))) |
                    (static_cast<flag>(m0 < Real(0)) & static_cast<flag>(m1 < Real(0)));
  const Real mean = (w1 + w2) / (w1 / m0 + w2 / m1);
  return same != 0 ? mean : Real(0);
}

/// One column's PCHIP (n = x.size() - 1 >= 2 segments, input validated) written to xs_out
/// (n + 1 breakpoints) and coef (4 n, ascending powers per segment): s0 and sn are the end
/// slopes. Returns hermite_product_suspect's flag over all segments: when it is up, the
/// coefficients are not final (the caller redoes the build on the general path, which
/// decides and reports). Runs compiled for the caller's level.
template <std::floating_point Real>
[[nodiscard]] hermite_flag<Real> pchip_stream_at(const Real* xs, const Real* ys, std::size_t n,
                                                 const Real& s0, const Real& sn, Real* xs_out,
                                                 Real* coef) {
  constexpr std::size_t block = 512;  // segments a block: 5 buffers, 20 KB
  std::array<Real, block + 2> mb;     // chord slopes m_{k0-1} .. m_{k1}
  std::array<Real, block + 1> sb;     // node slopes s_{k0} .. s_{k1}
  std::array<Real, block + 2> hb;     // widths h_{k0-1} .. h_{k1}
  std::array<Real, 4 * block> cb;     // the block's coefficients
  hermite_flag<Real> flag = 0;
  for (std::size_t k0 = 0; k0 < n; k0 += block) {
    const std::size_t k1 = std::min(n, k0 + block), len = k1 - k0;
    // chords k0 - 1 .. k1, clipped to 0 .. n - 1 (index k - k0 + 1)
    const std::size_t c0 = k0 == 0 ? 0 : k0 - 1, c1 = std::min(k1, n - 1);
    for (std::size_t k = c0; k <= c1; ++k) {
      const Real h = xs[k + 1] - xs[k];
      hb[k + 1 - k0] = h;
      mb[k + 1 - k0] = (ys[k + 1] - ys[k]) / h;
    }
    // node slopes k0 .. k1 (index i - k0)
    const std::size_t i0 = k0 == 0 ? 1 : k0, i1 = std::min(k1, n - 1);
    for (std::size_t i = i0; i <= i1; ++i) {
      const std::size_t j = i - k0;  // chord i - 1 at index j, chord i at j + 1
      sb[j] = pchip_interior_slope(hb[j], hb[j + 1], mb[j], mb[j + 1]);
    }
    if (k0 == 0) sb[0] = s0;
    if (k1 == n) sb[len] = sn;
    for (std::size_t k = 0; k < len; ++k) {
      const Real rh = Real(1) / Real(xs[k0 + k + 1] - xs[k0 + k]);
      const Real m = mb[k + 1], a = sb[k], b = sb[k + 1];
      hermite_segment_by_products(rh, ys[k0 + k], m, a, b, cb.data() + 4 * k, 1);
      flag |= hermite_product_suspect(rh, m, a, b);
    }
    if constexpr (can_stream<Real>()) {
      stream_copy(coef + 4 * k0, cb.data(), 4 * len);
      stream_copy(xs_out + k0, xs + k0, len);
    } else {
      std::copy(cb.data(), cb.data() + 4 * len, coef + 4 * k0);
      std::copy(xs + k0, xs + k1, xs_out + k0);
    }
  }
  xs_out[n] = xs[n];
  if constexpr (can_stream<Real>()) stream_fence();
  return flag;
}

/// pchip_stream_at compiled for the CPU's level (dispatch.hpp; the same bits at every level).
template <std::floating_point Real>
[[nodiscard]] bool pchip_stream(std::span<const Real> x, std::span<const Real> y, const Real& s0,
                                const Real& sn, uninit_vector<Real>& xs_out,
                                uninit_vector<Real>& coef) {
  const std::size_t n = x.size() - 1;
  xs_out.resize(n + 1);
  coef.resize(4 * n);
  const hermite_flag<Real> flag = isa_invoke([&]() noexcept {
    return pchip_stream_at(x.data(), y.data(), n, s0, sn, xs_out.data(), coef.data());
  });
  return flag == 0;
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
