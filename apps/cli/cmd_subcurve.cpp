// SPDX-License-Identifier: MIT
// splinekit subcurve: the part of a curve on [--from, --to], as a new document.

#include <memory>

#include "cad_common.hpp"
#include "commands.hpp"

namespace splinekit::cli {

namespace {

struct subcurve_options {
  std::string spline, output;
  double from = 0, to = 0;
};

void run(const subcurve_options& o) {
  const document doc = load_document(o.spline);
  const curve result =
      std::visit([&](const auto& s) -> curve { return subcurve(s, o.from, o.to); }, doc.shape);
  write_output(o.output, dump_json(document_json(result)));
}

}  // namespace

void register_subcurve_command(CLI::App& app) {
  auto o = std::make_shared<subcurve_options>();
  auto* sub = app.add_subcommand(
      "subcurve", "the part of a curve between two parameters (a Bézier curve: reparameterized)");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  add_number_option(sub, "--from", o->from, "start parameter")->required()->type_name("A");
  add_number_option(sub, "--to", o->to, "end parameter (> A)")->required()->type_name("B");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
