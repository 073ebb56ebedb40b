// SPDX-License-Identifier: MIT
// Fitting with automatic knots (fit_auto.hpp): Dierckx's smoothing fit behind splrep/splprep,
// the tolerance fit, global knot removal. Data arrive as (points, columns) arrays; results go
// back as (knots, coefficients (n, columns), ...) tuples that the Python layer shapes as SciPy.

#include <pybind11/stl.h>

#include <splinekit/fit_auto.hpp>

#include "curve.hpp"

namespace splinekit_py {

namespace {

py::tuple spline_arrays(const bspline_t& s) {
  const auto t = s.knots().values();
  const std::size_t dim = s.dim(), n = s.control_points().size() / dim;
  return py::make_tuple(to_array(t), to_array(s.control_points(), n, dim));
}

// (t, c, fp, ier, p): ier as FITPACK numbers it (0, -1, -2, 1, 2, 3).
py::tuple smoothing(const farray& x, const farray& y, std::optional<farray> w, int k, double s,
                    std::size_t max_knots) {
  const std::size_t cols = columns_of(y, "y");
  std::vector<real> wv;
  if (w) wv = to_vector(*w);
  sk::smoothing_fit_options o;
  o.max_knots = max_knots;
  auto r = [&] {
    py::gil_scoped_release unlock;
    return sk::smoothing_fit<real>(to_span(x), to_span(y), cols, s, k, std::span<const real>(wv),
                                   o);
  }();
  static constexpr int ier[] = {0, -1, -2, 1, 2, 3};
  const auto arrays = spline_arrays(r.spline);
  return py::make_tuple(arrays[0], arrays[1], r.residual, ier[static_cast<int>(r.status)], r.p);
}

// (t, c, max_error, reached)
py::tuple tolerance(const farray& u, const farray& y, double tol, int k,
                    std::size_t max_control_points, bool throw_on_miss) {
  const std::size_t cols = columns_of(y, "y");
  sk::tolerance_fit_options o;
  o.max_control_points = max_control_points;
  o.throw_on_miss = throw_on_miss;
  auto r = [&] {
    py::gil_scoped_release unlock;
    return sk::tolerance_fit<real>(to_span(u), to_span(y), cols, tol, k, o);
  }();
  const auto arrays = spline_arrays(r.spline);
  return py::make_tuple(arrays[0], arrays[1], r.max_error, r.reached);
}

// (t, c, max_error, removed)
py::tuple reduce(const farray& t, const farray& c, int k, double tol) {
  const std::size_t cols = columns_of(c, "c");
  bspline_t s(sk::knot_vector<real>(to_vector(t), k), to_vector(c), cols);
  auto r = [&] {
    py::gil_scoped_release unlock;
    return sk::reduce_knots(s, tol);
  }();
  const auto arrays = spline_arrays(r.curve);
  return py::make_tuple(arrays[0], arrays[1], r.max_error, r.removed);
}

py::array_t<real> parameters(const farray& points, const std::string& kind) {
  const std::size_t cols = columns_of(points, "x");
  const auto k = kind == "uniform"       ? sk::parameterization::uniform
                 : kind == "centripetal" ? sk::parameterization::centripetal
                                         : sk::parameterization::chord_length;
  const auto u = sk::curve_parameters(to_span(points), cols, k);
  return to_array(std::span<const real>(u));
}

}  // namespace

void bind_fitting(py::module_& m) {
  m.def("smoothing_fit", &smoothing, py::arg("x"), py::arg("y"), py::arg("w"), py::arg("k"),
        py::arg("s"), py::arg("max_knots"));
  m.def("tolerance_fit", &tolerance, py::arg("u"), py::arg("y"), py::arg("tolerance"), py::arg("k"),
        py::arg("max_control_points"), py::arg("throw_on_miss"));
  m.def("reduce_knots", &reduce, py::arg("t"), py::arg("c"), py::arg("k"), py::arg("tolerance"));
  m.def("curve_parameters", &parameters, py::arg("points"), py::arg("kind"));
}

}  // namespace splinekit_py
