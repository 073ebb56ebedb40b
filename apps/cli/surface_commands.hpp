// SPDX-License-Identifier: MIT
#pragma once
// The `splinekit surface ...` subcommands: one register_surface_xxx_command(surface) per
// subcommand, each in its own cmd_surface_xxx.cpp, called from cmd_surface.cpp; and what
// they share (reading a surface document, the "u,v;u,v" parameter lists).

#include <CLI/CLI.hpp>
#include <array>
#include <string>
#include <vector>

#include "io/surface_document.hpp"

namespace splinekit::cli {

void register_surface_eval_command(CLI::App& group);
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

/// The domain of a surface along u and v.
[[nodiscard]] std::array<interval<double>, 2> surface_domain(const surface& s);

}  // namespace splinekit::cli
