// SPDX-License-Identifier: MIT
#pragma once
// The machinery of grid_spline.hpp (not API): one axis of a tensor interpolation (the 1-D
// interpolant along the first axis of a C-order array, the axis then rotated to the end), and
// the tensor contraction of the per-axis basis values.

#include <cstddef>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/scalar.hpp>
#include <string>
#include <vector>

namespace splinekit::detail {

/// "3 x 4 x 5" for a shape (messages).
inline std::string cat_shape(std::span<const std::size_t> shape) {
  std::string s;
  for (std::size_t a = 0; a < shape.size(); ++a) s += (a ? " x " : "") + std::to_string(shape[a]);
  return s;
}

/// a (rows x cols, C order) rotated so that its first axis becomes the last: out (cols x rows).
template <scalar Real>
void rotate_first_axis(std::span<const Real> a, std::size_t rows, std::size_t cols,
                       std::vector<Real>& out) {
  out.resize(rows * cols);
  // blocked, so that both the reads and the writes stay in cache for large grids
  constexpr std::size_t b = 32;
  for (std::size_t i0 = 0; i0 < rows; i0 += b)
    for (std::size_t j0 = 0; j0 < cols; j0 += b)
      for (std::size_t i = i0; i < std::min(rows, i0 + b); ++i)
        for (std::size_t j = j0; j < std::min(cols, j0 + b); ++j)
          out[j * rows + i] = a[i * cols + j];
}

/// The first index and the `order`-th derivative values of the p + 1 basis functions of t
/// that can be non-zero at x (x already mapped into the domain, or extrapolated).
template <scalar Real>
std::size_t basis_row(const knot_vector<Real>& t, const Real& x, std::size_t order,
                      std::span<Real> out, std::vector<Real>& work) {
  const auto p = static_cast<std::size_t>(t.degree());
  const std::size_t span = t.find_span(x);
  if (order == 0) {
    basis_functions(t, span, x, out.first(p + 1));
  } else if (order > p) {
    std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(p + 1), Real(0));
  } else {
    work.resize((order + 1) * (p + 1));
    basis_derivatives(t, span, x, static_cast<int>(order), std::span<Real>(work));
    for (std::size_t j = 0; j <= p; ++j) out[j] = work[order * (p + 1) + j];
  }
  return span - p;
}

/// sum over the (p_a + 1) per-axis active coefficients of prod_a b_a[k_a] c[first_a + k_a]
/// for a C-order coefficient array of the given shape.
template <scalar Real>
[[nodiscard]] Real tensor_contract(std::span<const Real> c, std::span<const std::size_t> shape,
                                   std::span<const std::size_t> first,
                                   std::span<const std::size_t> width,
                                   std::span<const Real> basis /* axis a at a * stride */,
                                   std::size_t stride) {
  const std::size_t n = shape.size();
  if (n == 2) {  // the common case, without the odometer
    Real s(0);
    const std::size_t nc = shape[1];
    for (std::size_t a = 0; a < width[0]; ++a) {
      Real r(0);
      const Real* row = &c[(first[0] + a) * nc + first[1]];
      for (std::size_t b = 0; b < width[1]; ++b) r += basis[stride + b] * row[b];
      s += basis[a] * r;
    }
    return s;
  }
  std::vector<std::size_t> k(n, 0);
  Real s(0);
  for (;;) {
    std::size_t off = 0;
    Real w(1);
    for (std::size_t a = 0; a < n; ++a) {
      off = off * shape[a] + first[a] + k[a];
      w *= basis[a * stride + k[a]];
    }
    s += w * c[off];
    std::size_t a = n;
    while (a > 0) {
      --a;
      if (++k[a] < width[a]) break;
      k[a] = 0;
      if (a == 0) return s;
    }
    if (n == 0) return s;
  }
}

}  // namespace splinekit::detail
