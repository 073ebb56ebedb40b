// SPDX-License-Identifier: MIT
// Exact arithmetic: the library's constructors on splinekit::rational. Numbers cross the
// boundary as exact text ("5/6"), which the package turns into fractions.Fraction.

#include <pybind11/stl.h>

#include "curve.hpp"

namespace splinekit_py {

namespace {

using q = sk::rational;
using strings = std::vector<std::string>;
using qppoly = sk::ppoly<q>;

std::vector<q> parse_all(const strings& s) {
  std::vector<q> out;
  out.reserve(s.size());
  for (const auto& t : s) out.push_back(q::parse(t));
  return out;
}

strings text_of(std::span<const q> v) {
  strings out;
  out.reserve(v.size());
  for (const auto& x : v) out.push_back(x.to_string());
  return out;
}

// (breakpoints, coefficients flat as (segment, power, coordinate) ascending, order, dim)
py::tuple ppoly_text(const qppoly& p) {
  return py::make_tuple(text_of(p.breakpoints()), text_of(p.coefficients()), p.order(), p.dim());
}

sk::point_spline_options<q> options(bool closed) {
  sk::point_spline_options<q> o;
  o.closed = closed;
  return o;
}

}  // namespace

void bind_exact(py::module_& m) {
  auto e = m.def_submodule("exact", "exact rational constructors (text in, text out)");
  e.def("basis_polynomial", [](const strings& knots, int degree, std::size_t index) {
    const auto t = parse_all(knots);
    const auto pieces = sk::basis_polynomial(std::span<const q>(t), degree, index);
    py::list out;
    for (const auto& p : pieces)
      out.append(py::make_tuple(p.lo.to_string(), p.hi.to_string(), text_of(p.coefficients)));
    return out;
  });
  e.def("segment_from_conditions",
        [](const std::vector<std::tuple<int, int, strings>>& conditions) {
          std::vector<sk::segment_condition<q>> c;
          for (const auto& [at, d, v] : conditions) c.push_back({at, d, parse_all(v)});
          return ppoly_text(
              sk::segment_from_conditions(std::span<const sk::segment_condition<q>>(c)));
        });
  e.def("cubic_spline", [](const strings& x, const strings& y, std::size_t cols, int lk,
                           const strings& lv, int rk, const strings& rv) {
    const auto xv = parse_all(x), yv = parse_all(y);
    return ppoly_text(sk::cubic_spline<q>(std::span<const q>(xv), std::span<const q>(yv), cols,
                                          cubic_end_of(lk, parse_all(lv)),
                                          cubic_end_of(rk, parse_all(rv))));
  });
  e.def("hermite", [](const strings& points, const strings& tangents, std::size_t dim) {
    const auto p = parse_all(points), d = parse_all(tangents);
    return ppoly_text(
        pieces_of(sk::hermite_spline<q>(std::span<const q>(p), std::span<const q>(d), dim)));
  });
  e.def("cardinal",
        [](const strings& points, std::size_t dim, const std::string& tension, bool closed) {
          const auto p = parse_all(points);
          return ppoly_text(pieces_of(
              sk::cardinal<q>(std::span<const q>(p), dim, q::parse(tension), options(closed))));
        });
  e.def("catmull_rom",
        [](const strings& points, std::size_t dim, const std::string& alpha, bool closed) {
          const auto p = parse_all(points);
          sk::catmull_rom_options<q> o;
          o.alpha = q::parse(alpha);
          o.closed = closed;
          return ppoly_text(pieces_of(sk::catmull_rom<q>(std::span<const q>(p), dim, o)));
        });
  e.def("kochanek_bartels", [](const strings& points, std::size_t dim, const strings& t,
                               const strings& c, const strings& b, bool closed) {
    const auto p = parse_all(points), tv = parse_all(t), cv = parse_all(c), bv = parse_all(b);
    return ppoly_text(pieces_of(
        sk::kochanek_bartels<q>(std::span<const q>(p), dim, std::span<const q>(tv),
                                std::span<const q>(cv), std::span<const q>(bv), options(closed))));
  });
}

}  // namespace splinekit_py
