// SPDX-License-Identifier: MIT
// The CAD curve toolkit (curve_edit.hpp, conics.hpp, offset.hpp) on the package's curves:
// reverse, subcurve, join, transform, extend, continuity at the knots, degree reduction,
// offsets, and circular and elliptic arcs as exact NURBS. docs/cad_tools.md.

#include <pybind11/stl.h>

#include "curve.hpp"

namespace splinekit_py {

namespace {

sk::continuity continuity_of(const std::string& c) {
  if (c == "c0") return sk::continuity::c0;
  if (c == "g1") return sk::continuity::g1;
  if (c == "c1") return sk::continuity::c1;
  if (c == "c2") return sk::continuity::c2;
  throw sk::invalid_input("continuity = '" + c + "': expected 'c0', 'g1', 'c1' or 'c2'");
}

sk::angle_unit unit_of(const std::string& u) {
  if (u == "radians") return sk::angle_unit::radians;
  if (u == "degrees") return sk::angle_unit::degrees;
  throw sk::invalid_input("unit = '" + u + "': expected 'radians' or 'degrees'");
}

// The curve as a B-spline (a ppoly converts exactly); a NURBS is refused, naming `what`.
bspline_t polynomial(const curve& c, const std::string& what) {
  if (const auto* b = std::get_if<bspline_t>(&c.form())) return *b;
  if (const auto* p = std::get_if<ppoly_t>(&c.form())) return sk::to_bspline(*p);
  throw sk::invalid_input(what +
                          ": a NURBS curve is not supported here (a polynomial form is needed)");
}

// The curve as a NURBS (unit weights for a polynomial form).
nurbs_t rational(const curve& c) {
  if (const auto* n = std::get_if<nurbs_t>(&c.form())) return *n;
  const bspline_t b = polynomial(c, "");
  return nurbs_t(b.knots(), std::vector<real>(b.control_points().begin(), b.control_points().end()),
                 std::vector<real>(b.size(), 1.0), b.dim());
}

// f(form) for every form, the GIL released; the result is the same kind of form.
template <class F>
curve each_form(const curve& c, F&& f) {
  py::gil_scoped_release unlock;
  return std::visit([&](const auto& s) { return curve(form_t(f(s))); }, c.form());
}

curve reverse(const curve& c) {
  return each_form(c, [](const auto& s) { return sk::reverse(s); });
}

curve subcurve(const curve& c, real a, real b) {
  return each_form(c, [&](const auto& s) { return sk::subcurve(s, a, b); });
}

curve transform(const curve& c, const std::vector<std::vector<real>>& matrix) {
  return each_form(c, [&](const auto& s) { return sk::transform(s, matrix); });
}

py::tuple join(const curve& a, const curve& b, const std::string& cont, real tolerance) {
  const auto k = continuity_of(cont);
  const bool rat = a.kind() == "nurbs" || b.kind() == "nurbs";
  if (rat) {
    const auto r = sk::join(rational(a), rational(b), k, tolerance);
    return py::make_tuple(curve(r.curve), r.gap, r.moved, r.scale);
  }
  const auto r = sk::join(polynomial(a, "join"), polynomial(b, "join"), k, tolerance);
  return py::make_tuple(curve(r.curve), r.gap, r.moved, r.scale);
}

curve extend(const curve& c, const farray& point, const std::string& cont, const std::string& at) {
  if (at != "start" && at != "end")
    throw sk::invalid_input("at = '" + at + "': expected 'start' or 'end'");
  const auto s = polynomial(c, "extend");
  const auto k = continuity_of(cont);
  return curve(
      sk::extend(s, to_span(point), k, at == "end" ? sk::curve_end::end : sk::curve_end::start));
}

std::vector<py::tuple> continuity_at(const curve& c, real tolerance) {
  const auto r =
      std::visit([&](const auto& s) { return sk::continuity_at_knots(s, tolerance); }, c.form());
  std::vector<py::tuple> out;
  for (const auto& q : r) out.push_back(py::make_tuple(q.u, q.c, q.g));
  return out;
}

py::tuple reduce_degree(const curve& c, real tolerance) {
  const auto s = polynomial(c, "reduce_degree");
  py::gil_scoped_release unlock;
  auto r = sk::reduce_degree(s, tolerance);
  py::gil_scoped_acquire lock;
  return py::make_tuple(curve(std::move(r.curve)), r.error_bound);
}

py::tuple offset(const curve& c, real distance, real tolerance) {
  py::gil_scoped_release unlock;
  auto r = std::visit([&](const auto& s) { return sk::offset(s, distance, tolerance); }, c.form());
  py::gil_scoped_acquire lock;
  return py::make_tuple(curve(std::move(r.curve)), r.error, r.spans);
}

// An arc of the ellipse center + cos θ u + sin θ v (any dimension).
curve elliptic_arc(const farray& center, const farray& u, const farray& v, real start, real end,
                   const std::string& unit) {
  return curve(
      sk::elliptic_arc<real>(to_span(center), to_span(u), to_span(v), start, end, unit_of(unit)));
}

curve circular_arc(const farray& center, const farray& x, const farray& y, real r, real start,
                   real end, const std::string& unit) {
  return curve(sk::circular_arc<real>(to_span(center), to_span(x), to_span(y), r, start, end,
                                      unit_of(unit)));
}

curve ellipse_arc(const farray& center, real rx, real ry, real rotation, real start, real end,
                  const std::string& unit) {
  if (center.size() != 2)
    throw sk::invalid_input("ellipse: center has " + std::to_string(center.size()) +
                            " coordinates; a planar ellipse needs 2");
  return curve(sk::ellipse_arc<real>({center.data()[0], center.data()[1]}, rx, ry, rotation, start,
                                     end, unit_of(unit)));
}

}  // namespace

void bind_cad(py::module_& m) {
  m.def("cad_reverse", &reverse, py::arg("curve"));
  m.def("cad_subcurve", &subcurve, py::arg("curve"), py::arg("a"), py::arg("b"));
  m.def("cad_transform", &transform, py::arg("curve"), py::arg("matrix"));
  m.def("cad_join", &join, py::arg("a"), py::arg("b"), py::arg("continuity"), py::arg("tolerance"));
  m.def("cad_extend", &extend, py::arg("curve"), py::arg("point"), py::arg("continuity"),
        py::arg("at"));
  m.def("cad_continuity_at_knots", &continuity_at, py::arg("curve"), py::arg("tolerance"));
  m.def("cad_reduce_degree", &reduce_degree, py::arg("curve"), py::arg("tolerance"));
  m.def("cad_offset", &offset, py::arg("curve"), py::arg("distance"), py::arg("tolerance"));
  m.def("cad_elliptic_arc", &elliptic_arc, py::arg("center"), py::arg("u"), py::arg("v"),
        py::arg("start"), py::arg("end"), py::arg("unit"));
  m.def("cad_circular_arc", &circular_arc, py::arg("center"), py::arg("x"), py::arg("y"),
        py::arg("radius"), py::arg("start"), py::arg("end"), py::arg("unit"));
  m.def("cad_ellipse_arc", &ellipse_arc, py::arg("center"), py::arg("rx"), py::arg("ry"),
        py::arg("rotation"), py::arg("start"), py::arg("end"), py::arg("unit"));
}

}  // namespace splinekit_py
