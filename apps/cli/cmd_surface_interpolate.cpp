// SPDX-License-Identifier: MIT
// splinekit surface interpolate: the B-spline surface through a grid of points (global
// interpolation, The NURBS Book A9.4) or, with --function, the tensor-product interpolant of
// gridded values z[i][j] at (x[i], y[j]) as the surface (x, y, z(x, y)) (docs/grids.md).

#include <fmt/format.h>

#include <memory>
#include <splinekit/grid_spline.hpp>
#include <splinekit/surface_fit.hpp>

#include "common.hpp"
#include "io/grid_input.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_interpolate_options : grid_command_options {
  std::string bc;
};

grid_end end_of(const std::string& name) {
  if (name == "not-a-knot") return grid_end::not_a_knot;
  if (name == "natural") return grid_end::natural;
  if (name == "periodic") return grid_end::periodic;
  throw usage_error(
      fmt::format("--bc '{}': expected not-a-knot, natural or periodic (per axis: X,Y)", name));
}

void run(const surface_interpolate_options& o) {
  const auto deg = parse_int_pair(o.degree, "--degree", 1, 25);
  json_t meta;
  meta["method"] = "interpolate";
  meta["degree"] = {deg[0], deg[1]};
  const input in = read_input(o.grid);
  const auto kind = grid_parameterization(o, meta);
  if (o.function) {
    std::vector<std::string> names;
    const std::string bc =
        o.bc.empty() ? std::string("not-a-knot") : o.bc;  // outlives split's views
    for (const auto item : split(bc, ',')) names.emplace_back(item);
    if (names.size() == 1) names.push_back(names[0]);
    if (names.size() != 2)
      throw usage_error(fmt::format("--bc '{}': expected one condition or two (X,Y)", o.bc));
    const auto g = read_function_grid(in);
    const auto s = interpolate_grid<double>(
        g.x, g.y, g.z,
        {{.degree = deg[0], .start = end_of(names[0]), .end = end_of(names[0])},
         {.degree = deg[1], .start = end_of(names[1]), .end = end_of(names[1])}});
    meta["function"] = true;
    meta["bc"] = names;
    write_output(o.output, dump_json(surface_document_json(s.to_surface(), meta)));
    return;
  }
  if (!o.bc.empty()) throw usage_error("--bc applies to gridded functions (--function)");
  const auto g = read_point_grid(in);
  const auto s = interpolate_surface<double>(g.points, g.rows, g.cols, g.dim, deg[0], deg[1], kind);
  write_output(o.output, dump_json(surface_document_json(s, meta)));
}

}  // namespace

void register_surface_interpolate_command(CLI::App& group) {
  auto o = std::make_shared<surface_interpolate_options>();
  auto* sub = group.add_subcommand(
      "interpolate", "the B-spline surface through a grid of points (or gridded z(x, y))");
  add_grid_options(sub, *o,
                   "grid parameters: uniform, chord (default) or centripetal, averaged over the "
                   "grid's lines");
  sub->add_option("--bc", o->bc,
                  "--function: end conditions per axis, X[,Y]: not-a-knot (default), natural "
                  "(degree 3), periodic")
      ->type_name("X,Y");
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
