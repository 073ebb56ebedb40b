// SPDX-License-Identifier: MIT
// CAD exchange (exchange.hpp): curves to and from STEP, IGES and DXF text, and SVG import.
// Readers return compiled curves (bspline or nurbs); writers take bspline, nurbs or ppoly
// curves (a ppoly as its exact B-spline form).

#include <pybind11/stl.h>

#include "curve.hpp"

namespace splinekit_py {

namespace {

std::vector<curve> read_exchange(const std::string& format, const std::string& text) {
  std::vector<sk::exchange_curve> records;
  {
    py::gil_scoped_release unlock;
    if (format == "step") {
      records = sk::read_step(text);
    } else if (format == "iges") {
      records = sk::read_iges(text);
    } else if (format == "dxf") {
      records = sk::read_dxf(text);
    } else if (format == "svg") {
      records = sk::read_svg(text);
    } else if (format == "svg-path") {
      records = sk::read_svg_path(text);
    } else {
      throw py::value_error("unknown exchange format '" + format + "'");
    }
  }
  std::vector<curve> out;
  for (const auto& r : records)
    out.emplace_back(std::visit([](auto&& f) { return form_t(std::move(f)); }, sk::to_form(r)));
  return out;
}

std::string write_exchange(const std::string& format, const std::vector<curve>& curves) {
  std::vector<sk::exchange_curve> records;
  for (const auto& c : curves)
    records.push_back(std::visit(
        [](const auto& f) {
          using F = std::decay_t<decltype(f)>;
          if constexpr (std::is_same_v<F, ppoly_t>) {
            return sk::to_exchange(sk::to_bspline(f));
          } else {
            return sk::to_exchange(f);
          }
        },
        c.form()));
  py::gil_scoped_release unlock;
  if (format == "step") return sk::write_step(records);
  if (format == "iges") return sk::write_iges(records);
  if (format == "dxf") return sk::write_dxf(records);
  throw py::value_error("unknown exchange format '" + format + "' to write");
}

}  // namespace

void bind_exchange(py::module_& m) {
  m.def("read_exchange", &read_exchange, py::arg("format"), py::arg("text"));
  m.def("write_exchange", &write_exchange, py::arg("format"), py::arg("curves"));
}

}  // namespace splinekit_py
