// SPDX-License-Identifier: MIT
#pragma once
// The surface objects the Python package wraps (surfaces.cpp, grids.cpp): a B-spline or NURBS
// surface, and the helpers both binding files share.

#include <string>
#include <variant>

#include "curve.hpp"

namespace splinekit_py {

using bsurface_t = sk::bspline_surface<real>;
using nsurface_t = sk::nurbs_surface<real>;

// A surface in one of the two forms (immutable once built).
struct surface {
  std::variant<bsurface_t, nsurface_t> form;
};

// The boundary policy named by the package: "raise", "clamp", "extrapolate" or "periodic".
[[nodiscard]] inline sk::boundary boundary_named(const std::string& name) {
  if (name == "raise") return sk::boundary::error;
  if (name == "clamp") return sk::boundary::clamp;
  if (name == "extrapolate") return sk::boundary::extrapolate;
  if (name == "periodic") return sk::boundary::periodic;
  throw py::value_error("extrapolate = '" + name +
                        "': expected 'raise', 'clamp', 'extrapolate' or 'periodic'");
}

// A (d0, d1, ...) float64 array filled from a flat vector.
[[nodiscard]] inline py::array_t<real> shaped(std::span<const real> v,
                                              std::vector<py::ssize_t> shape) {
  py::array_t<real> a(shape);
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

void bind_surfaces(py::module_& m);
void bind_grids(py::module_& m);

}  // namespace splinekit_py
