// SPDX-License-Identifier: MIT
// The constructors: cubic splines with any end conditions, PCHIP, Akima, B-spline
// interpolation and least-squares fitting (periodic as well), and the Hermite family
// (Hermite, cardinal, Catmull-Rom, Kochanek-Bartels). Data arrive as (points, columns) arrays.

#include <pybind11/stl.h>

#include "curve.hpp"

namespace splinekit_py {

namespace {

curve cubic(const farray& x, const farray& y, int left_kind, const farray& left_values,
            int right_kind, const farray& right_values) {
  const std::size_t cols = columns_of(y, "y");
  const auto left = cubic_end_of(left_kind, to_vector(left_values));
  const auto right = cubic_end_of(right_kind, to_vector(right_values));
  py::gil_scoped_release unlock;
  return curve(sk::cubic_spline<real>(to_span(x), to_span(y), cols, left, right));
}

curve monotone(const farray& x, const farray& y, const std::string& method) {
  const std::size_t cols = columns_of(y, "y");
  py::gil_scoped_release unlock;
  if (method == "pchip") return curve(sk::pchip<real>(to_span(x), to_span(y), cols));
  if (method == "akima") return curve(sk::akima<real>(to_span(x), to_span(y), cols));
  if (method == "makima") return curve(sk::makima<real>(to_span(x), to_span(y), cols));
  throw sk::invalid_input("method = '" + method + "' must be 'pchip', 'akima' or 'makima'");
}

// End derivatives as a list of (order, values) pairs.
std::vector<sk::end_derivative<real>> end_derivatives(
    const std::vector<std::pair<int, farray>>& list) {
  std::vector<sk::end_derivative<real>> out;
  for (const auto& [order, values] : list) out.push_back({order, to_vector(values)});
  return out;
}

curve interpolate(const farray& x, const farray& y, int k, std::optional<farray> t,
                  const std::vector<std::pair<int, farray>>& start,
                  const std::vector<std::pair<int, farray>>& end) {
  const std::size_t cols = columns_of(y, "y");
  sk::interpolation_options<real> o;
  o.degree = k;
  o.placement = t ? sk::knot_placement::given : sk::knot_placement::scipy;
  if (t) o.knots = to_vector(*t);
  o.start = end_derivatives(start);
  o.end = end_derivatives(end);
  py::gil_scoped_release unlock;
  return curve(sk::interpolate<real>(to_span(x), to_span(y), cols, o));
}

curve fit(const farray& x, const farray& y, const farray& t, int k, std::optional<farray> w) {
  const std::size_t cols = columns_of(y, "y");
  sk::knot_vector<real> knots(to_vector(t), k);
  std::vector<real> wv;
  if (w) wv = to_vector(*w);
  py::gil_scoped_release unlock;
  return curve(
      sk::fit<real>(to_span(x), to_span(y), cols, std::move(knots), std::span<const real>(wv)));
}

curve interpolate_periodic(const farray& x, const farray& y, int k) {
  const std::size_t cols = columns_of(y, "y");
  py::gil_scoped_release unlock;
  return curve(sk::interpolate_periodic<real>(to_span(x), to_span(y), cols, k));
}

sk::parameterization parameterization_of(const std::string& kind) {
  if (kind == "uniform") return sk::parameterization::uniform;
  if (kind == "chord_length") return sk::parameterization::chord_length;
  if (kind == "centripetal") return sk::parameterization::centripetal;
  throw sk::invalid_input("parameterization = '" + kind +
                          "' must be 'uniform', 'chord_length' or 'centripetal'");
}

curve closed_curve(const farray& points, int k, const std::string& kind) {
  const std::size_t dim = columns_of(points, "points");
  const auto pk = parameterization_of(kind);
  py::gil_scoped_release unlock;
  return curve(sk::interpolate_closed_curve<real>(to_span(points), dim, pk, k));
}

curve fit_periodic(const farray& x, const farray& y, const farray& breakpoints, int k,
                   std::optional<farray> w) {
  const std::size_t cols = columns_of(y, "y");
  std::vector<real> wv;
  if (w) wv = to_vector(*w);
  py::gil_scoped_release unlock;
  return curve(sk::fit_periodic<real>(to_span(x), to_span(y), cols, to_span(breakpoints), k,
                                      std::span<const real>(wv)));
}

sk::point_spline_options<real> point_options(std::optional<farray> keys, bool closed) {
  sk::point_spline_options<real> o;
  if (keys) o.keys = to_vector(*keys);
  o.closed = closed;
  return o;
}

curve hermite(const farray& points, const farray& tangents, std::optional<farray> keys,
              bool closed) {
  const std::size_t dim = columns_of(points, "points");
  columns_of(tangents, "tangents");
  sk::hermite_options<real> o;
  if (keys) o.keys = to_vector(*keys);
  o.closed = closed;
  py::gil_scoped_release unlock;
  return curve(pieces_of(sk::hermite_spline<real>(to_span(points), to_span(tangents), dim, o)));
}

curve cardinal(const farray& points, real tension, std::optional<farray> keys, bool closed) {
  const std::size_t dim = columns_of(points, "points");
  const auto o = point_options(keys, closed);
  py::gil_scoped_release unlock;
  return curve(pieces_of(sk::cardinal<real>(to_span(points), dim, tension, o)));
}

curve catmull_rom(const farray& points, real alpha, bool closed) {
  const std::size_t dim = columns_of(points, "points");
  sk::catmull_rom_options<real> o;
  o.alpha = alpha;
  o.closed = closed;
  py::gil_scoped_release unlock;
  return curve(pieces_of(sk::catmull_rom<real>(to_span(points), dim, o)));
}

curve kochanek_bartels(const farray& points, const farray& tension, const farray& continuity,
                       const farray& bias, std::optional<farray> keys, bool closed) {
  const std::size_t dim = columns_of(points, "points");
  const auto o = point_options(keys, closed);
  py::gil_scoped_release unlock;
  return curve(pieces_of(sk::kochanek_bartels<real>(to_span(points), dim, to_span(tension),
                                                    to_span(continuity), to_span(bias), o)));
}

}  // namespace

void bind_constructors(py::module_& m) {
  m.def("cubic_spline", &cubic, py::arg("x"), py::arg("y"), py::arg("left_kind"),
        py::arg("left_values"), py::arg("right_kind"), py::arg("right_values"));
  m.def("monotone", &monotone, py::arg("x"), py::arg("y"), py::arg("method"));
  m.def("interpolate", &interpolate, py::arg("x"), py::arg("y"), py::arg("k"), py::arg("t"),
        py::arg("start"), py::arg("end"));
  m.def("fit", &fit, py::arg("x"), py::arg("y"), py::arg("t"), py::arg("k"), py::arg("w"));
  m.def("interpolate_periodic", &interpolate_periodic, py::arg("x"), py::arg("y"), py::arg("k"));
  m.def("interpolate_closed_curve", &closed_curve, py::arg("points"), py::arg("k"),
        py::arg("parameterization"));
  m.def("fit_periodic", &fit_periodic, py::arg("x"), py::arg("y"), py::arg("breakpoints"),
        py::arg("k"), py::arg("w"));
  m.def("hermite", &hermite, py::arg("points"), py::arg("tangents"), py::arg("keys"),
        py::arg("closed"));
  m.def("cardinal", &cardinal, py::arg("points"), py::arg("tension"), py::arg("keys"),
        py::arg("closed"));
  m.def("catmull_rom", &catmull_rom, py::arg("points"), py::arg("alpha"), py::arg("closed"));
  m.def("kochanek_bartels", &kochanek_bartels, py::arg("points"), py::arg("tension"),
        py::arg("continuity"), py::arg("bias"), py::arg("keys"), py::arg("closed"));
}

}  // namespace splinekit_py
