// SPDX-License-Identifier: MIT
#pragma once
// Banded linear solvers for the interpolation and fitting constructors: LU with partial
// pivoting inside the band (collocation matrices) and Cholesky on a symmetric band (normal
// equations), and cyclic band matrices (periodic splines) by a bordered band solve. O(n w^2)
// time and O(n w) memory for bandwidth w; every pivot is checked and a breakdown throws
// numerical_error with the numbers. Not API.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/scalar.hpp>
#include <string_view>
#include <utility>
#include <vector>

namespace splinekit::detail {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

/// The smallest pivot accepted relative to the scale of its (equilibrated) column: zero for
/// exact types (only an exact zero is singular), a few ulps times the band width otherwise.
template <scalar Real>
[[nodiscard]] Real pivot_tolerance(std::size_t band) {
  if constexpr (std::floating_point<Real>) {
    return std::numeric_limits<Real>::epsilon() * static_cast<Real>(band + 1);
  } else {
    (void)band;
    return Real(0);
  }
}

/// A square n x n matrix with `lower` sub- and `upper` superdiagonals, stored row by row with
/// room for the fill-in of partial pivoting (upper + lower superdiagonals after factoring).
template <scalar Real>
class banded_matrix {
 public:
  banded_matrix(std::size_t n, std::size_t lower, std::size_t upper)
      : n_(n), kl_(lower), ku_(upper), w_(2 * lower + upper + 1), a_(n * w_, Real(0)) {}

  [[nodiscard]] std::size_t size() const noexcept { return n_; }
  [[nodiscard]] std::size_t lower() const noexcept { return kl_; }
  [[nodiscard]] std::size_t upper() const noexcept { return ku_; }
  /// True when (i, j) lies inside the stored band.
  [[nodiscard]] bool in_band(std::size_t i, std::size_t j) const noexcept {
    return j + kl_ >= i && j <= i + kl_ + ku_ && i < n_ && j < n_;
  }
  /// Element (i, j); (i, j) must lie in the band (j - i in [-lower, upper + lower]).
  [[nodiscard]] Real& at(std::size_t i, std::size_t j) noexcept { return a_[i * w_ + j + kl_ - i]; }
  [[nodiscard]] const Real& at(std::size_t i, std::size_t j) const noexcept {
    return a_[i * w_ + j + kl_ - i];
  }

 private:
  std::size_t n_, kl_, ku_, w_;
  std::vector<Real> a_;
};

/// Solves A X = B in place for `cols` right-hand sides (B row-major, n x cols) by Gaussian
/// elimination with partial pivoting inside the band, after scaling every row to a largest
/// entry of 1 (so that rows of derivative conditions, whose entries scale like h^-k, do not
/// dominate the pivot choice). A is destroyed.
/// @throws numerical_error  if a row is zero or a pivot falls below pivot_tolerance: the
///         message names the column, the pivot and the tolerance; `what` names the system.
/// banded_lu_solve compiled for the caller's level.
template <scalar Real>
void banded_lu_solve_at(banded_matrix<Real>& a, std::span<Real> b, std::size_t cols,
                        std::string_view what) {
  const std::size_t n = a.size(), kl = a.lower(), ku = a.upper();
  for (std::size_t i = 0; i < n; ++i) {
    Real scale(0);
    const std::size_t j0 = i >= kl ? i - kl : 0, j1 = std::min(n - 1, i + ku);
    for (std::size_t j = j0; j <= j1; ++j) scale = std::max(scale, abs_value(a.at(i, j)));
    if (!(scale > Real(0)))
      throw numerical_error(cat(what, ": row ", i, " of the ", n, " x ", n,
                                " system is zero, so the system is singular"));
    for (std::size_t j = j0; j <= j1; ++j) a.at(i, j) /= scale;
    for (std::size_t c = 0; c < cols; ++c) b[i * cols + c] /= scale;
  }
  const Real tol = pivot_tolerance<Real>(kl + ku);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t last_row = std::min(n - 1, k + kl);
    const std::size_t last_col = std::min(n - 1, k + kl + ku);
    std::size_t piv = k;
    for (std::size_t r = k + 1; r <= last_row; ++r)
      if (abs_value(a.at(r, k)) > abs_value(a.at(piv, k))) piv = r;
    if (!(abs_value(a.at(piv, k)) > tol))
      throw numerical_error(cat(what, ": pivot ", k, " of the ", n, " x ", n, " system is ",
                                a.at(piv, k), ", at or below the tolerance ", tol,
                                " (relative to rows scaled to 1): the system is singular or "
                                "too ill-conditioned"));
    if (piv != k) {
      for (std::size_t j = k; j <= last_col; ++j) std::swap(a.at(k, j), a.at(piv, j));
      for (std::size_t c = 0; c < cols; ++c) std::swap(b[k * cols + c], b[piv * cols + c]);
    }
    const Real inv = Real(1) / a.at(k, k);
    for (std::size_t r = k + 1; r <= last_row; ++r) {
      const Real f = a.at(r, k) * inv;
      if (f == Real(0)) continue;
      a.at(r, k) = Real(0);
      for (std::size_t j = k + 1; j <= last_col; ++j) a.at(r, j) -= f * a.at(k, j);
      for (std::size_t c = 0; c < cols; ++c) b[r * cols + c] -= f * b[k * cols + c];
    }
  }
  for (std::size_t k = n; k-- > 0;) {
    const std::size_t last_col = std::min(n - 1, k + kl + ku);
    for (std::size_t c = 0; c < cols; ++c) {
      Real s = b[k * cols + c];
      for (std::size_t j = k + 1; j <= last_col; ++j) s -= a.at(k, j) * b[j * cols + c];
      b[k * cols + c] = s / a.at(k, k);
    }
  }
}

