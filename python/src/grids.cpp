// SPDX-License-Identifier: MIT
// Gridded data (grid_spline.hpp): the N-D tensor-product spline through values on a
// rectilinear grid (a degree and end conditions per axis), evaluated at points and on grids,
// its knots and coefficients, and the 2-D case as a surface.

#include <pybind11/stl.h>

#include "surface.hpp"

namespace splinekit_py {

namespace {

using grid_t = sk::grid_spline<real>;

sk::grid_end end_named(const std::string& e) {
  if (e == "not-a-knot") return sk::grid_end::not_a_knot;
  if (e == "natural") return sk::grid_end::natural;
  if (e == "clamped") return sk::grid_end::clamped;
  if (e == "periodic") return sk::grid_end::periodic;
  throw py::value_error("end condition '" + e +
                        "': expected 'not-a-knot', 'natural', 'clamped' or 'periodic'");
}

// axes: one 1-D array per axis; values: the grid's values in C order; per axis a degree, the
// two end conditions and the two slopes (clamped).
grid_t interpolate(const std::vector<farray>& axes, const farray& values,
                   const std::vector<int>& degrees, const std::vector<std::string>& starts,
                   const std::vector<std::string>& ends, const std::vector<real>& start_slopes,
                   const std::vector<real>& end_slopes) {
  const std::size_t n = axes.size();
  if (degrees.size() != n || starts.size() != n || ends.size() != n || start_slopes.size() != n ||
      end_slopes.size() != n)
    throw py::value_error("one degree and end condition per axis");
  std::vector<std::vector<real>> ax;
  std::vector<sk::grid_axis<real>> opt;
  for (std::size_t a = 0; a < n; ++a) {
    if (axes[a].ndim() != 1)
      throw py::value_error("points[" + std::to_string(a) + "] must be a 1-D array");
    ax.push_back(to_vector(axes[a]));
    opt.push_back({.degree = degrees[a],
                   .start = end_named(starts[a]),
                   .end = end_named(ends[a]),
                   .start_slope = start_slopes[a],
                   .end_slope = end_slopes[a]});
  }
  const auto v = to_span(values);
  py::gil_scoped_release unlock;
  return sk::interpolate_grid<real>(ax, v, std::move(opt));
}

grid_t from_knots(const std::vector<farray>& knots, const std::vector<int>& degrees,
                  const farray& coefficients, const std::vector<bool>& periodic) {
  if (degrees.size() != knots.size()) throw py::value_error("one degree per knot vector");
  std::vector<sk::knot_vector<real>> t;
  for (std::size_t a = 0; a < knots.size(); ++a) t.emplace_back(to_vector(knots[a]), degrees[a]);
  return grid_t(std::move(t), to_vector(coefficients), periodic);
}

std::vector<int> orders_of(const std::vector<int>& orders, std::size_t n) {
  if (!orders.empty() && orders.size() != n)
    throw py::value_error("orders has " + std::to_string(orders.size()) + " values for " +
                          std::to_string(n) + " variables");
  return orders;
}

// x: (m, ndim) points.
py::array_t<real> eval_points(const grid_t& g, const farray& x, const std::vector<int>& orders,
                              const std::string& policy) {
  if (x.ndim() != 2 || static_cast<std::size_t>(x.shape(1)) != g.ndim())
    throw py::value_error("points must be an (m, " + std::to_string(g.ndim()) + ") array");
  const auto ord = orders_of(orders, g.ndim());
  const auto b = boundary_named(policy);
  py::array_t<real> out(x.shape(0));
  const std::span<real> dst(out.mutable_data(), static_cast<std::size_t>(x.shape(0)));
  py::gil_scoped_release unlock;
  g.eval(to_span(x), dst, ord, b);
  return out;
}

py::array_t<real> eval_grid(const grid_t& g, const std::vector<farray>& axes,
                            const std::vector<int>& orders, const std::string& policy) {
  std::vector<std::vector<real>> ax;
  std::vector<py::ssize_t> shape;
  for (const auto& a : axes) {
    if (a.ndim() != 1) throw py::value_error("grid axes must be 1-D arrays");
    ax.push_back(to_vector(a));
    shape.push_back(a.size());
  }
  const auto ord = orders_of(orders, g.ndim());
  const auto b = boundary_named(policy);
  std::vector<real> v;
  {
    py::gil_scoped_release unlock;
    v = g.grid(ax, ord, b);
  }
  return shaped(v, shape);
}

}  // namespace

void bind_grids(py::module_& m) {
  py::class_<grid_t>(m, "GridSpline", "A tensor-product spline on a grid (internal).")
      .def_static("interpolate", &interpolate, py::arg("axes"), py::arg("values"),
                  py::arg("degrees"), py::arg("starts"), py::arg("ends"), py::arg("start_slopes"),
                  py::arg("end_slopes"))
      .def_static("from_knots", &from_knots, py::arg("knots"), py::arg("degrees"),
                  py::arg("coefficients"), py::arg("periodic"))
      .def_property_readonly("ndim", &grid_t::ndim)
      .def("degree", &grid_t::degree)
      .def("knots", [](const grid_t& g, std::size_t a) { return to_array(g.knots(a).values()); })
      .def("domain",
           [](const grid_t& g, std::size_t a) {
             const auto d = g.domain(a);
             return py::make_tuple(d.lo, d.hi);
           })
      .def("periodic", &grid_t::periodic)
      .def("shape",
           [](const grid_t& g) {
             return std::vector<std::size_t>(g.shape().begin(), g.shape().end());
           })
      .def("coefficients",
           [](const grid_t& g) {
             std::vector<py::ssize_t> sh(g.shape().begin(), g.shape().end());
             return shaped(g.coefficients(), sh);
           })
      .def("eval", &eval_points, py::arg("x"), py::arg("orders"), py::arg("policy"))
      .def("grid", &eval_grid, py::arg("axes"), py::arg("orders"), py::arg("policy"))
      .def("to_surface", [](const grid_t& g) { return surface{g.to_surface()}; });
}

}  // namespace splinekit_py
