// SPDX-License-Identifier: MIT
#pragma once
// The checked reading of JSON documents that every document type shares (curves:
// document.cpp; surfaces: surface_document.cpp): fields, numbers (exact text such as "1/3"
// included), integers, point lists, the allowed keys, each failure naming the file and the
// field ("NAME: field 'knots[3]': expected a number, got string").

#include <fmt/format.h>

#include <cmath>
#include <initializer_list>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "errors.hpp"
#include "input.hpp"
#include "numbers.hpp"

namespace splinekit::cli {

/// Reads fields of a parsed document, failing with a data_error that names the input.
class reader {
 public:
  explicit reader(const input& in) : name_(in.name) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw data_error(fmt::format("{}: field '{}': {}", name_, field, what));
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw data_error(fmt::format("{}: {}", name_, what));
  }

  [[nodiscard]] const json_t& field(const json_t& obj, const char* key) const {
    if (!obj.contains(key)) fail(fmt::format("missing field '{}'", key));
    return obj[key];
  }

  [[nodiscard]] double number(const json_t& v, const std::string& field) const {
    if (v.is_number()) {
      const double x = v.get<double>();
      if (!std::isfinite(x)) fail(field, "the number is not finite");
      return x;
    }
    if (v.is_string()) {  // an exact number written as text, e.g. "1/3"
      double x = 0;
      std::string why;
      const auto s = v.get<std::string>();
      if (!parse_number(s, x, why)) fail(field, fmt::format("'{}' {}", s, why));
      return x;
    }
    fail(field, fmt::format("expected a number, got {}", v.type_name()));
  }

  [[nodiscard]] int integer(const json_t& v, const std::string& field) const {
    if (!v.is_number_integer())
      fail(field, fmt::format("expected an integer, got {}", describe(v)));
    const auto x = v.get<long long>();
    if (x < 0 || x > 1000) fail(field, fmt::format("{} is out of the range 0..1000", x));
    return static_cast<int>(x);
  }

  [[nodiscard]] std::vector<double> numbers(const json_t& v, const std::string& field) const {
    if (!v.is_array())
      fail(field, fmt::format("expected an array of numbers, got {}", v.type_name()));
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i)
      out.push_back(number(v[i], fmt::format("{}[{}]", field, i)));
    return out;
  }

  /// Points: [[x, y], ...] or, for 1-D, [x, ...]. Sets dim (or checks it when non-zero).
  [[nodiscard]] std::vector<double> points(const json_t& v, const std::string& field,
                                           std::size_t& dim) const {
    if (!v.is_array())
      fail(field, fmt::format("expected an array of points, got {}", v.type_name()));
    if (v.empty()) fail(field, "the list of points is empty");
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string item = fmt::format("{}[{}]", field, i);
      std::size_t d = 1;
      if (v[i].is_array()) {
        d = v[i].size();
        if (d == 0) fail(item, "a point needs at least one coordinate");
        for (std::size_t c = 0; c < d; ++c)
          out.push_back(number(v[i][c], fmt::format("{}[{}]", item, c)));
      } else {
        out.push_back(number(v[i], item));
      }
      if (dim == 0) dim = d;
      if (d != dim)
        fail(item, fmt::format("has {} coordinates, but the first point has {}", d, dim));
    }
    return out;
  }

  /// The "type" of a document object after checking that it is an object and that its
  /// optional "version" is `version` (`what` names the document kind in the message).
  [[nodiscard]] std::string document_type(const json_t& j, const char* what, int version) const;

  static std::string describe(const json_t& v) {
    if (v.is_number()) return fmt::format("the number {}", v.dump());
    return v.type_name();
  }

  void check_fields(const json_t& obj, std::initializer_list<const char*> allowed,
                    const std::string& where) const {
    const std::set<std::string> ok(allowed.begin(), allowed.end());
    for (const auto& [key, value] : obj.items()) {
      (void)value;
      if (!ok.count(key)) {
        std::string list;
        for (const auto* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(fmt::format("unknown field '{}'{} (allowed: {})", key, where, list));
      }
    }
  }

 private:
  std::string name_;
};

/// The parsed JSON of an input, or a data_error "NAME: invalid JSON: ...".
[[nodiscard]] json_t parse_json(const reader& r, const input& in);

/// Points as JSON: [[x, y], ...], or [x, ...] for dim 1.
[[nodiscard]] json_t points_json(std::span<const double> flat, std::size_t dim);

}  // namespace splinekit::cli
