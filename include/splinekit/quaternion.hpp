// SPDX-License-Identifier: MIT
#pragma once
// quaternion<Real>: a small value type (w, x, y, z) for rotations: product, conjugate,
// normalization, log/exp, slerp, rotation matrices, axis-angle and rotating a vector.
// The arithmetic works for any field type (double, splinekit::rational); the transcendental
// functions need a floating-point Real. docs/rotation.md.

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <string_view>

namespace splinekit {

/// A quaternion w + x i + y j + z k. A unit quaternion q represents the rotation
/// v -> q v q* (active, right-handed); q and -q are the same rotation.
template <class Real>
struct quaternion {
  Real w{1}, x{0}, y{0}, z{0};

  /// The Hamilton product (composition: (a * b) rotates by b first, then by a).
  [[nodiscard]] friend constexpr quaternion operator*(const quaternion& a, const quaternion& b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
  }
  [[nodiscard]] friend constexpr quaternion operator+(const quaternion& a, const quaternion& b) {
    return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
  }
  [[nodiscard]] friend constexpr quaternion operator-(const quaternion& a, const quaternion& b) {
    return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
  }
  [[nodiscard]] friend constexpr quaternion operator-(const quaternion& a) {
    return {-a.w, -a.x, -a.y, -a.z};
  }
  [[nodiscard]] friend constexpr quaternion operator*(const Real& s, const quaternion& a) {
    return {s * a.w, s * a.x, s * a.y, s * a.z};
  }
  friend bool operator==(const quaternion&, const quaternion&) = default;
};

/// The conjugate w - x i - y j - z k (the inverse of a unit quaternion).
template <class Real>
[[nodiscard]] constexpr quaternion<Real> conjugate(const quaternion<Real>& q) {
  return {q.w, -q.x, -q.y, -q.z};
}

/// The 4-D dot product w1 w2 + x1 x2 + y1 y2 + z1 z2.
template <class Real>
[[nodiscard]] constexpr Real dot(const quaternion<Real>& a, const quaternion<Real>& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

/// The Euclidean norm sqrt(w^2 + x^2 + y^2 + z^2), without overflow or underflow.
template <std::floating_point Real>
[[nodiscard]] Real norm(const quaternion<Real>& q) {
  return std::hypot(std::hypot(q.w, q.x), std::hypot(q.y, q.z));
}

/// q / |q|.
/// @throws invalid_input  a component is not finite or the norm is zero; the message starts
///         with `name` (e.g. "keys[3]")
template <std::floating_point Real>
[[nodiscard]] quaternion<Real> normalize(const quaternion<Real>& q,
                                         std::string_view name = "quaternion") {
  const Real c[4] = {q.w, q.x, q.y, q.z};
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(c[i]))
      throw invalid_input(detail::cat(name, " = (", q.w, ", ", q.x, ", ", q.y, ", ", q.z,
                                      ") has a component that is not finite"));
  const Real n = norm(q);
  if (!(n > Real(0)))
    throw invalid_input(detail::cat(name, " = (", q.w, ", ", q.x, ", ", q.y, ", ", q.z,
                                    ") has zero norm and is no rotation"));
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

/// exp of a pure quaternion v = (0, x, y, z): (cos|v|, sin|v| v/|v|); the w of the argument
/// is ignored. A unit quaternion. Accurate for |v| -> 0 (sinc by its series).
template <std::floating_point Real>
[[nodiscard]] quaternion<Real> exp(const quaternion<Real>& v);

/// log of a unit quaternion q: the pure quaternion (0, theta n) with q = (cos theta,
/// sin theta n), theta = atan2(|(x, y, z)|, w) in [0, pi] (a rotation by 2 theta about n).
/// Accurate for theta -> 0; the result for a non-unit q is that of q / |q|.
template <std::floating_point Real>
[[nodiscard]] quaternion<Real> log(const quaternion<Real>& q);

/// Spherical linear interpolation a (a* b)^h (Shoemake): h = 0 gives a, h = 1 gives b
/// (to rounding). It follows the arc from a to b as given: pass b with dot(a, b) >= 0
/// (flip one) for the shorter rotation.
template <std::floating_point Real>
[[nodiscard]] quaternion<Real> slerp(const quaternion<Real>& a, const quaternion<Real>& b, Real h) {
  return a * exp(h * log(conjugate(a) * b));
}

/// The unit quaternion of a rotation by `angle` radians about `axis` (any non-zero length).
/// @throws invalid_input  a zero or non-finite axis, a non-finite angle
template <std::floating_point Real>
[[nodiscard]] quaternion<Real> from_axis_angle(const std::array<Real, 3>& axis, Real angle);

/// Axis (unit) and angle in [0, pi] of a unit quaternion; the identity gives axis (1, 0, 0)
/// and angle 0.
template <std::floating_point Real>
struct axis_angle {
  std::array<Real, 3> axis;
  Real angle;
};
template <std::floating_point Real>
[[nodiscard]] axis_angle<Real> to_axis_angle(const quaternion<Real>& q);

/// The 3x3 rotation matrix of a unit quaternion, row-major: R v = q v q*.
template <std::floating_point Real>
[[nodiscard]] std::array<Real, 9> to_matrix(const quaternion<Real>& q);

/// The unit quaternion (w >= 0) of a rotation matrix (row-major), by Shepperd's method (the
/// largest of the four diagonal combinations), so it is accurate for every rotation.
/// @throws invalid_input  m is not a rotation to 1e-6 (R R^T = I, det R = 1) or not finite
template <std::floating_point Real>
[[nodiscard]] quaternion<Real> from_matrix(const std::array<Real, 9>& m);

/// q v q* for a unit q (the vector v rotated), by v + 2 w (u x v) + 2 u x (u x v).
template <std::floating_point Real>
[[nodiscard]] std::array<Real, 3> rotate(const quaternion<Real>& q, const std::array<Real, 3>& v) {
  const Real tx = 2 * (q.y * v[2] - q.z * v[1]);
  const Real ty = 2 * (q.z * v[0] - q.x * v[2]);
  const Real tz = 2 * (q.x * v[1] - q.y * v[0]);
  return {v[0] + q.w * tx + (q.y * tz - q.z * ty), v[1] + q.w * ty + (q.z * tx - q.x * tz),
          v[2] + q.w * tz + (q.x * ty - q.y * tx)};
}

}  // namespace splinekit

#include <splinekit/detail/quaternion.hpp>
