// SPDX-License-Identifier: MIT
#pragma once
// The exchange formats of `splinekit export` and `splinekit import`: one row per format
// (name, file extensions, writer, reader), so that a format is one line of the table in
// formats.cpp. Writers turn curves into the file's text; readers turn a file's text into
// curves. An empty writer or reader means the format cannot go that way.

#include <functional>
#include <string>
#include <vector>

#include "io/document.hpp"

namespace splinekit::cli {

struct exchange_format {
  std::string name;                     ///< what --to / --from take
  std::vector<std::string> extensions;  ///< lower case, with the dot: ".stp"
  /// The file's text for `curves` (`path` is the output path, for formats that record it).
  std::function<std::string(const std::vector<curve>& curves, const std::string& path)> write;
  /// The curves in the text of file `path`.
  std::function<std::vector<curve>(const std::string& text, const std::string& path)> read;
};

/// Every format, in the order `--to` and `--from` list them.
[[nodiscard]] const std::vector<exchange_format>& exchange_formats();

/// The format named `name`. @throws usage_error  naming the known formats.
[[nodiscard]] const exchange_format& exchange_format_named(const std::string& name);

/// The format of `path` by its extension (case-insensitive).
/// @throws usage_error  when no format has that extension (`option` names --to or --from).
[[nodiscard]] const exchange_format& exchange_format_of(const std::string& path,
                                                        const std::string& option);

}  // namespace splinekit::cli
