// SPDX-License-Identifier: MIT
#pragma once
// glTF 2.0 animation samplers (no JSON here: the arrays a sampler's accessors hold) and
// their exact conversions to and from splinekit forms: STEP and LINEAR to ppoly, CUBICSPLINE
// to hermite_spline, rotations to rotation_spline; any curve or rotation spline back to a
// sampler, exactly where the form allows and within a tolerance otherwise. docs/gltf.md.

#include <cstddef>
#include <splinekit/convert.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/rotation.hpp>
#include <variant>
#include <vector>

namespace splinekit {

enum class gltf_interpolation { step, linear, cubicspline };
enum class gltf_path { translation, rotation, scale, weights };

/// "STEP", "LINEAR", "CUBICSPLINE" and "translation", "rotation", "scale", "weights".
[[nodiscard]] const char* to_string(gltf_interpolation i) noexcept;
[[nodiscard]] const char* to_string(gltf_path p) noexcept;

/// One glTF animation sampler with its target path: the input accessor (key times, seconds,
/// >= 0, strictly increasing) and the output accessor (components values per key; three
/// groups per key for CUBICSPLINE: in-tangent, value, out-tangent), as float32 as stored.
/// Rotations are stored in glTF's order (x, y, z, w), scalar last; the conversions reorder
/// them to and from splinekit's quaternion (w, x, y, z).
struct gltf_sampler {
  std::vector<float> input;
  std::vector<float> output;
  gltf_interpolation interpolation = gltf_interpolation::linear;
  gltf_path path = gltf_path::translation;
  std::size_t components = 3;  ///< 3 (translation, scale), 4 (rotation), targets (weights)
};

/// Checks a sampler: at least one key (two for CUBICSPLINE and LINEAR), finite times
/// >= 0 and strictly increasing, components 3 / 4 / >= 1 by path, output size
/// keys * components (* 3 for CUBICSPLINE), finite values, non-zero rotation values.
/// @throws invalid_input  naming input[i] or output[i]
void validate(const gltf_sampler& s);

/// A translation, scale or weights sampler as a curve of dim = components:
/// STEP: a piecewise constant ppoly (order 1) with one piece per key; the last piece
///   [t_{n-1}, nextafter(t_{n-1})] holds the last value, so the value at t_{n-1} is the
///   last key's, as in glTF (values are held from a key until the next);
/// LINEAR: a piecewise linear ppoly (order 2), v_k + (t - t_k)(v_{k+1} - v_k) / h_k;
/// CUBICSPLINE: hermite_spline with points v_k, incoming tangents a_k and outgoing b_k, keys
///   t_k. glTF's tangents are derivatives d/dt (the spec's p(t) = h00 v_k + t_d h10 b_k +
///   h01 v_{k+1} + t_d h11 a_{k+1} multiplies them by the key interval t_d), which is exactly
///   what hermite_spline takes: no further scaling.
/// @throws invalid_input  validate(s) fails, or s.path is rotation
[[nodiscard]] std::variant<ppoly<double>, hermite_spline<double>> to_curve(const gltf_sampler& s);

/// A rotation sampler as a rotation spline: STEP -> step, LINEAR -> slerp (glTF's shortest
/// path slerp), CUBICSPLINE -> gltf_cubic (the spec's cubic on the components, then
/// normalized).
/// @throws invalid_input  validate(s) fails, or s.path is not rotation
[[nodiscard]] rotation_spline<double> to_rotation(const gltf_sampler& s);

/// A sampler written from a form, with the largest deviation measured.
struct gltf_written {
  gltf_sampler sampler;
  double max_error = 0;  ///< 0 when exact (up to the float32 rounding of the values)
  bool exact = false;
};

/// Any splinekit curve as a translation, scale or weights sampler. Exact (up to float32):
/// hermite_spline -> CUBICSPLINE; a ppoly of order 1 -> STEP, order 2 and C0 -> LINEAR,
/// order 3-4 and C0 -> CUBICSPLINE (a cubic is its Hermite interpolant); other forms
/// (bspline, nurbs, bezier, or discontinuous pieces) go through to_ppoly when cubic and
/// C0, otherwise are sampled: CUBICSPLINE keys with the curve's values and derivatives at
/// the breakpoints and at m equal steps between them, m doubling until the max distance
/// measured at 8 points per step is <= tolerance (or m = 4096: then max_error says what
/// was reached).
/// @param tolerance  absolute, > 0 (sampled forms only)
/// @throws invalid_input  domain starting below 0 (glTF times are >= 0), path rotation,
///         a non-positive tolerance
template <class Curve>
[[nodiscard]] gltf_written to_gltf_sampler(const Curve& c, gltf_path path, double tolerance = 1e-6);

/// A rotation spline as a rotation sampler: step -> STEP, slerp -> LINEAR, gltf_cubic ->
/// CUBICSPLINE exactly (keys unit to 1e-6 as given, others normalized); squad, Catmull-Rom,
/// Kochanek-Bartels sampled as CUBICSPLINE (values and component derivatives q'(t) at the keys and
/// at m steps between, m doubling) until the max rotation angle between the two, measured at 8
/// points per step, is
/// <= tolerance (radians).
[[nodiscard]] gltf_written to_gltf_sampler(const rotation_spline<double>& r,
                                           double tolerance = 1e-6);

}  // namespace splinekit

#include <splinekit/detail/gltf.hpp>
