// SPDX-License-Identifier: MIT
#pragma once
// One register_xxx_command(app) per subcommand, each in its own cmd_xxx.cpp: it adds the
// subcommand, its options, and the callback that runs it.

#include <CLI/CLI.hpp>

namespace splinekit::cli {

void register_basis_command(CLI::App& app);
void register_segment_command(CLI::App& app);
void register_interpolate_command(CLI::App& app);
void register_fit_command(CLI::App& app);
void register_smooth_command(CLI::App& app);
void register_eval_command(CLI::App& app);
void register_sample_command(CLI::App& app);
void register_convert_command(CLI::App& app);
void register_length_command(CLI::App& app);
void register_closest_command(CLI::App& app);
void register_flatten_command(CLI::App& app);
void register_bounds_command(CLI::App& app);
void register_insert_knot_command(CLI::App& app);
void register_split_command(CLI::App& app);
void register_elevate_command(CLI::App& app);
void register_reduce_command(CLI::App& app);
void register_plot_command(CLI::App& app);
void register_gallery_command(CLI::App& app);
void register_integrate_command(CLI::App& app);
void register_antiderivative_command(CLI::App& app);
void register_solve_command(CLI::App& app);
void register_extrema_command(CLI::App& app);
void register_surface_command(CLI::App& app);
void register_rotation_command(CLI::App& app);
void register_gltf_command(CLI::App& app);
void register_export_command(CLI::App& app);  // exchange formats (docs/exchange.md)
void register_import_command(CLI::App& app);
// the CAD curve toolkit (cad_common.hpp)
void register_reverse_command(CLI::App& app);
void register_subcurve_command(CLI::App& app);
void register_join_command(CLI::App& app);
void register_transform_command(CLI::App& app);
void register_offset_command(CLI::App& app);
void register_extend_command(CLI::App& app);
void register_continuity_command(CLI::App& app);
void register_reduce_degree_command(CLI::App& app);
void register_arc_command(CLI::App& app);
void register_ellipse_command(CLI::App& app);

}  // namespace splinekit::cli

// apps/cli/cmd_bench.cpp (the runner of bench/workloads.hpp), in the global namespace.
void register_bench_command(CLI::App& app);
