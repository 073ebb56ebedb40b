// SPDX-License-Identifier: MIT
// splinekit surface fit: the least-squares B-spline surface with N x M control points near a
// grid of points (or, with --function, near gridded values z[i][j] at (x[i], y[j]));
// docs/grids.md.

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <splinekit/surface_fit.hpp>

#include "common.hpp"
#include "io/grid_input.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_fit_options : grid_command_options {
  std::string control_points;
};

void require_increasing(const std::vector<double>& x, const char* name) {
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1]))
      throw data_error(
          fmt::format("{} must be strictly increasing, but {}[{}] = {} and {}[{}] = {}", name, name,
                      i - 1, format_number(x[i - 1]), name, i, format_number(x[i])));
}

void run(const surface_fit_options& o) {
  const auto deg = parse_int_pair(o.degree, "--degree", 1, 25);
  const auto cnt = parse_int_pair(o.control_points, "--control-points", 2, 1000000);
  json_t meta;
  meta["method"] = "least-squares";
  meta["degree"] = {deg[0], deg[1]};
  meta["control_points"] = {cnt[0], cnt[1]};
  const input in = read_input(o.grid);
  point_grid g;
  std::vector<double> u, v;
  const auto kind = grid_parameterization(o, meta);
  if (o.function) {
    const auto f = read_function_grid(in);
    require_increasing(f.x, "x");
    require_increasing(f.y, "y");
    g.rows = f.x.size();
    g.cols = f.y.size();
    g.dim = 3;
    for (std::size_t i = 0; i < g.rows; ++i)
      for (std::size_t j = 0; j < g.cols; ++j)
        g.points.insert(g.points.end(), {f.x[i], f.y[j], f.z[i * g.cols + j]});
    u = f.x;
    v = f.y;
    meta["function"] = true;
  } else {
    g = read_point_grid(in);
    auto uv = surface_parameters<double>(g.points, g.rows, g.cols, g.dim, kind);
    u = std::move(uv.u);
    v = std::move(uv.v);
  }
  const std::span<const double> su(u), sv(v);
  const auto s = fit_surface<double>(g.points, g.rows, g.cols, g.dim, su, sv,
                                     fitting_knots(su, static_cast<std::size_t>(cnt[0]), deg[0]),
                                     fitting_knots(sv, static_cast<std::size_t>(cnt[1]), deg[1]));
  double worst = 0;  // the largest distance of a grid point from its surface point
  for (std::size_t i = 0; i < g.rows; ++i)
    for (std::size_t j = 0; j < g.cols; ++j) {
      const auto p = s(u[i], v[j]);
      double d2 = 0;
      for (std::size_t c = 0; c < g.dim; ++c) {
        const double e = p[c] - g.points[(i * g.cols + j) * g.dim + c];
        d2 += e * e;
      }
      worst = std::max(worst, std::sqrt(d2));
    }
  meta["max_error"] = worst;
  write_output(o.output, dump_json(surface_document_json(s, meta)));
}

}  // namespace

void register_surface_fit_command(CLI::App& group) {
  auto o = std::make_shared<surface_fit_options>();
  auto* sub = group.add_subcommand(
      "fit", "the least-squares B-spline surface with N x M control points near a grid");
  add_grid_options(sub, *o, "grid parameters: uniform, chord (default) or centripetal");
  sub->add_option("--control-points,-n", o->control_points, "control points along u and v")
      ->required()
      ->type_name("N,M");
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
