// SPDX-License-Identifier: MIT
#pragma once
// bezier_piece<Real>: one polynomial span of any form as a (rational) Bézier curve, the one
// type every form's bezier_segments() returns.

#include <cstddef>
#include <span>
#include <splinekit/interval.hpp>
#include <splinekit/scalar.hpp>
#include <vector>

namespace splinekit {

/// One span of a curve as a Bézier curve: degree() + 1 control points of `dim` values (flat,
/// Cartesian) on the piece's own parameter t in [0, 1], which maps linearly onto the form's
/// parameters `range` (u = range.lo + (range.hi - range.lo) t). `weights` is empty for a
/// polynomial piece and holds degree() + 1 positive weights for a rational one (nurbs).
template <scalar Real>
struct bezier_piece {
  interval<Real> range;
  std::size_t dim = 0;
  std::vector<Real> control_points;
  std::vector<Real> weights;

  [[nodiscard]] int degree() const noexcept {
    return static_cast<int>(control_points.size() / dim) - 1;
  }
  [[nodiscard]] std::size_t size() const noexcept { return control_points.size() / dim; }
  [[nodiscard]] bool is_rational() const noexcept { return !weights.empty(); }
  [[nodiscard]] std::span<const Real> control_point(std::size_t i) const {
    return std::span<const Real>(control_points).subspan(i * dim, dim);
  }
};

}  // namespace splinekit
