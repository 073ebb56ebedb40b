// SPDX-License-Identifier: MIT
#pragma once
// Fast paths of interpolate() for cubic B-splines. Not API.
// * interpolate_cubic_values, through values only (no end derivatives), any knots: a degree-3
//   basis kernel, a streaming banded LU with partial pivoting on a window of four rows, and
//   back substitution on a compact U. It performs the floating-point operations of the
//   generic path (basis_derivatives + banded_lu_solve) in the same order, so the control
//   points agree bit for bit wherever the compiler contracts both alike (tested).
// * interpolate_cubic_banded (values only, any knots, 1 to 3 dimensions): the same system by
//   banded elimination without pivoting (totally positive), agreeing to rounding.
// * interpolate_cubic_not_a_knot (values only) and interpolate_cubic_ends (one derivative of
//   order 1 or 2 at each end), for knots at the data sites (SciPy's choices): the system is
//   tridiagonal after its end rows, totally positive, and solved without pivoting from both
//   ends at once (twisted_knot_rows). Same system, another elimination: the control points
//   agree with the generic path's to rounding (tested against a wider-precision solve).

#include <algorithm>
#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/detail/banded.hpp>
#include <splinekit/detail/memory.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/knots.hpp>
#include <vector>

namespace splinekit::detail {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

/// The knot span of every parameter of a non-decreasing sequence, walked instead of searched:
/// next(u) equals knot_vector::find_span(u) for each u of the sequence. O(n + count) in all.
template <std::floating_point Real>
class span_walker {
 public:
  explicit span_walker(const knot_vector<Real>& knots)
      : t_(knots.values().data()),
        p_(static_cast<std::size_t>(knots.degree())),
        n_(knots.count()),
        k_(p_) {
    // The first and last non-empty spans, as knot_vector computes them.
    first_ = p_;
    while (!(t_[first_] < t_[first_ + 1])) ++first_;
    last_ = n_ - 1;
    while (!(t_[last_] < t_[last_ + 1])) --last_;
  }
  [[nodiscard]] std::size_t next(Real u) noexcept {
    if (!(u < t_[n_])) return last_;
    while (k_ + 1 < n_ && t_[k_ + 1] <= u) ++k_;
    return std::max(k_, first_);
  }

