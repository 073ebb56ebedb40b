// SPDX-License-Identifier: MIT
// The one reader of the reference data in tests/reference/data (written by the generate_*.py
// scripts there): every file is lines of a tag followed by numbers; blank lines and lines
// starting with '#' are comments. Numbers are read with strtod, so inf, -inf and nan are
// values like any other.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace splinekit_test {

struct reference_line {
  std::string tag;
  std::vector<double> values;
};

// The lines of `file` in order: a path relative to tests/reference/data, or an absolute one.
// Throws std::runtime_error naming the file when it cannot be read.
std::vector<reference_line> read_reference(const std::filesystem::path& file);

// Files whose lines are "name count v_1 ... v_count" (generate_cubic.py): name -> values.
// Throws std::runtime_error naming the file and the record when a count is wrong.
using records = std::map<std::string, std::vector<double>>;
records read_records(const std::filesystem::path& file);

// Files of cases: a line "case" starts one, the lines after it up to the next are its
// tag -> values (generate_grid.py, generate_periodic.py). Lines before the first case are an
// error (std::runtime_error naming the file and the tag).
using table = std::map<std::string, std::vector<double>>;
std::vector<table> read_cases(const std::filesystem::path& file);

// The largest |v_i| (0 for an empty v): the scale reference tolerances are relative to.
double max_abs(const std::vector<double>& v);

// The files of tests/reference/data whose names start with `prefix`, sorted, as full paths.
std::vector<std::string> files_with_prefix(const std::string& prefix);

}  // namespace splinekit_test
