// SPDX-License-Identifier: MIT
#pragma once
// Numbers in and out: strict parsing of one number (decimal, exponent or fraction "p/q") as a
// double or an exact rational, comma lists, and printing with round-trip precision
// (fmt's shortest form for doubles, "n/d" strings for exact numbers).

#include <nlohmann/json.hpp>
#include <splinekit/rational.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace splinekit::cli {

using json_t = nlohmann::ordered_json;

/// Parses all of `text` (surrounding blanks allowed) as a finite number. Accepts "-0.5",
/// "1e-3", "+2" and fractions "1/3"; rejects "", "1x", "nan", "inf", "1e999".
/// @returns false and a reason in `why` on failure.
[[nodiscard]] bool parse_number(std::string_view text, double& out, std::string& why);
/// The exact reading: "0.1" is 1/10, "1/3" is 1/3.
[[nodiscard]] bool parse_number(std::string_view text, rational& out, std::string& why);

/// Splits on `sep`, trimming blanks around each part; "" gives no parts.
[[nodiscard]] std::vector<std::string_view> split(std::string_view text, char sep);

/// A comma-separated list given to `option`, e.g. "--at=-0.5,0,0.5".
/// @throws usage_error  naming the option, the position and the bad text.
template <class Real>
[[nodiscard]] std::vector<Real> parse_option_list(std::string_view text, std::string_view option);

/// One number given to `option`. @throws usage_error.
template <class Real>
[[nodiscard]] Real parse_option_number(std::string_view text, std::string_view option);

/// A parameter list: "a,b,c" or "@FILE" (numbers separated by commas, blanks or new lines, or
/// a JSON array). @throws usage_error for a bad list, data_error for a bad file.
[[nodiscard]] std::vector<double> parse_parameter_list(std::string_view text,
                                                       std::string_view option);

/// Shortest round-trip text: 0.1 -> "0.1", 1.0 -> "1", -0.0 -> "0".
[[nodiscard]] std::string format_number(double x);
/// "n" or "n/d".
[[nodiscard]] std::string format_number(const rational& x);
/// format_number appended to `out` (no string per number: long outputs such as `sample`).
void append_number(std::string& out, double x);
void append_number(std::string& out, const rational& x);

/// A JSON number: integers (|x| < 2^53) as JSON integers, others as round-trip doubles.
[[nodiscard]] json_t json_number(double x);
/// An exact number as a JSON string "n/d".
[[nodiscard]] json_t json_number(const rational& x);

template <class Real>
[[nodiscard]] json_t json_numbers(const std::vector<Real>& v) {
  json_t a = json_t::array();
  for (const auto& x : v) a.push_back(json_number(x));
  return a;
}

}  // namespace splinekit::cli