/// Floating point: compiled for the CPU's level (dispatch.hpp: isa_invoke; the same operations
/// in the same order, no contraction, so the same bits at every level).
template <scalar Real>
void banded_lu_solve(banded_matrix<Real>& a, std::span<Real> b, std::size_t cols,
                     std::string_view what) {
  if constexpr (std::floating_point<Real>)
    isa_invoke([&] { banded_lu_solve_at(a, b, cols, what); });
  else
    banded_lu_solve_at(a, b, cols, what);
}

/// A symmetric n x n band matrix with `band` subdiagonals, lower triangle stored row by row:
/// at(i, j) for i - band <= j <= i.
template <scalar Real>
class symmetric_band {
 public:
  symmetric_band(std::size_t n, std::size_t band) : n_(n), p_(band), a_(n * (band + 1), Real(0)) {}
  [[nodiscard]] std::size_t size() const noexcept { return n_; }
  [[nodiscard]] std::size_t band() const noexcept { return p_; }
  [[nodiscard]] Real& at(std::size_t i, std::size_t j) noexcept {
    return a_[i * (p_ + 1) + p_ + j - i];
  }
  [[nodiscard]] const Real& at(std::size_t i, std::size_t j) const noexcept {
    return a_[i * (p_ + 1) + p_ + j - i];
  }

 private:
  std::size_t n_, p_;
  std::vector<Real> a_;
};

/// Solves A X = B (B row-major, n x cols) for symmetric positive definite banded A by the
/// Cholesky factorisation A = L L^T on the band (A is overwritten by L). Floating point only
/// (square roots).
/// @throws numerical_error  if a squared pivot d_k is not above pivot_tolerance times the
///         diagonal entry it came from: the message gives k, d_k, that diagonal and their ratio
///         (an estimate of 1 / condition number along that direction).
template <std::floating_point Real>
void banded_cholesky_solve(symmetric_band<Real>& a, std::span<Real> b, std::size_t cols,
                           std::string_view what) {
  const std::size_t n = a.size(), p = a.band();
  const Real tol = pivot_tolerance<Real>(p);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j0 = i >= p ? i - p : 0;
    for (std::size_t j = j0; j <= i; ++j) {
      Real s = a.at(i, j);
      for (std::size_t k = std::max(j0, j >= p ? j - p : 0); k < j; ++k)
        s -= a.at(i, k) * a.at(j, k);
      if (j < i) {
        a.at(i, j) = s / a.at(j, j);
      } else {
        const Real diag = a.at(i, i);
        if (!(s > tol * diag) || !(diag > Real(0)))
          throw numerical_error(cat(what, ": Cholesky pivot ", i, " of the ", n, " x ", n,
                                    " normal equations is ", s, " for a diagonal entry of ", diag,
                                    " (ratio ", diag > Real(0) ? s / diag : Real(0), ", tolerance ",
                                    tol,
                                    "): the system is singular or too "
                                    "ill-conditioned"));
        a.at(i, i) = std::sqrt(s);
      }
    }
  }
  for (std::size_t c = 0; c < cols; ++c) {
    for (std::size_t i = 0; i < n; ++i) {  // L y = b
      Real s = b[i * cols + c];
      for (std::size_t k = i >= p ? i - p : 0; k < i; ++k) s -= a.at(i, k) * b[k * cols + c];
      b[i * cols + c] = s / a.at(i, i);
    }
    for (std::size_t i = n; i-- > 0;) {  // L^T x = y
      Real s = b[i * cols + c];
      for (std::size_t k = i + 1; k <= std::min(n - 1, i + p); ++k)
        s -= a.at(k, i) * b[k * cols + c];
      b[i * cols + c] = s / a.at(i, i);
    }
  }
}

