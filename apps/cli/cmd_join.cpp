// SPDX-License-Identifier: MIT
// splinekit join: two curves joined end to start with C0, G1, C1 or C2 continuity, as one
// document whose "meta" says what the join moved.

#include <memory>
#include <optional>

#include "cad_common.hpp"
#include "commands.hpp"

namespace splinekit::cli {

namespace {

struct join_options {
  std::string first, second, output, continuity = "c0";
  std::optional<double> tolerance;
};

void run(const join_options& o) {
  const document a = load_document(o.first), b = load_document(o.second);
  const auto c = parse_continuity(o.continuity);
  const double tol = o.tolerance ? *o.tolerance : default_gap_tolerance(a.shape, b.shape);
  if (!(tol >= 0)) throw usage_error(fmt::format("--tolerance {} must be >= 0", tol));
  json_t meta;
  meta["join"]["continuity"] = o.continuity;
  const auto report = [&](const auto& r) {
    meta["join"]["gap"] = json_number(r.gap);
    meta["join"]["moved"] = json_number(r.moved);
    meta["join"]["scale"] = json_number(r.scale);
    return document_json(r.curve, meta);
  };
  const bool rational = std::holds_alternative<nurbs<double>>(a.shape) ||
                        std::holds_alternative<nurbs<double>>(b.shape);
  const json_t out = rational ? report(join(as_nurbs(a.shape), as_nurbs(b.shape), c, tol))
                              : report(join(polynomial_bspline(a.shape, "join"),
                                            polynomial_bspline(b.shape, "join"), c, tol));
  write_output(o.output, dump_json(out));
}

}  // namespace

void register_join_command(CLI::App& app) {
  auto o = std::make_shared<join_options>();
  auto* sub = app.add_subcommand("join", "join curve B to the end of curve A (one document)");
  sub->add_option("a", o->first, "first curve (JSON document)")->required()->type_name("A.json");
  sub->add_option("b", o->second, "second curve, starting where A ends")
      ->required()
      ->type_name("B.json");
  add_continuity_option(sub, o->continuity, {"c0", "g1", "c1", "c2"},
                        "continuity at the joint: c0 (default), g1, c1, c2");
  add_number_option(sub, "--tolerance", o->tolerance,
                    "largest coordinate gap between A's end and B's start (default 1e-9 times "
                    "the largest coordinate)")
      ->type_name("T");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
