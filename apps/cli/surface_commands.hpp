// SPDX-License-Identifier: MIT
#pragma once
// The `splinekit surface ...` subcommands: one register_surface_xxx_command(surface) per
// subcommand, each in its own cmd_surface_xxx.cpp, called from cmd_surface.cpp; and what
// they share (reading a surface document, the "u,v;u,v" parameter lists).

#include <CLI/CLI.hpp>
#include <array>
#include <splinekit/error.hpp>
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

/// Text or csv rows "u v x1 x2 ..." (csv: comma-separated under `csv_header`).
[[nodiscard]] std::string pairs_table(const std::vector<std::array<double, 2>>& uv,
                                      const std::vector<std::vector<double>>& rows, output_format f,
                                      const std::string& csv_header);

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

/// The domain of a surface along u and v.
[[nodiscard]] std::array<interval<double>, 2> surface_domain(const surface& s);

}  // namespace splinekit::cli