/// An n x n cyclic band matrix: row i holds entries at the columns (i + d) mod n for d in
/// [-lower, upper] (the collocation and normal matrices of periodic splines). at(i, d) is that
/// entry; when lower + upper + 1 > n two offsets can name the same column, and their entries
/// add.
template <scalar Real>
class cyclic_band {
 public:
  cyclic_band(std::size_t n, std::size_t lower, std::size_t upper)
      : n_(n), kl_(lower), ku_(upper), a_(n * (lower + upper + 1), Real(0)) {}
  [[nodiscard]] std::size_t size() const noexcept { return n_; }
  [[nodiscard]] std::size_t lower() const noexcept { return kl_; }
  [[nodiscard]] std::size_t upper() const noexcept { return ku_; }
  /// Entry of row i at offset d (column (i + d) mod n), d in [-lower, upper].
  [[nodiscard]] Real& at(std::size_t i, std::ptrdiff_t d) noexcept {
    return a_[i * (kl_ + ku_ + 1) + static_cast<std::size_t>(d + static_cast<std::ptrdiff_t>(kl_))];
  }
  [[nodiscard]] const Real& at(std::size_t i, std::ptrdiff_t d) const noexcept {
    return a_[i * (kl_ + ku_ + 1) + static_cast<std::size_t>(d + static_cast<std::ptrdiff_t>(kl_))];
  }
  /// The column of offset d in row i.
  [[nodiscard]] std::size_t column(std::size_t i, std::ptrdiff_t d) const noexcept {
    const auto n = static_cast<std::ptrdiff_t>(n_);
    return static_cast<std::size_t>(((static_cast<std::ptrdiff_t>(i) + d) % n + n) % n);
  }

 private:
  std::size_t n_, kl_, ku_;
  std::vector<Real> a_;
};

/// Solves A X = B (B row-major, n x cols) for a cyclic band matrix in O(n q^2 + n q cols),
/// q = lower + upper. Bordered: the leading (n - q) x (n - q) block A11 is an ordinary band
/// matrix (no wrapped entry falls in it), solved by banded_lu_solve for B's first rows and
/// the q border columns at once; the q x q Schur complement S = A22 - A21 A11^-1 A12 is
/// solved densely with partial pivoting, and the first rows are corrected. Small systems
/// (n < 2 q + 2, where wrapped offsets overlap the band) are solved as dense matrices.
/// @throws numerical_error  a singular or too ill-conditioned A11 or S (the message says
///         which, with the pivot and the tolerance)
template <scalar Real>
void cyclic_band_solve(const cyclic_band<Real>& a, std::span<Real> b, std::size_t cols,
                       std::string_view what) {
  const std::size_t n = a.size(), kl = a.lower(), ku = a.upper(), q = kl + ku;
  const auto lo = -static_cast<std::ptrdiff_t>(kl), hi = static_cast<std::ptrdiff_t>(ku);
  if (q == 0 || n < 2 * q + 2) {
    // Dense: a band of width n - 1 on both sides holds every entry.
    banded_matrix<Real> full(n, n > 0 ? n - 1 : 0, n > 0 ? n - 1 : 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::ptrdiff_t d = lo; d <= hi; ++d) full.at(i, a.column(i, d)) += a.at(i, d);
    banded_lu_solve(full, b, cols, what);
    return;
  }
  const std::size_t m = n - q, w = q + cols;  // A11 is m x m; X = A11^-1 [A12 | B1]
  banded_matrix<Real> a11(m, kl, ku);
  std::vector<Real> x(m * w, Real(0));
  for (std::size_t i = 0; i < m; ++i) {
    for (std::ptrdiff_t d = lo; d <= hi; ++d) {
      const std::size_t j = a.column(i, d);
      if (j < m)
        a11.at(i, j) = a.at(i, d);
      else
        x[i * w + (j - m)] = a.at(i, d);
    }
    for (std::size_t c = 0; c < cols; ++c) x[i * w + q + c] = b[i * cols + c];
  }
  banded_lu_solve(a11, std::span<Real>(x), w, cat(what, " (band block)"));
  // S = A22 - A21 X12 and r = B2 - A21 X1b, q x (q + cols), row-major like x.
  std::vector<Real> sr(q * w, Real(0));
  for (std::size_t r = 0; r < q; ++r) {
    const std::size_t i = m + r;
    for (std::size_t c = 0; c < cols; ++c) sr[r * w + q + c] = b[i * cols + c];
    for (std::ptrdiff_t d = lo; d <= hi; ++d) {
      const std::size_t j = a.column(i, d);
      const Real v = a.at(i, d);
      if (j >= m) {
        sr[r * w + (j - m)] += v;
      } else {
        for (std::size_t c = 0; c < w; ++c) sr[r * w + c] -= v * x[j * w + c];
      }
    }
  }
  banded_matrix<Real> s(q, q - 1, q - 1);
  std::vector<Real> z(q * cols);
  for (std::size_t r = 0; r < q; ++r) {
    for (std::size_t j = 0; j < q; ++j) s.at(r, j) = sr[r * w + j];
    for (std::size_t c = 0; c < cols; ++c) z[r * cols + c] = sr[r * w + q + c];
  }
  banded_lu_solve(s, std::span<Real>(z), cols, cat(what, " (cyclic border)"));
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t c = 0; c < cols; ++c) {
      Real v = x[i * w + q + c];
      for (std::size_t j = 0; j < q; ++j) v -= x[i * w + j] * z[j * cols + c];
      b[i * cols + c] = v;
    }
  for (std::size_t r = 0; r < q; ++r)
    for (std::size_t c = 0; c < cols; ++c) b[(m + r) * cols + c] = z[r * cols + c];
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
