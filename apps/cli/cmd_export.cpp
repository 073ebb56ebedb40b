// SPDX-License-Identifier: MIT
// splinekit export: spline documents to a CAD or web exchange file (STEP, IGES, DXF, SVG,
// glTF): one curve per document, all in one file, written only once the whole file is built.

#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "common.hpp"
#include "exchange/formats.hpp"

namespace splinekit::cli {

namespace {

struct export_options {
  std::vector<std::string> documents;
  std::string to;
  std::string output;
};

void run(const export_options& o) {
  const exchange_format& f =
      !o.to.empty() ? exchange_format_named(o.to)
      : (!o.output.empty() && o.output != "-")
          ? exchange_format_of(o.output, "--to")
          : throw usage_error(
                "export: give --to step|iges|dxf|gltf|svg (or an -o FILE with "
                "one of their extensions)");
  std::vector<curve> curves;
  for (const auto& d : o.documents) curves.push_back(load_document(d).shape);
  try {
    write_output(o.output, f.write(curves, o.output));
  } catch (const invalid_input& e) {
    throw data_error(fmt::format("export --to {}: {}", f.name, e.what()));
  }
}

}  // namespace

void register_export_command(CLI::App& app) {
  auto o = std::make_shared<export_options>();
  auto* sub = app.add_subcommand(
      "export", "write spline documents as a STEP, IGES, DXF, SVG or glTF file (docs/exchange.md)");
  sub->add_option("spline", o->documents, "spline documents (JSON; - for stdin), one curve each")
      ->required()
      ->type_name("SPLINE.json...");
  sub->add_option("--to", o->to, "step|iges|dxf|gltf|svg (default: from the -o extension)")
      ->check(CLI::IsMember({"step", "iges", "dxf", "gltf", "svg"}));
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
