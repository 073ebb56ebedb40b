// SPDX-License-Identifier: MIT
// splinekit surface eval: points (or partial derivatives) of a surface document at (u, v)
// pairs.

#include <fmt/format.h>

#include <memory>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_eval_options : pairs_command_options {
  std::string derivative = "0,0";
};

void run(const surface_eval_options& o) {
  const auto k = parse_option_list<double>(o.derivative, "--derivative");
  if (k.size() != 2 || k[0] < 0 || k[1] < 0 || k[0] != std::floor(k[0]) ||
      k[1] != std::floor(k[1]) || k[0] > 1000 || k[1] > 1000)
    throw usage_error(
        fmt::format("--derivative '{}': expected I,J (two orders >= 0)", o.derivative));
  const auto [uv, doc] = read_pairs_input(o);
  const std::size_t d = surface_dim(doc.shape);
  std::vector<std::vector<double>> pts;
  for_each_pair(doc.shape, uv, [&](const auto& s, double u, double v) {
    std::vector<double> p(d);
    s.eval(u, v, p, static_cast<int>(k[0]), static_cast<int>(k[1]), o.policy);
    pts.push_back(std::move(p));
  });
  std::string header = "u,v";
  for (std::size_t c = 0; c < d; ++c) header += fmt::format(",{}", "xyzw"[c < 4 ? c : 3]);
  write_output(o.output, pairs_output(uv, pts, o.format, "points", header));
}

}  // namespace

void register_surface_eval_command(CLI::App& group) {
  auto o = std::make_shared<surface_eval_options>();
  auto* sub = add_pairs_command(group, "eval", "evaluate a surface document at (u, v) pairs", *o);
  sub->add_option("--derivative,-k", o->derivative, "the partial derivative d^(I+J)/du^I dv^J")
      ->type_name("I,J");
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
