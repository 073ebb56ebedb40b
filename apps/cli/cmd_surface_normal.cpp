// SPDX-License-Identifier: MIT
// splinekit surface normal: unit normals of a 3-D surface document at (u, v) pairs (the limit
// normal at a pole or collapsed edge; docs/surfaces.md).

#include <memory>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

void run(const pairs_command_options& o) {
  const auto [uv, doc] = read_pairs_input(o);
  std::vector<std::vector<double>> normals;
  for_each_pair(doc.shape, uv, [&](const auto& s, double u, double v) {
    const auto n = s.normal(u, v, o.policy);
    normals.emplace_back(n.begin(), n.end());
  });
  write_output(o.output, pairs_output(uv, normals, o.format, "normals", "u,v,nx,ny,nz"));
}

}  // namespace

void register_surface_normal_command(CLI::App& group) {
  auto o = std::make_shared<pairs_command_options>();
  auto* sub =
      add_pairs_command(group, "normal", "unit normals of a 3-D surface at (u, v) pairs", *o);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
