// SPDX-License-Identifier: MIT
#pragma once
// Rotation splines on unit quaternions (slerp, squad, Catmull-Rom, Kochanek-Bartels) with
// analytic angular velocity and acceleration, and a camera rig (a position curve with a
// rotation spline, or with orientations from rotation-minimizing frames). docs/rotation.md.

#include <array>
#include <cstddef>
#include <span>
#include <splinekit/curve_form.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/quaternion.hpp>
#include <string_view>
#include <utility>
#include <vector>

namespace splinekit {

/// How a rotation spline joins its keys.
enum class rotation_method {
  slerp,             ///< piecewise slerp: C0, constant angular velocity within each piece
  squad,             ///< Shoemake's spherical quadrangle: C1 for uniform keys
  catmull_rom,       ///< Kochanek-Bartels with T = C = B = 0: C1 (angular velocity continuous)
  kochanek_bartels,  ///< per-key tension, continuity, bias; C1 where C = 0
  step,              ///< the key's rotation until the next key (glTF STEP)
  gltf_cubic         ///< glTF CUBICSPLINE: cubic Hermite on the components, then normalized
};

/// "slerp", "squad", "catmull-rom", "kochanek-bartels", "step", "gltf-cubic".
[[nodiscard]] std::string_view to_string(rotation_method m) noexcept;
/// The method of one of those names. @throws invalid_input  any other name
[[nodiscard]] rotation_method parse_rotation_method(std::string_view name);

/// The frame an angular velocity or acceleration is expressed in: `world` (fixed axes,
/// omega = 2 q' q*) or `body` (the rotating axes, omega_b = 2 q* q' = R^T omega).
enum class rotation_frame { world, body };

/// A rotation spline q(t) through keys (t_i, q_i), t_i strictly increasing.
///
/// Keys of any non-zero norm are normalized, and each key is negated where needed so that
/// q_{i-1} . q_i >= 0 (the same rotations; the shorter arc between neighbours). The
/// spline returns its keys() bit for bit at the key times and a unit quaternion (|q| = 1
/// to a few ulps) everywhere. Catmull-Rom and Kochanek-Bartels are built in the
/// cumulative Bezier form q(u) = b0 exp(w1 B1(u)) exp(w2 B2(u)) exp(w3 B3(u)) (Kim, Kim &
/// Shin 1995) of the control quaternions of each piece; the tangents are the
/// Kochanek-Bartels ones in the logarithm space with the paper's adjustment for uneven
/// key spacing (for T = C = B = 0: (d_- + d_+) / (t_{i+1} - t_{i-1})). docs/rotation.md
/// has the formulas and the reasons.
///
/// Derivatives are analytic: the evaluation is templated on a second-order jet
/// (forward-mode differentiation of the same formulas), not finite differences.
/// Cost: a binary search plus at most 6 quaternion exp/log per evaluation.
///
/// @throws invalid_input  fewer than 2 keys, times not finite or not strictly increasing
///         (names t[i]), 4 x times.size() != quaternions.size(), a key of zero or
///         non-finite norm (names keys[i]), TCB lists of another length or not finite
///
///     std::vector<double> t{0, 1, 2}, q{1, 0, 0, 0, 0.7071, 0, 0, 0.7071, 0, 0, 0, 1};
///     splinekit::rotation_spline<double> r(t, q, splinekit::rotation_method::squad);
///     splinekit::quaternion<double> half = r(0.5);
///
/// References: K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985;
/// M.-J. Kim, M.-S. Kim, S. Y. Shin, "A general construction scheme for unit quaternion
/// curves with simple high order derivatives", SIGGRAPH 1995; Kochanek & Bartels 1984.
template <std::floating_point Real>
class rotation_spline {
 public:
  /// @param times        key times, strictly increasing, at least 2
  /// @param quaternions  4 values per key: w, x, y, z
  /// @param tension, continuity, bias  Kochanek-Bartels only (ignored otherwise): empty
  ///                     (zero), one value for every key or one per key
  rotation_spline(std::span<const Real> times, std::span<const Real> quaternions,
                  rotation_method method = rotation_method::catmull_rom,
                  std::span<const Real> tension = {}, std::span<const Real> continuity = {},
                  std::span<const Real> bias = {});

  /// glTF CUBICSPLINE rotations: per key an in-tangent, a value and an out-tangent
  /// (4 components each, as in a glTF output accessor, tangents already multiplied by
  /// nothing: they are derivatives d/dt). Values are normalized as keys; the tangents are
  /// taken as given (after the same sign flip as their key).
  [[nodiscard]] static rotation_spline gltf_cubic(std::span<const Real> times,
                                                  std::span<const Real> in_tangents,
                                                  std::span<const Real> values,
                                                  std::span<const Real> out_tangents);

  /// q(t). @throws out_of_domain  t outside domain() under boundary::error, or t not finite
  [[nodiscard]] quaternion<Real> operator()(Real t, boundary b = boundary::error) const;
  /// q(t) as (w, x, y, z) into out (out.size() >= 4).
  void eval(Real t, std::span<Real> out, boundary b = boundary::error) const;
  /// Many times: out[4 i .. 4 i + 3] = q(ts[i]), bit for bit as the point evaluation.
  /// @throws invalid_input  out.size() < 4 ts.size(); out_of_domain naming u[i]
  void eval(std::span<const Real> ts, std::span<Real> out, boundary b = boundary::error) const;