 private:
  const Real* t_;
  std::size_t p_, n_, k_, first_ = 0, last_ = 0;
};

/// The four nonzero cubic B-splines N_{s-3..s,3}(u) on span s: The NURBS Book A2.2 written out
/// for p = 3, with the operations and their order of basis_derivatives(knots, s, u, 0, ...).
template <std::floating_point Real>
inline void cubic_basis(const Real* t, std::size_t s, Real u, Real* out) noexcept {
  const Real zero(0);
  const Real l1 = u - t[s], r1 = t[s + 1] - u;
  Real temp = Real(1) / (r1 + l1);
  const Real a0 = zero + r1 * temp, a1 = l1 * temp;
  const Real l2 = u - t[s - 1], r2 = t[s + 2] - u;
  temp = a0 / (r1 + l2);
  const Real b0 = zero + r1 * temp;
  Real saved = l2 * temp;
  temp = a1 / (r2 + l1);
  const Real b1 = saved + r2 * temp, b2 = l1 * temp;
  const Real l3 = u - t[s - 2], r3 = t[s + 3] - u;
  temp = b0 / (r1 + l3);
  out[0] = zero + r1 * temp;
  saved = l3 * temp;
  temp = b1 / (r2 + l2);
  out[1] = saved + r2 * temp;
  saved = l2 * temp;
  temp = b2 / (r3 + l1);
  out[2] = saved + r3 * temp;
  out[3] = l1 * temp;
}

/// Control points of the cubic B-spline on `knots` through (x[i], y[i]) (y: dim values per
/// abscissa; knots.count() == x.size(), degree 3), written to `cp`. Returns false, leaving the
/// answer to the generic path, when the collocation matrix is wider than 3 sub- and 3
/// superdiagonals, when U would need more than 3 superdiagonals, or when a row or a pivot
/// fails (so that the generic path throws its own message).
///
/// The same elimination as banded_lu_solve: every row scaled to a largest entry of 1, the pivot
/// of column k the largest |a(r, k)| of rows k..k+3 (first one on ties; rows beyond the band
/// hold zeros there). Pivots are checked against pivot_tolerance(6), the largest tolerance
/// banded_lu_solve can use for such a matrix (kl + ku <= 6): a pivot that passes it passes
/// the generic check, and one that does not goes to the generic path, which decides with the
/// matrix's own kl + ku. Only four rows are live at a time; U keeps 4 values per row, the
/// right-hand sides are eliminated in cp itself. One pass, O(n dim) time, 4 n + 4 dim extra
/// values.
template <std::floating_point Real, std::size_t Dim = 0>
[[nodiscard]] bool interpolate_cubic_values(const knot_vector<Real>& knots, std::span<const Real> x,
                                            std::span<const Real> y, std::size_t dim,
                                            std::vector<Real>& cp) {
  constexpr std::size_t p = 3, live = 4, width = 8;  // a window row: columns k .. k + 7
  const std::size_t d = Dim != 0 ? Dim : dim;
  const std::size_t n = x.size();
  if (knots.degree() != 3 || knots.count() != n || n < live) return false;
  const Real* t = knots.values().data();
  const Real tol = pivot_tolerance<Real>(6);

  cp.assign(n * d, Real(0));
  scratch_buffer<std::array<Real, 4>> u(n);
  // Window rows r = 0..3 are the rows at positions k + r; a[r][j] = A(k + r, k + j). Rows past
  // the last one stay zero.
  std::array<std::array<Real, width>, live> a{};
  std::vector<Real> rhs(live * d, Real(0));
  span_walker<Real> walk(knots);
  // Rows are assembled `block` at a time: spans and knot differences first (scalar), then the
  // basis values and the row scaling as loops across rows that the compiler vectorizes (the
  // 13 divisions of a row are the solver's largest cost; packed divisions round alike).
  constexpr std::size_t block = 64;
  std::array<std::size_t, block> first{};
  std::array<std::array<Real, block>, 6> kn{};  // t[s-2], t[s-1], t[s], t[s+1], t[s+2], t[s+3]
  std::array<std::array<Real, block>, 4> bv{};  // scaled basis values of each row
  std::vector<Real> brhs(block * d);            // scaled right-hand sides
  std::size_t b0 = 0, b1 = 0;                   // rows [b0, b1) are in the block
  auto fill = [&](std::size_t i0) {
    b0 = i0;
    b1 = std::min(n, i0 + block);
    const std::size_t m = b1 - b0;
    bool ok = true;
    for (std::size_t q = 0; q < m; ++q) {
      const std::size_t i = b0 + q, sp = walk.next(x[i]);
      ok = ok && sp + 3 >= i + p && sp <= i + p;  // first column in i - 3 .. i: kl, ku <= 3
      first[q] = sp - p;
      for (std::size_t j = 0; j < 6; ++j) kn[j][q] = t[sp + j - 2];
    }
    std::array<Real, block> sc{};
    for (std::size_t q = 0; q < m; ++q) {
      std::array<Real, 4> v;
      const std::array<Real, 6> kq{kn[0][q], kn[1][q], kn[2][q], kn[3][q], kn[4][q], kn[5][q]};
      cubic_basis(kq.data(), 2, x[b0 + q], v.data());
      Real scale(0);
      for (const Real& e : v) scale = std::max(scale, abs_value(e));
      sc[q] = scale;
      for (std::size_t j = 0; j < 4; ++j) bv[j][q] = v[j] / scale;
    }
    for (std::size_t q = 0; q < m; ++q) {
      ok = ok && sc[q] > Real(0);
      for (std::size_t c = 0; c < d; ++c) brhs[q * d + c] = y[(b0 + q) * d + c] / sc[q];
    }
    return ok;
  };
  // Puts row i (position i) at window row i - k.
  auto load = [&](std::size_t i, std::size_t k) {
    if (i >= b1 && !fill(i)) return false;
    const std::size_t q = i - b0;
    auto& row = a[i - k];
    const std::size_t off = first[q] - k;  // first column is i - 3 .. i: off in 0..3
    for (std::size_t j = 0; j < 4; ++j) row[off + j] = bv[j][q];
    for (std::size_t c = 0; c < d; ++c) rhs[(i - k) * d + c] = brhs[q * d + c];
    return true;
  };
  for (std::size_t i = 0; i < live; ++i)
    if (!load(i, 0)) return false;

  for (std::size_t k = 0; k < n; ++k) {
    std::size_t piv = 0;
    for (std::size_t r = 1; r < live; ++r)
      if (abs_value(a[r][0]) > abs_value(a[piv][0])) piv = r;
    if (!(abs_value(a[piv][0]) > tol)) return false;
    if (piv != 0) {
      std::swap(a[0], a[piv]);
      for (std::size_t c = 0; c < d; ++c) std::swap(rhs[c], rhs[piv * d + c]);
    }
    const Real inv = Real(1) / a[0][0];
    for (std::size_t r = 1; r < live; ++r) {
      const Real f = a[r][0] * inv;
      if (f == Real(0)) continue;
      a[r][0] = Real(0);
      for (std::size_t j = 1; j < width; ++j) a[r][j] -= f * a[0][j];
      for (std::size_t c = 0; c < d; ++c) rhs[r * d + c] -= f * rhs[c];
    }
    if (!(a[0][4] == Real(0) && a[0][5] == Real(0) && a[0][6] == Real(0))) return false;
    u[k] = {a[0][0], a[0][1], a[0][2], a[0][3]};
    for (std::size_t c = 0; c < d; ++c) cp[k * d + c] = rhs[c];
    // Slide the window one column and one row on.
    for (std::size_t r = 0; r + 1 < live; ++r) {
      for (std::size_t j = 0; j + 1 < width; ++j) a[r][j] = a[r + 1][j + 1];
      a[r][width - 1] = Real(0);
      for (std::size_t c = 0; c < d; ++c) rhs[r * d + c] = rhs[(r + 1) * d + c];
    }
    a[live - 1].fill(Real(0));
    for (std::size_t c = 0; c < d; ++c) rhs[(live - 1) * d + c] = Real(0);
    if (k + live < n && !load(k + live, k + 1)) return false;
  }

  // Back substitution, subtracting in the order of banded_lu_solve (k + 1, k + 2, k + 3).
  for (std::size_t k = n; k-- > n - 3;) {
    for (std::size_t c = 0; c < d; ++c) {
      Real s = cp[k * d + c];
      for (std::size_t j = k + 1; j < n; ++j) s -= u[k][j - k] * cp[j * d + c];
      cp[k * d + c] = s / u[k][0];
    }
  }
  for (std::size_t k = n - 3; k-- > 0;) {
    const std::array<Real, 4> r = u[k];
    Real* b = cp.data() + k * d;
    for (std::size_t c = 0; c < d; ++c) {
      Real s = b[c];
      s -= r[1] * b[d + c];
      s -= r[2] * b[2 * d + c];
      s -= r[3] * b[3 * d + c];
      b[c] = s / r[0];
    }
  }
  return true;
}

/// Control points of the cubic B-spline on any knots through (x[i], y[i]) (values only,
/// knots.count() == x.size(), Dim > 0), written to `cp`, by banded Gaussian elimination
/// without pivoting or row scaling. A B-spline collocation matrix at increasing sites is
/// totally positive (de Boor, "A Practical Guide to Splines", ch. XIII), so this is stable
/// (de Boor and Pinkus, Numer. Math. 27, 1977) and keeps the band: L within the rows' three
/// subdiagonals, U within three superdiagonals. Returns false (cp unspecified), leaving the
/// answer to interpolate_cubic_values, when a row's first column is not in i - 3 .. i or a
/// pivot is not above pivot_tolerance(6) (rows have entries in [0, 1] summing to 1, so that
/// is above tol times the row's scale). The result agrees with the pivoting paths' to
/// rounding. Basis values 64 rows at a time (cubic_basis across rows vectorizes); U keeps 3
/// values per row, the right-hand sides are eliminated in cp itself.
template <std::floating_point Real, std::size_t Dim>
[[nodiscard]] bool interpolate_cubic_banded(const knot_vector<Real>& knots, std::span<const Real> x,
                                            std::span<const Real> y, std::vector<Real>& cp) {
  static_assert(Dim != 0);
  constexpr std::size_t d = Dim;
  const std::size_t n = x.size();
  if (knots.degree() != 3 || knots.count() != n || n < 4) return false;
  const Real* t = knots.values().data();
  const Real tol = pivot_tolerance<Real>(6);
  cp.resize(n * d);
  scratch_buffer<std::array<Real, 3>> u(n);  // U's superdiagonals (unit diagonal)
  // The previous three rows of U and their right-hand sides; rows before 0 are zero.
  std::array<std::array<Real, 3>, 3> us{};
  std::array<std::array<Real, d>, 3> gs{};
  span_walker<Real> walk(knots);
  constexpr std::size_t block = 64;
  std::array<std::size_t, block> first{};
  std::array<std::array<Real, block>, 6> kn{};
  // Each row's basis values between three zeros on each side, so that the window row is
  // read at an offset (a variable-index store would keep it out of registers).
  std::array<std::array<Real, 10>, block> bv{};
  bool ok = true;
  for (std::size_t b0 = 0; b0 < n; b0 += block) {
    const std::size_t m = std::min(block, n - b0);
    for (std::size_t q = 0; q < m; ++q) {
      const std::size_t i = b0 + q, sp = walk.next(x[i]);
      ok = ok && sp + 3 >= i + 3 && sp <= i + 3;  // first column sp - 3 in i - 3 .. i
      first[q] = sp + 3 - i - 3;                  // window position of the first entry, 0..3
      for (std::size_t j = 0; j < 6; ++j) kn[j][q] = t[sp + j - 2];
    }
    if (!ok) return false;
    for (std::size_t q = 0; q < m; ++q) {
      std::array<Real, 4> v;
      const std::array<Real, 6> kq{kn[0][q], kn[1][q], kn[2][q], kn[3][q], kn[4][q], kn[5][q]};
      cubic_basis(kq.data(), 2, x[b0 + q], v.data());
      for (std::size_t j = 0; j < 4; ++j) bv[q][3 + j] = v[j];
    }
    for (std::size_t q = 0; q < m; ++q) {
      const std::size_t i = b0 + q;
      // Row i on columns i - 3 .. i + 3.
      std::array<Real, 7> r;
      const Real* src = bv[q].data() + 3 - first[q];
      for (std::size_t k = 0; k < 7; ++k) r[k] = src[k];
      std::array<Real, d> g;
      for (std::size_t c = 0; c < d; ++c) g[c] = y[i * d + c];
      for (std::size_t j = 0; j < 3; ++j) {  // columns i - 3 + j with U's rows i - 3 + j
        const Real f = r[j];
        for (std::size_t k = 0; k < 3; ++k) r[j + 1 + k] -= f * us[j][k];
        for (std::size_t c = 0; c < d; ++c) g[c] -= f * gs[j][c];
      }
      const Real piv = r[3];
      ok = ok && piv > tol;
      const Real inv = Real(1) / piv;
      us[0] = us[1];
      us[1] = us[2];
      us[2] = {r[4] * inv, r[5] * inv, r[6] * inv};
      gs[0] = gs[1];
      gs[1] = gs[2];
      for (std::size_t c = 0; c < d; ++c) gs[2][c] = g[c] * inv;
      u[i] = us[2];
      for (std::size_t c = 0; c < d; ++c) cp[i * d + c] = gs[2][c];
    }
    if (!ok) return false;
  }
  // Back substitution; rows past the last are zero. The term of c_{i+1}, the chain, last.
  std::array<std::array<Real, d>, 3> cs{};  // c_{i+1}, c_{i+2}, c_{i+3}
  for (std::size_t i = n; i-- > 0;) {
    const std::array<Real, 3> w = u[i];
    for (std::size_t c = 0; c < d; ++c) {
      const Real v = cp[i * d + c] - w[2] * cs[2][c] - w[1] * cs[1][c] - w[0] * cs[0][c];
      cs[2][c] = cs[1][c];
      cs[1][c] = cs[0][c];
      cs[0][c] = v;
      cp[i * d + c] = v;
    }
  }
  return true;
}

/// True when `knots` are the not-a-knot knots of x (SciPy's choice for k = 3): x_0 and x_{n-1}
/// four times each and the data sites x_2 .. x_{n-3} in between, so that every abscissa but
/// x_1 and x_{n-2} is a knot.
template <std::floating_point Real>
[[nodiscard]] bool is_not_a_knot_cubic(const knot_vector<Real>& knots, std::span<const Real> x) {
  const std::size_t n = x.size();
  if (knots.degree() != 3 || knots.count() != n || n < 6) return false;
  const Real* t = knots.values().data();
  bool same = true;
  for (std::size_t j = 0; j < 4; ++j) same = same && t[j] == x[0] && t[n + j] == x[n - 1];
  // A reduction without early exit, so that it vectorizes.
  unsigned differ = 0;
  for (std::size_t i = 2; i + 2 < n; ++i) differ |= static_cast<unsigned>(t[i + 2] != x[i]);
  return same && differ == 0;
}

/// The three nonzero cubic B-splines at the simple knots t_j, j = i + 2 for the rows
/// i = i0 .. i0 + m - 1 (lo = N_{j-3}(t_j), mid = N_{j-2}(t_j), hi = N_{j-1}(t_j)), all terms
/// positive (de Boor's recurrence, "A Practical Guide to Splines", ch. X, at u = t_j):
///   N_{j-3}(t_j) = (t_{j+1} - t_j)^2 / ((t_{j+1} - t_{j-2}) (t_{j+1} - t_{j-1})),
///   N_{j-1}(t_j) = (t_j - t_{j-1})^2 / ((t_{j+2} - t_{j-1}) (t_{j+1} - t_{j-1})),
///   N_{j-2}(t_j) = ((t_j - t_{j-2}) (t_{j+1} - t_j) / (t_{j+1} - t_{j-2})
///                   + (t_{j+2} - t_j) (t_j - t_{j-1}) / (t_{j+2} - t_{j-1})) / (t_{j+1} -
///                   t_{j-1}).
/// Row i's t_{j+2} - t_{j-1} is row i + 1's t_{j+1} - t_{j-2}: two reciprocals per row, in
/// loops that vectorize. `r3` has room for m + 1 values.
template <std::floating_point Real>
inline void cubic_basis_at_knots(const Real* t, std::size_t i0, std::size_t m, Real* lo, Real* mid,
                                 Real* hi, Real* r3) noexcept {
  const Real* k0 = t + i0 + 2;
  // k0 - 2 + q, not k0[q - 2]: q - 2 would wrap around as an unsigned offset (UB, found by
  // fuzz_construct)
  const Real* km2 = k0 - 2;
  for (std::size_t q = 0; q <= m; ++q) r3[q] = Real(1) / (k0[q + 1] - km2[q]);
  for (std::size_t q = 0; q < m; ++q) {
    const Real* k = k0 + q;
    const Real h0 = k[1] - k[0], hm = k[0] - k[-1], inv = Real(1) / (k[1] - k[-1]);
    const Real p = h0 * r3[q], r = hm * r3[q + 1];
    lo[q] = p * h0 * inv;
    hi[q] = r * hm * inv;
    mid[q] = ((k[0] - k[-2]) * p + (k[2] - k[0]) * r) * inv;
  }
}

/// The tridiagonal middle of the collocation systems below, by Gaussian elimination without
/// pivoting from both ends at once (a twisted factorization: two independent division chains,
/// interleaved). Unknown rows k = lo .. hi (hi >= lo + 2) have their abscissa at the simple
/// knot t_{k+2}, entries (A, B, C) = basis values in columns k - 1, k, k + 1 and right-hand
/// side y[(k - yoff) d ..]. The neighbours are already eliminated, in g (d values per row):
/// c_{lo-1} + wt c_lo + ft c_{lo+1} = g_{lo-1} above, c_{hi+1} + wb c_hi + fb c_{hi-1} =
/// g_{hi+1} below. Rows lo .. m - 1 go downwards, hi .. m + 1 upwards; the middle row m takes
/// both sides' last rows, its pivot B - A w_{m-1} - C w_{m+1} being 1 / (A^-1)_mm. On return
/// g_k = c_k for k = lo .. hi; false (g unspecified) when a pivot is not above tol. `w` holds
/// the multipliers (rows lo .. hi). Basis values come from cubic_basis_at_knots, 64 rows at a
/// time; each row then costs two divisions on its chain. The last row of each sweep stays in
/// registers (a value stored and at once reloaded would wait for store forwarding on the
/// chain); Dim = 0 reads it back.
template <std::floating_point Real, std::size_t Dim>
[[nodiscard]] bool twisted_knot_rows(const Real* t, const Real* py, std::size_t yoff, std::size_t d,
                                     std::size_t lo, std::size_t hi, Real wt, Real ft, Real wb,
                                     Real fb, Real* g, scratch_buffer<Real>& w, Real tol) {
  const std::size_t rows = hi - lo, nb = rows / 2, nt = rows - nb, m = lo + nt;  // nt >= nb >= 1
  constexpr std::size_t block = 64;
  std::array<Real, block> ta, tb, tc, ua, ub, uc;
  std::array<Real, block + 1> r3;
  constexpr std::size_t R = Dim != 0 ? Dim : 1;
  std::array<Real, R> gt{}, gb{};
  if constexpr (Dim != 0)
    for (std::size_t c = 0; c < d; ++c) {
      gt[c] = g[(lo - 1) * d + c];
      gb[c] = g[(hi + 1) * d + c];
    }
  bool ok = true;
  // Row i's elimination: entry a towards the eliminated neighbour (g row i + off), diagonal
  // b, entry c away from it; wp is the neighbour's multiplier and becomes row i's. Returns
  // whether the pivot is above tol.
  auto step = [&](std::size_t i, Real a, Real b, Real c, Real& wp, std::array<Real, R>& carry,
                  std::ptrdiff_t off) {
    const Real den = b - a * wp;
    const Real rd = Real(1) / den;
    wp = c / den;
    w[i] = wp;
    Real* gi = g + i * d;
    const Real* yi = py + (i - yoff) * d;
    if constexpr (Dim != 0) {
      (void)off;
      for (std::size_t k = 0; k < d; ++k) gi[k] = carry[k] = (yi[k] - a * carry[k]) * rd;
    } else {
      const Real* gn = gi + off;
      for (std::size_t k = 0; k < d; ++k) gi[k] = (yi[k] - a * gn[k]) * rd;
    }
    return den > tol;
  };
  // Row i's back substitution from its neighbour (g row i - off, already solved).
  auto back = [&](std::size_t i, std::array<Real, R>& carry, std::ptrdiff_t off) {
    const Real wi = w[i];
    Real* gi = g + i * d;
    if constexpr (Dim != 0) {
      (void)off;
      for (std::size_t k = 0; k < d; ++k) gi[k] = carry[k] = gi[k] - wi * carry[k];
    } else {
      const Real* gn = gi - off;
      for (std::size_t k = 0; k < d; ++k) gi[k] -= wi * gn[k];
    }
  };
  for (std::size_t q0 = 0; q0 < nt; q0 += block) {
    const std::size_t mt = std::min(block, nt - q0), mb = q0 < nb ? std::min(block, nb - q0) : 0;
    const std::size_t top = lo + q0, bot = hi + 1 - q0 - mb;  // bottom rows bot .. bot + mb - 1
    cubic_basis_at_knots(t, top, mt, ta.data(), tb.data(), tc.data(), r3.data());
    if (mb != 0) cubic_basis_at_knots(t, bot, mb, ua.data(), ub.data(), uc.data(), r3.data());
    if (q0 == 0) {  // the neighbours' second off-diagonals
      tc[0] -= ta[0] * ft;
      ua[mb - 1] -= uc[mb - 1] * fb;
    }
    bool good = true;
    for (std::size_t q = 0; q < mt; ++q) {
      good &= step(top + q, ta[q], tb[q], tc[q], wt, gt, -static_cast<std::ptrdiff_t>(d));
      if (q < mb) {
        const std::size_t r = mb - 1 - q;
        good &= step(bot + r, uc[r], ub[r], ua[r], wb, gb, static_cast<std::ptrdiff_t>(d));
      }
    }
    ok = ok && good;
  }
  // The middle row m: c_{m-1} = g_{m-1} - w_{m-1} c_m and c_{m+1} = g_{m+1} - w_{m+1} c_m.
  {
    std::array<Real, 1> A, B, C;
    cubic_basis_at_knots(t, m, 1, A.data(), B.data(), C.data(), r3.data());
    const Real piv = B[0] - A[0] * w[m - 1] - C[0] * w[m + 1];
    if (!(ok && piv > tol)) return false;
    Real* gm = g + m * d;
    const Real* gp = g + (m - 1) * d;  // not gm[c - d]: c - d wraps around (UB; fuzz_construct)
    const Real* gn = g + (m + 1) * d;
    for (std::size_t c = 0; c < d; ++c) {
      gm[c] = (py[(m - yoff) * d + c] - A[0] * gp[c] - C[0] * gn[c]) / piv;
      if constexpr (Dim != 0) gt[c] = gb[c] = gm[c];
    }
  }
  // Back substitution outwards from m, both chains interleaved.
  for (std::size_t q = 1; q <= nt; ++q) {
    back(m - q, gt, -static_cast<std::ptrdiff_t>(d));
    if (q <= nb) back(m + q, gb, static_cast<std::ptrdiff_t>(d));
  }
  return true;
}

/// Control points of the not-a-knot cubic B-spline through (x[i], y[i]) on knots for which
/// is_not_a_knot_cubic holds, written to `cp`; false (cp unspecified) for n < 8 or when a
/// pivot is not above pivot_tolerance(6), leaving the decision to the pivoting paths.
///
/// Every abscissa except x_1 and x_{n-2} is a simple knot, where only three cubic B-splines
/// are nonzero: the collocation matrix is tridiagonal except rows 0 and n - 1 (the identity:
/// c_0 = y_0, c_{n-1} = y_{n-1}) and rows 1 and n - 2 (four entries). It is totally positive
/// (de Boor, "A Practical Guide to Splines", ch. XIII), and so is its reversal J A J, so
/// Gaussian elimination without pivoting is stable from either end (de Boor and Pinkus,
/// "Backward error analysis for totally positive linear systems", Numer. Math. 27, 1977) and
/// keeps the band: rows 1 and n - 2 are eliminated first, then twisted_knot_rows solves rows
/// 2 .. n - 3. The result differs from the pivoting paths' by rounding only. Rows have entries
/// in [0, 1] summing to 1 (largest entry in [1/4, 1]), so a pivot above tol is above tol
/// times its row's scale, as the pivoting paths measure it. Right-hand sides are eliminated
/// in cp itself; n extra values.
template <std::floating_point Real, std::size_t Dim = 0>
[[nodiscard]] bool interpolate_cubic_not_a_knot(const knot_vector<Real>& knots,
                                                std::span<const Real> x, std::span<const Real> y,
                                                std::size_t dim, std::vector<Real>& cp) {
  const std::size_t d = Dim != 0 ? Dim : dim;
  const std::size_t n = x.size();
  if (n < 8) return false;
  const Real* t = knots.values().data();
  const Real tol = pivot_tolerance<Real>(6);
  cp.resize(n * d);
  Real* g = cp.data();
  const Real* py = y.data();
  scratch_buffer<Real> w(n);

  // Row 1 (x_1 inside the first span [t_3, t_4]): a0 c_0 + .. + a3 c_3 = y_1 with c_0 = y_0.
  std::array<Real, 4> a, e;
  cubic_basis(t, 3, x[1], a.data());
  // Row n - 2 (x_{n-2} inside the last span [t_{n-1}, t_n]): e0 c_{n-4} + .. + e3 c_{n-1}.
  cubic_basis(t, n - 1, x[n - 2], e.data());
  if (!(a[1] > tol && e[2] > tol)) return false;
  const Real s12 = a[2] / a[1], s13 = a[3] / a[1];
  const Real s21 = e[1] / e[2], s20 = e[0] / e[2];
  for (std::size_t c = 0; c < d; ++c) {
    const Real y0 = py[c], y1 = py[(n - 1) * d + c];
    g[c] = y0;
    g[d + c] = (py[d + c] - a[0] * y0) / a[1];
    g[(n - 1) * d + c] = y1;
    g[(n - 2) * d + c] = (py[(n - 2) * d + c] - e[3] * y1) / e[2];
  }
  // Rows 2 .. n - 3: x_i = t_{i+2}.
  if (!twisted_knot_rows<Real, Dim>(t, py, 0, d, 2, n - 3, s12, s13, s21, s20, g, w, tol))
    return false;
  Real* gl = g + (n - 2) * d;
  const Real* gl1 = g + (n - 3) * d;  // rows n - 3 and n - 4 (not gl[c - d]: c - d wraps)
  const Real* gl2 = g + (n - 4) * d;
  for (std::size_t c = 0; c < d; ++c) {
    g[d + c] = g[d + c] - s12 * g[2 * d + c] - s13 * g[3 * d + c];
    gl[c] = gl[c] - s21 * gl1[c] - s20 * gl2[c];
  }
  return true;
}

/// True when `knots` are the cubic knots of x with every datum a knot and x_0, x_{n-1} of
/// multiplicity 4 (SciPy's _augknt, its choice with one derivative condition at each end).
template <std::floating_point Real>
[[nodiscard]] bool is_augmented_cubic(const knot_vector<Real>& knots, std::span<const Real> x) {
  const std::size_t n = x.size();
  if (knots.degree() != 3 || knots.count() != n + 2 || n < 6) return false;
  const Real* t = knots.values().data();
  bool same = true;
  for (std::size_t j = 0; j < 4; ++j) same = same && t[j] == x[0] && t[n + 2 + j] == x[n - 1];
  unsigned differ = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) differ |= static_cast<unsigned>(t[i + 3] != x[i]);
  return same && differ == 0;
}

