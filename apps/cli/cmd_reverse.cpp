// SPDX-License-Identifier: MIT
// splinekit reverse: the same curve traversed backwards on the same domain, as a new document.

#include <memory>

#include "cad_common.hpp"
#include "commands.hpp"

namespace splinekit::cli {

namespace {

struct reverse_options {
  std::string spline, output;
};

void run(const reverse_options& o) {
  const document doc = load_document(o.spline);
  const curve result = std::visit([](const auto& s) -> curve { return reverse(s); }, doc.shape);
  write_output(o.output, dump_json(document_json(result)));
}

}  // namespace

void register_reverse_command(CLI::App& app) {
  auto o = std::make_shared<reverse_options>();
  auto* sub = app.add_subcommand("reverse", "the same curve traversed backwards (any form)");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
