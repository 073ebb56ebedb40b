// SPDX-License-Identifier: MIT
#pragma once
// curve_form: the concept every geometry function (arc length, projection, flattening,
// bounds, intersection, frames, reparameterization) states for its curve argument.

#include <concepts>
#include <splinekit/scalar.hpp>
#include <type_traits>

namespace splinekit {

template <scalar Real>
class bspline;
template <scalar Real>
class nurbs;
template <scalar Real>
class ppoly;
template <scalar Real>
class bezier;

namespace detail {
template <class C>
struct curve_form_traits : std::false_type {};
template <std::floating_point R>
struct curve_form_traits<bspline<R>> : std::true_type {
  using real = R;
};
template <std::floating_point R>
struct curve_form_traits<nurbs<R>> : std::true_type {
  using real = R;
};
template <std::floating_point R>
struct curve_form_traits<ppoly<R>> : std::true_type {
  using real = R;
};
template <std::floating_point R>
struct curve_form_traits<bezier<R>> : std::true_type {
  using real = R;
};
}  // namespace detail

/// A curve form the geometry functions accept: bspline, nurbs, ppoly or bezier over a
/// floating-point type (geometry needs square roots, so exact scalars are not accepted).
/// hermite_spline and uniform_cubic_spline enter geometry as to_ppoly(s), the same curve
/// exactly (docs/vocabulary.md).
template <class C>
concept curve_form = detail::curve_form_traits<std::remove_cvref_t<C>>::value;

/// The scalar type of a curve form.
template <curve_form C>
using curve_real_t = typename detail::curve_form_traits<std::remove_cvref_t<C>>::real;

}  // namespace splinekit
