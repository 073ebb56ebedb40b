// SPDX-License-Identifier: MIT
#pragma once
// The `splinekit surface ...` subcommands: one register_surface_xxx_command(surface) per
// subcommand, each in its own cmd_surface_xxx.cpp, called from cmd_surface.cpp; and what
// they share (reading a surface document, the "u,v;u,v" parameter lists).

#include <CLI/CLI.hpp>
#include <array>
#include <splinekit/error.hpp>
#include <splinekit/parameterization.hpp>
#include <string>
#include <variant>
#include <vector>

#include "common.hpp"
#include "io/errors.hpp"
#include "io/surface_document.hpp"

namespace splinekit::cli {

void register_surface_eval_command(CLI::App& group);
void register_surface_interpolate_command(CLI::App& group);
void register_surface_fit_command(CLI::App& group);
void register_surface_normal_command(CLI::App& group);
void register_surface_curvature_command(CLI::App& group);
void register_surface_insert_knot_command(CLI::App& group);
void register_surface_elevate_command(CLI::App& group);
void register_surface_iso_command(CLI::App& group);
void register_surface_split_command(CLI::App& group);
void register_surface_primitive_command(CLI::App& group);
void register_surface_tessellate_command(CLI::App& group);
void register_surface_plot_command(CLI::App& group);
void register_surface_closest_command(CLI::App& group);
void register_surface_intersect_command(CLI::App& group);
void register_surface_revolve_command(CLI::App& group);
void register_surface_extrude_command(CLI::App& group);
void register_surface_loft_command(CLI::App& group);
void register_surface_ruled_command(CLI::App& group);

/// Reads a surface document from a path ("-" for stdin).
[[nodiscard]] surface_document load_surface_document(const std::string& path);

/// The parameter pairs of "u,v;u,v;..." (or @FILE: a JSON array of [u, v] pairs or CSV rows
/// "u,v"); names the option and the bad item.
[[nodiscard]] std::vector<std::array<double, 2>> parse_parameter_pairs(const std::string& text,
                                                                       const std::string& option);

/// The options of a command that computes something at (u, v) pairs.
struct pairs_command_options {
  std::string document;
  std::string at;
  boundary policy = boundary::error;
  output_format format = output_format::text;
  std::string output;
};

/// Adds the subcommand `name` with the surface document, --at, --boundary, --format, -o.
CLI::App* add_pairs_command(CLI::App& group, const std::string& name,
                            const std::string& description, pairs_command_options& o);

/// What a pairs command reads first: the --at pairs (checked before the document is read)
/// and the surface document.
struct pairs_input {
  std::vector<std::array<double, 2>> uv;
  surface_document doc;
};
[[nodiscard]] pairs_input read_pairs_input(const pairs_command_options& o);

/// The result of a pairs command: json {json_key: [[...], ...]}, or the pairs_table rows.
[[nodiscard]] std::string pairs_output(const std::vector<std::array<double, 2>>& uv,
                                       const std::vector<std::vector<double>>& rows,
                                       output_format f, const std::string& json_key,
                                       const std::string& csv_header);

/// Text or csv rows "u v x1 x2 ..." (csv: comma-separated under `csv_header`).
[[nodiscard]] std::string pairs_table(const std::vector<std::array<double, 2>>& uv,
                                      const std::vector<std::vector<double>>& rows, output_format f,
                                      const std::string& csv_header);

/// The options surface interpolate and surface fit share: the grid document, --degree P,Q,
/// --function and --parameterization.
struct grid_command_options {
  std::string grid = "-";
  std::string degree = "3,3";
  bool function = false;
  std::string parameterization;
  std::string output;
};

/// Adds the grid argument, --degree, --function, --parameterization (`parameterization_help`
/// its text), --format json and -o.
void add_grid_options(CLI::App* sub, grid_command_options& o,
                      const std::string& parameterization_help);

/// The parameterization of a grid of points (--parameterization; default chord), its name
/// recorded in meta["parameterization"]; with --function, a usage error if one was given.
[[nodiscard]] parameterization grid_parameterization(const grid_command_options& o, json_t& meta);

/// Adds the required `--direction u|v` of the operations that act along one direction.
void add_direction_option(CLI::App* sub, char& direction);

/// f(form, u, v) for every pair, the form visited out of the variant; a library error at
/// pair i becomes a data_error "--at item i: ...".
template <class F>
void for_each_pair(const surface& s, const std::vector<std::array<double, 2>>& uv, F&& f) {
  for (std::size_t i = 0; i < uv.size(); ++i) {
    try {
      std::visit([&](const auto& form) { f(form, uv[i][0], uv[i][1]); }, s);
    } catch (const out_of_domain& e) {
      throw data_error(std::string("--at item ") + std::to_string(i) + ": " + e.what());
    } catch (const numerical_error& e) {
      throw data_error(std::string("--at item ") + std::to_string(i) + ": " + e.what());
    }
  }
}

/// "x,y,z" as three numbers (empty: `def`).
/// @throws usage_error  not three numbers (names the option).
[[nodiscard]] std::array<double, 3> parse_vec3(const std::string& text, const std::string& option,
                                               std::array<double, 3> def = {0, 0, 0});

/// A point and a direction "px,py,pz;dx,dy,dz" (an axis, a line; a plane's point and normal).
/// @throws usage_error  not two groups of three numbers (names the option).
[[nodiscard]] std::array<std::array<double, 3>, 2> parse_point_direction(const std::string& text,
                                                                         const std::string& option);

/// A curve document read as a NURBS curve (polynomial forms with unit weights), for the
/// constructions from curves.
[[nodiscard]] nurbs<double> load_nurbs_curve(const std::string& path);

/// A surface document's text: the surface with "meta" {"construction": what} (stdout or -o).
void write_surface_output(const std::string& output, const surface& s, const std::string& what);

/// The domain of a surface along u and v.
[[nodiscard]] std::array<interval<double>, 2> surface_domain(const surface& s);

}  // namespace splinekit::cli
