// SPDX-License-Identifier: MIT
// splinekit surface intersect DOC (--line "p;d" | --plane "p;n") [--tolerance T]: where a line
// meets a 3-D surface (json {"points": [{"u", "v", "t", "point"}, ...]}) or the curves a plane
// cuts from it as cubic B-spline curve documents within T (json {"curves": [DOC, ...]});
// surface_geometry.hpp.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <splinekit/surface_geometry.hpp>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_intersect_options {
  std::string document;
  std::string line, plane;
  std::optional<double> tolerance;
  std::string output;
};

// 1e-4 of the diagonal of the control points' box (at least 1e-12): the default tolerance.
double default_tolerance(const surface& s) {
  return std::visit(
      [](const auto& f) {
        const auto cp = f.control_points();
        std::array<double, 3> lo{cp[0], cp[1], cp[2]}, hi = lo;
        for (std::size_t i = 0; i + 2 < cp.size(); i += 3)
          for (std::size_t c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], cp[i + c]);
            hi[c] = std::max(hi[c], cp[i + c]);
          }
        return std::max(1e-12, 1e-4 * std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
      },
      s);
}

json_t line_json(const surface& s, const std::array<std::array<double, 3>, 2>& line) {
  json_t points = json_t::array();
  std::visit(
      [&](const auto& f) {
        for (const auto& h : intersect_line(f, line[0], line[1])) {
          json_t p;
          p["u"] = json_number(h.u);
          p["v"] = json_number(h.v);
          p["t"] = json_number(h.t);
          p["point"] = json_numbers(h.point);
          points.push_back(std::move(p));
        }
      },
      s);
  json_t j;
  j["points"] = std::move(points);
  return j;
}

json_t plane_json(const surface& s, const std::array<std::array<double, 3>, 2>& plane, double T) {
  json_t curves = json_t::array();
  std::visit(
      [&](const auto& f) {
        for (auto& k : intersect_plane_curves(f, plane[0], plane[1], T)) {
          json_t meta;
          meta["intersection"] = "plane";
          meta["closed"] = k.closed;
          meta["max_error"] = json_number(k.max_error);
          meta["tolerance"] = json_number(T);
          curves.push_back(document_json(curve(std::move(k.curve)), meta));
        }
      },
      s);
  json_t j;
  j["curves"] = std::move(curves);
  return j;
}

void run(const surface_intersect_options& o) {
  if (o.line.empty() == o.plane.empty())
    throw usage_error("give exactly one of --line and --plane");
  if (!o.line.empty() && o.tolerance)
    throw usage_error("--tolerance applies to --plane only (line points converge to rounding)");
  const auto what = parse_point_direction(o.line.empty() ? o.plane : o.line,
                                          o.line.empty() ? "--plane" : "--line");
  const surface_document doc = load_surface_document(o.document);
  if (surface_dim(doc.shape) != 3)
    throw data_error(fmt::format("{}: the surface has dim {}; intersections need a 3-D surface",
                                 o.document, surface_dim(doc.shape)));
  const json_t j = o.line.empty() ? plane_json(doc.shape, what,
                                               o.tolerance.value_or(default_tolerance(doc.shape)))
                                  : line_json(doc.shape, what);
  write_output(o.output, dump_json(j));
}

}  // namespace

void register_surface_intersect_command(CLI::App& group) {
  auto o = std::make_shared<surface_intersect_options>();
  auto* sub = group.add_subcommand(
      "intersect", "the points where a line meets a surface, or the curves a plane cuts from it");
  sub->add_option("surface", o->document, "surface document (JSON; - for stdin)")
      ->required()
      ->type_name("SURFACE.json");
  sub->add_option("--line", o->line, "the line: a point on it and its direction")
      ->type_name("PX,PY,PZ;DX,DY,DZ");
  sub->add_option("--plane", o->plane, "the plane: a point on it and its normal")
      ->type_name("PX,PY,PZ;NX,NY,NZ");
  add_number_option(sub, "--tolerance", o->tolerance,
                    "--plane: the curves' distance tolerance; default 1e-4 of the control "
                    "net's box diagonal");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
