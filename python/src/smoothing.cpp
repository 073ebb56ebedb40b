// SPDX-License-Identifier: MIT
// Cubic smoothing splines (smoothing.hpp): functions (x, y) and curves (points), lambda given
// or chosen by GCV. Each returns (curve, lam, gcv, dof, residual); the Python layer
// (splinekit/_smoothing.py) makes SciPy's make_smoothing_spline of it.

#include <pybind11/stl.h>

#include <optional>
#include <splinekit/smoothing.hpp>
#include <string>
#include <tuple>

#include "curve.hpp"

namespace splinekit_py {

namespace {

using result_t = std::tuple<curve, real, real, real, real>;

sk::gcv_search search_of(const std::string& s) {
  if (s == "scipy") return sk::gcv_search::scipy;
  if (s == "log") return sk::gcv_search::log_scan;
  throw sk::invalid_input("gcv_search = '" + s + "' must be 'scipy' or 'log'");
}

result_t packed(sk::smoothing_result<real> r) {
  return {curve(std::move(r.spline)), r.lambda, r.gcv, r.dof, r.residual};
}

result_t smoothing(const farray& x, const farray& y, std::optional<farray> w,
                   std::optional<real> lam, const std::string& search) {
  const std::size_t cols = columns_of(y, "y");
  std::vector<real> wv;
  if (w) wv = to_vector(*w);
  sk::smoothing_options o;
  o.search = search_of(search);
  py::gil_scoped_release unlock;
  const std::span<const real> ws(wv);
  return packed(lam ? sk::smoothing_spline<real>(to_span(x), to_span(y), cols, *lam, ws)
                    : sk::smoothing_spline_gcv<real>(to_span(x), to_span(y), cols, ws, o));
}

result_t smoothing_curve(const farray& points, std::optional<farray> w, std::optional<real> lam,
                         const std::string& parameterization, const std::string& search) {
  const std::size_t dim = columns_of(points, "points");
  const auto kind = parameterization == "uniform" ? sk::parameterization::uniform
                    : parameterization == "chord" ? sk::parameterization::chord_length
                    : parameterization == "centripetal"
                        ? sk::parameterization::centripetal
                        : throw sk::invalid_input("parameterization = '" + parameterization +
                                                  "' must be 'uniform', 'chord' or 'centripetal'");
  std::vector<real> wv;
  if (w) wv = to_vector(*w);
  sk::smoothing_options o;
  o.search = search_of(search);
  py::gil_scoped_release unlock;
  const std::span<const real> ws(wv);
  return packed(lam ? sk::smoothing_curve<real>(to_span(points), dim, *lam, kind, ws)
                    : sk::smoothing_curve_gcv<real>(to_span(points), dim, kind, ws, o));
}

}  // namespace

void bind_smoothing(py::module_& m) {
  m.def("smoothing_spline", &smoothing, py::arg("x"), py::arg("y"), py::arg("w"), py::arg("lam"),
        py::arg("gcv_search"));
  m.def("smoothing_curve", &smoothing_curve, py::arg("points"), py::arg("w"), py::arg("lam"),
        py::arg("parameterization"), py::arg("gcv_search"));
}

}  // namespace splinekit_py
