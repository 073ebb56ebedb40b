// SPDX-License-Identifier: MIT
#include "numbers.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <iterator>
#include <system_error>

#include "errors.hpp"
#include "input.hpp"

namespace splinekit::cli {

namespace {

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

bool parse_number(std::string_view text, double& out, std::string& why) {
  const std::string_view s = trim(text);
  if (s.empty()) {
    why = "is empty, expected a number";
    return false;
  }
  if (s.find('/') != std::string_view::npos) {
    rational r;
    if (!parse_number(s, r, why)) return false;
    out = static_cast<double>(r);
    if (!std::isfinite(out)) {
      why = "is out of the range of double";
      return false;
    }
    return true;
  }
  std::string_view body = s;
  if (body.front() == '+') body.remove_prefix(1);
  const auto res = std::from_chars(body.data(), body.data() + body.size(), out);
  if (res.ec == std::errc::result_out_of_range) {
    why = "is out of the range of double";
    return false;
  }
  if (res.ec != std::errc{} || res.ptr != body.data() + body.size() || body.empty()) {
    why = "is not a number";
    return false;
  }
  if (!std::isfinite(out)) {
    why = "is not finite";
    return false;
  }
  return true;
}

bool parse_number(std::string_view text, rational& out, std::string& why) {
  std::string_view s = trim(text);
  if (s.empty()) {
    why = "is empty, expected a number";
    return false;
  }
  if (s.front() == '+') s.remove_prefix(1);
  try {
    out = rational::parse(s);
  } catch (const std::exception&) {
    why = "is not an exact number (integer, decimal or fraction p/q)";
    return false;
  }
  return true;
}

std::vector<std::string_view> split(std::string_view text, char sep) {
  std::vector<std::string_view> parts;
  if (trim(text).empty()) return parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(sep, start);
    parts.push_back(trim(text.substr(start, end == std::string_view::npos ? end : end - start)));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return parts;
}

template <class Real>
std::vector<Real> parse_option_list(std::string_view text, std::string_view option) {
  std::vector<Real> out;
  const auto parts = split(text, ',');
  if (parts.empty()) throw usage_error(fmt::format("{}: the list is empty", option));
  for (std::size_t i = 0; i < parts.size(); ++i) {
    Real x{};
    std::string why;
    if (!parse_number(parts[i], x, why))
      throw usage_error(fmt::format("{}: item {} '{}' {}", option, i + 1, parts[i], why));
    out.push_back(std::move(x));
  }
  return out;
}
template std::vector<double> parse_option_list<double>(std::string_view, std::string_view);
template std::vector<rational> parse_option_list<rational>(std::string_view, std::string_view);

template <class Real>
Real parse_option_number(std::string_view text, std::string_view option) {
  Real x{};
  std::string why;
  if (!parse_number(text, x, why))
    throw usage_error(fmt::format("{}: '{}' {}", option, trim(text), why));
  return x;
}
template double parse_option_number<double>(std::string_view, std::string_view);
template rational parse_option_number<rational>(std::string_view, std::string_view);

std::vector<double> parse_parameter_list(std::string_view text, std::string_view option) {
  if (text.empty() || text.front() != '@') return parse_option_list<double>(text, option);
  const input in = read_input(std::string(text.substr(1)));
  std::vector<double> out;
  if (looks_like_json(in.text)) {
    json_t j;
    try {
      j = json_t::parse(in.text);
    } catch (const json_t::exception& e) {
      const std::string what = e.what();
      const auto p = what.find("] ");
      throw data_error(fmt::format("{}: invalid JSON: {}", in.name,
                                   p == std::string::npos ? what : what.substr(p + 2)));
    }
    if (!j.is_array()) throw data_error(in.name + ": expected a JSON array of numbers");
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (!j[i].is_number())
        throw data_error(
            fmt::format("{}: item [{}] is {}, expected a number", in.name, i, j[i].type_name()));
      const double x = j[i].get<double>();
      if (!std::isfinite(x))
        throw data_error(fmt::format("{}: item [{}] is not finite", in.name, i));
      out.push_back(x);
    }
  } else {
    std::size_t line = 1;
    std::size_t pos = 0;
    const std::string& t = in.text;
    while (pos < t.size()) {
      const char c = t[pos];
      if (c == '\n') ++line;
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ',' || c == ';') {
        ++pos;
        continue;
      }
      if (c == '#') {  // comment to the end of the line
        while (pos < t.size() && t[pos] != '\n') ++pos;
        continue;
      }
      std::size_t end = pos;
      while (end < t.size() && t[end] != ' ' && t[end] != '\t' && t[end] != '\r' &&
             t[end] != '\n' && t[end] != ',' && t[end] != ';')
        ++end;
      const std::string_view token(t.data() + pos, end - pos);
      double x = 0;
      std::string why;
      if (!parse_number(token, x, why))
        throw data_error(fmt::format("{}:{}: '{}' {}", in.name, line, token, why));
      out.push_back(x);
      pos = end;
    }
  }
  if (out.empty()) throw data_error(in.name + ": no parameters in the file");
  return out;
}

std::string format_number(double x) {
  std::string s;
  append_number(s, x);
  return s;
}

std::string format_number(const rational& x) { return x.to_string(); }

void append_number(std::string& out, double x) {
  if (x == 0) x = 0;  // print -0 as 0
  fmt::format_to(std::back_inserter(out), "{}", x);
}

void append_number(std::string& out, const rational& x) { out += x.to_string(); }

json_t json_number(double x) {
  if (x == 0) return 0;
  constexpr double limit = 9007199254740992.0;  // 2^53: every integer below is exact
  if (std::fabs(x) < limit && std::floor(x) == x) return static_cast<long long>(x);
  return x;
}

json_t json_number(const rational& x) { return x.to_string(); }

}  // namespace splinekit::cli