  /// d^k q / dt^k (k = 0, 1, 2) of the quaternion's components, analytic (the unit
  /// quaternion for k = 0). @throws invalid_input  k outside 0..2
  [[nodiscard]] quaternion<Real> derivative(Real t, int k = 1, boundary b = boundary::error) const;

  /// Angular velocity omega(t) (radians per unit of t) in the world or body frame.
  [[nodiscard]] std::array<Real, 3> angular_velocity(Real t,
                                                     rotation_frame f = rotation_frame::world,
                                                     boundary b = boundary::error) const;
  /// Angular acceleration d omega / dt; world and body values are related by R as the
  /// velocities are (omega x omega = 0).
  [[nodiscard]] std::array<Real, 3> angular_acceleration(Real t,
                                                         rotation_frame f = rotation_frame::world,
                                                         boundary b = boundary::error) const;

  [[nodiscard]] interval<Real> domain() const noexcept { return {times_.front(), times_.back()}; }
  [[nodiscard]] rotation_method method() const noexcept { return method_; }
  [[nodiscard]] std::span<const Real> times() const noexcept { return times_; }
  /// The keys: unit, hemisphere-consistent (each may be the negated input).
  [[nodiscard]] std::span<const quaternion<Real>> keys() const noexcept { return keys_; }
  /// The keys as given (not normalized), negated where keys() is: what a writer stores.
  [[nodiscard]] std::span<const quaternion<Real>> input_keys() const noexcept { return raw_; }
  [[nodiscard]] std::span<const Real> tension() const noexcept { return tension_; }
  [[nodiscard]] std::span<const Real> continuity() const noexcept { return continuity_; }
  [[nodiscard]] std::span<const Real> bias() const noexcept { return bias_; }
  /// gltf_cubic only: the in- and out-tangents per key (empty otherwise).
  [[nodiscard]] std::span<const quaternion<Real>> in_tangents() const noexcept { return in_; }
  [[nodiscard]] std::span<const quaternion<Real>> out_tangents() const noexcept { return out_; }
  /// The three quaternions per piece the method derived from the keys (slerp: log of the
  /// step; squad: log step, s_i, log(s_i* s_{i+1}); Catmull-Rom, Kochanek-Bartels: w1, w2,
  /// w3 of the cumulative form).
  [[nodiscard]] std::span<const quaternion<Real>> piece_data() const noexcept { return seg_; }

 private:
  rotation_spline() = default;
  // q on piece i at t, for S = Real or a jet (the derivatives come from the same formulas)
  template <class S>
  [[nodiscard]] quaternion<S> piece(std::size_t i, const S& t) const;
  // the piece holding t after the boundary policy, and the mapped t
  [[nodiscard]] std::pair<std::size_t, Real> locate(Real t, boundary b) const;
  // q, q', q'' at t
  [[nodiscard]] std::array<quaternion<Real>, 3> jets(Real t, boundary b) const;
  void build();
  std::vector<Real> times_, tension_, continuity_, bias_;
  std::vector<quaternion<Real>> keys_, raw_, seg_, in_, out_;
  rotation_method method_ = rotation_method::slerp;
};

/// A camera: a position curve (any splinekit curve of dim 3 evaluating as c(t, b)) and an
/// orientation, both functions of the same t.
template <class Curve, std::floating_point Real>
class camera_rig {
 public:
  struct pose {
    std::vector<Real> position;
    quaternion<Real> orientation;
  };
  camera_rig(Curve position, rotation_spline<Real> orientation)
      : position_(std::move(position)), orientation_(std::move(orientation)) {}
  /// (position(t), orientation(t)). @throws out_of_domain  t outside either domain
  [[nodiscard]] pose operator()(Real t, boundary b = boundary::error) const {
    return {position_(t, b), orientation_(t, b)};
  }
  [[nodiscard]] const Curve& position() const noexcept { return position_; }
  [[nodiscard]] const rotation_spline<Real>& orientation() const noexcept { return orientation_; }

 private:
  Curve position_;
  rotation_spline<Real> orientation_;
};

/// A camera rig whose orientation follows the rotation-minimizing frames of `c` (3-D):
/// the frames at the parameters u become keys (the rotation maps x to the tangent, y to the
/// normal, z to the binormal) of a rotation spline of `method` over the same parameters.
/// Between the samples the orientation is the spline's, so it is within the RMF method's
/// O(h^4) of a rotation-minimizing frame and C1 for Catmull-Rom.
/// @throws invalid_input  as rotation_minimizing_frames and rotation_spline (u strictly
///         increasing, at least 2)
template <curve_form Curve>
[[nodiscard]] camera_rig<Curve, curve_real_t<Curve>> camera_rig_from_frames(
    const Curve& c, std::span<const curve_real_t<Curve>> u,
    rotation_method method = rotation_method::catmull_rom);

}  // namespace splinekit

#include <splinekit/detail/rotation.hpp>