/// Control points of the cubic B-spline on knots for which is_augmented_cubic holds through
/// (x[i], y[i]) with one derivative condition at each end (order 1 or 2: s^(k)(x_0) =
/// start_value, s^(k)(x_{n-1}) = end_value, dim values each), written to `cp` (n + 2 points);
/// false (cp unspecified) when a pivot is not above pivot_tolerance(6), leaving the decision
/// to the generic path.
///
/// c_0 = y_0 and c_{n+1} = y_{n-1}; the derivative rows involve c_0..c_2 and c_{n-1}..c_{n+1}
/// only, their middle entry the largest in magnitude (D_1 = -(D_0 + D_2) for order 2, D_2 = 0
/// for order 1), and the data rows 1 .. n - 2 sit at simple knots: unknowns c_1 .. c_n form a
/// tridiagonal system. Its end rows are eliminated first (their pivots are the rows' largest
/// entries; for order 2 the multiplier D_2 / D_1 is negative and only increases the next
/// pivot, so the rest stays the totally positive collocation matrix with a larger first
/// diagonal entry), then twisted_knot_rows solves rows 2 .. n - 1. The result differs from the
/// generic path's by rounding only.
template <std::floating_point Real, std::size_t Dim = 0>
[[nodiscard]] bool interpolate_cubic_ends(const knot_vector<Real>& knots, std::span<const Real> x,
                                          std::span<const Real> y, std::size_t dim, int start_order,
                                          std::span<const Real> start_value, int end_order,
                                          std::span<const Real> end_value, std::vector<Real>& cp) {
  const std::size_t d = Dim != 0 ? Dim : dim;
  const std::size_t n = x.size();
  if (n < 6 || start_order < 1 || start_order > 2 || end_order < 1 || end_order > 2) return false;
  const Real* t = knots.values().data();
  const Real tol = pivot_tolerance<Real>(6);
  std::array<Real, 16> ds, de;
  basis_derivatives(knots, 3, x[0], start_order, std::span<Real>(ds));
  basis_derivatives(knots, n + 1, x[n - 1], end_order, std::span<Real>(de));
  const Real* D = ds.data() + 4 * start_order;  // N_0 .. N_3 at x_0
  const Real* E = de.data() + 4 * end_order;    // N_{n-2} .. N_{n+1} at x_{n-1}
  const Real dmax = std::max({abs_value(D[0]), abs_value(D[1]), abs_value(D[2])});
  const Real emax = std::max({abs_value(E[1]), abs_value(E[2]), abs_value(E[3])});
  if (!(abs_value(D[1]) > tol * dmax && abs_value(E[2]) > tol * emax)) return false;
  cp.resize((n + 2) * d);
  Real* g = cp.data();
  const Real* py = y.data();
  scratch_buffer<Real> w(n + 2);
  const Real wt = D[2] / D[1], wb = E[1] / E[2];
  for (std::size_t c = 0; c < d; ++c) {
    const Real y0 = py[c], y1 = py[(n - 1) * d + c];
    g[c] = y0;
    g[d + c] = (start_value[c] - D[0] * y0) / D[1];
    g[(n + 1) * d + c] = y1;
    g[n * d + c] = (end_value[c] - E[3] * y1) / E[2];
  }
  // Rows 2 .. n - 1: x_{k-1} = t_{k+2}.
  if (!twisted_knot_rows<Real, Dim>(t, py, 1, d, 2, n - 1, wt, Real(0), wb, Real(0), g, w, tol))
    return false;
  for (std::size_t c = 0; c < d; ++c) {
    g[d + c] -= wt * g[2 * d + c];
    g[n * d + c] -= wb * g[(n - 1) * d + c];
  }
  return true;
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
