// SPDX-License-Identifier: MIT
// The geometry of any curve: arc length (with its error bound), equal-arc-length sampling,
// closest points, curvature, bounding boxes, flattening and intersections.

#include <pybind11/stl.h>

#include "curve.hpp"

namespace splinekit_py {

namespace {

py::tuple arc_length(const curve& c, std::optional<real> a, std::optional<real> b, real tol) {
  const auto d = c.domain();
  py::gil_scoped_release unlock;
  const auto r = std::visit(
      [&](const auto& f) { return sk::arc_length(f, a.value_or(d.lo), b.value_or(d.hi), tol); },
      c.form());
  py::gil_scoped_acquire lock;
  return py::make_tuple(r.length, r.error, r.intervals);
}

py::tuple closest_points(const curve& c, const farray& q) {
  const std::size_t dim = columns_of(q, "query points");
  if (dim != c.dim())
    throw sk::invalid_input("query points have " + std::to_string(dim) +
                            " coordinates; the curve has " + std::to_string(c.dim()));
  std::vector<sk::closest_point_result<real>> r;
  {
    py::gil_scoped_release unlock;
    r = std::visit([&](const auto& f) { return sk::closest_points(f, to_span(q)); }, c.form());
  }
  py::array_t<real> u(static_cast<py::ssize_t>(r.size())), dist(static_cast<py::ssize_t>(r.size()));
  py::array_t<real> pts({r.size(), c.dim()});
  for (std::size_t i = 0; i < r.size(); ++i) {
    u.mutable_data()[i] = r[i].u;
    dist.mutable_data()[i] = r[i].distance;
    std::copy(r[i].point.begin(), r[i].point.end(), pts.mutable_data() + i * c.dim());
  }
  return py::make_tuple(u, pts, dist);
}

py::array_t<real> equal_arc(const curve& c, std::size_t n, real tol) {
  std::vector<real> u;
  {
    py::gil_scoped_release unlock;
    u = std::visit([&](const auto& f) { return sk::equal_arc_length_parameters(f, n, tol); },
                   c.form());
  }
  return to_array(u);
}

py::array_t<real> curvature(const curve& c, const farray& u) {
  py::array_t<real> out(u.size());
  {
    py::gil_scoped_release unlock;
    std::visit(
        [&](const auto& f) {
          for (py::ssize_t i = 0; i < u.size(); ++i)
            out.mutable_data()[i] = sk::curvature(f, u.data()[i]);
        },
        c.form());
  }
  return out;
}

py::tuple bounding_box(const curve& c) {
  const auto b = std::visit([](const auto& f) { return sk::bounding_box(f); }, c.form());
  return py::make_tuple(to_array(b.lo), to_array(b.hi), to_array(b.lo_parameter),
                        to_array(b.hi_parameter));
}

py::tuple flatten(const curve& c, real tol) {
  const auto p = std::visit([&](const auto& f) { return sk::flatten(f, tol); }, c.form());
  return py::make_tuple(to_array(p.parameters), to_array(p.points, p.size(), p.dim));
}

py::tuple intersections(const curve& a, const curve& b, real tol) {
  const auto r =
      std::visit([&](const auto& fa, const auto& fb) { return sk::intersections(fa, fb, tol); },
                 a.form(), b.form());
  py::array_t<real> ua(static_cast<py::ssize_t>(r.size())), ub(static_cast<py::ssize_t>(r.size()));
  py::array_t<real> pts({r.size(), a.dim()});
  for (std::size_t i = 0; i < r.size(); ++i) {
    ua.mutable_data()[i] = r[i].u_a;
    ub.mutable_data()[i] = r[i].u_b;
    std::copy(r[i].point.begin(), r[i].point.end(), pts.mutable_data() + i * a.dim());
  }
  return py::make_tuple(ua, ub, pts);
}

}  // namespace

void bind_geometry(py::module_& m) {
  m.def("arc_length", &arc_length, py::arg("curve"), py::arg("a"), py::arg("b"),
        py::arg("tolerance"));
  m.def("closest_points", &closest_points, py::arg("curve"), py::arg("points"));
  m.def("equal_arc_length_parameters", &equal_arc, py::arg("curve"), py::arg("n"),
        py::arg("tolerance"));
  m.def("curvature", &curvature, py::arg("curve"), py::arg("u"));
  m.def("bounding_box", &bounding_box, py::arg("curve"));
  m.def("flatten", &flatten, py::arg("curve"), py::arg("tolerance"));
  m.def("intersections", &intersections, py::arg("a"), py::arg("b"), py::arg("tolerance"));
}

}  // namespace splinekit_py
