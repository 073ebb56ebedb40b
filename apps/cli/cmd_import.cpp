// SPDX-License-Identifier: MIT
// splinekit import: the curves of a STEP, IGES, DXF, SVG or glTF file as spline documents —
// one document for a file of one curve (or the one --index picks), else a JSON array of
// documents in the file's order.

#include <fmt/format.h>

#include <memory>
#include <optional>

#include "commands.hpp"
#include "common.hpp"
#include "exchange/formats.hpp"

namespace splinekit::cli {

namespace {

struct import_options {
  std::string file;
  std::string from;
  std::optional<long long> index;
  std::string output;
};

json_t imported_json(const curve& c, const std::string& format, std::size_t index) {
  json_t meta;
  meta["imported"] = {{"format", format}, {"index", index}};
  return document_json(c, meta);
}

void run(const import_options& o) {
  if (o.file == "-" && o.from.empty()) throw usage_error("import from stdin needs --from");
  const exchange_format& f =
      o.from.empty() ? exchange_format_of(o.file, "--from") : exchange_format_named(o.from);
  const input in = read_input(o.file);
  std::vector<curve> curves;
  try {
    curves = f.read(in.text, in.name);
  } catch (const invalid_input& e) {
    throw data_error(fmt::format("{}: {}", in.name, e.what()));
  }
  std::string out;
  if (o.index) {
    if (*o.index < 0 || static_cast<std::size_t>(*o.index) >= curves.size())
      throw data_error(fmt::format(
          "{}: --index {} is out of range: the file has {} curve{} "
          "(0..{})",
          in.name, *o.index, curves.size(), curves.size() == 1 ? "" : "s", curves.size() - 1));
    const auto k = static_cast<std::size_t>(*o.index);
    out = dump_json(imported_json(curves[k], f.name, k));
  } else if (curves.size() == 1) {
    out = dump_json(imported_json(curves[0], f.name, 0));
  } else {
    json_t all = json_t::array();
    for (std::size_t k = 0; k < curves.size(); ++k)
      all.push_back(imported_json(curves[k], f.name, k));
    out = dump_json(all);
  }
  write_output(o.output, out);
}

}  // namespace

void register_import_command(CLI::App& app) {
  auto o = std::make_shared<import_options>();
  auto* sub = app.add_subcommand(
      "import",
      "read the curves of a STEP, IGES, DXF, SVG or glTF file as spline documents "
      "(docs/exchange.md)");
  sub->add_option("file", o->file, "exchange file (- for stdin, with --from)")
      ->required()
      ->type_name("FILE");
  sub->add_option("--from", o->from, "step|iges|dxf|svg|gltf (default: from the extension)")
      ->check(CLI::IsMember({"step", "iges", "dxf", "svg", "gltf"}));
  sub->add_option("--index", o->index,
                  "the curve to import (0-based; default: the only one, or all as a JSON array)");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
