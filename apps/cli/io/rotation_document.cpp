// SPDX-License-Identifier: MIT
// Reading and writing rotation documents (rotation_document.hpp).

#include "rotation_document.hpp"

#include <fmt/format.h>

#include <cmath>

#include "document.hpp"
#include "errors.hpp"

namespace splinekit::cli {

rotation_spline<double> rotation_document::spline() const {
  if (method == rotation_method::gltf_cubic)
    return rotation_spline<double>::gltf_cubic(times, in_tangents, quaternions, out_tangents);
  return rotation_spline<double>(times, quaternions, method, tension, continuity, bias);
}

rotation_document rotation_document_of(const rotation_spline<double>& r) {
  rotation_document d;
  d.method = r.method();
  d.times.assign(r.times().begin(), r.times().end());
  const auto flat = [](std::span<const quaternion<double>> qs) {
    std::vector<double> v;
    for (const auto& q : qs) v.insert(v.end(), {q.w, q.x, q.y, q.z});
    return v;
  };
  d.quaternions = flat(r.input_keys());
  d.in_tangents = flat(r.in_tangents());
  d.out_tangents = flat(r.out_tangents());
  d.tension.assign(r.tension().begin(), r.tension().end());
  d.continuity.assign(r.continuity().begin(), r.continuity().end());
  d.bias.assign(r.bias().begin(), r.bias().end());
  return d;
}

namespace {

json_t rows4(const std::vector<double>& v, const std::vector<double>* times) {
  json_t a = json_t::array();
  for (std::size_t i = 0; 4 * i + 3 < v.size(); ++i) {
    json_t row = json_t::array();
    if (times) row.push_back(json_number((*times)[i]));
    for (std::size_t c = 0; c < 4; ++c) row.push_back(json_number(v[4 * i + c]));
    a.push_back(std::move(row));
  }
  return a;
}

[[noreturn]] void fail(const input& in, const std::string& field, const std::string& what) {
  if (field.empty()) throw data_error(fmt::format("{}: {}", in.name, what));
  throw data_error(fmt::format("{}: field '{}': {}", in.name, field, what));
}

double number_at(const input& in, const json_t& v, const std::string& field) {
  if (!v.is_number()) fail(in, field, fmt::format("expected a number, got {}", v.type_name()));
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(in, field, "the number is not finite");
  return x;
}

// rows of `width` numbers (an array of arrays) appended flat to `out`
void read_rows(const input& in, const json_t& j, const std::string& field, std::size_t width,
               std::vector<double>& first, std::vector<double>& rest) {
  if (!j.is_array())
    fail(in, field, fmt::format("expected an array of rows, got {}", j.type_name()));
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string name = fmt::format("{}[{}]", field, i);
    if (!j[i].is_array() || j[i].size() != width)
      fail(in, name, fmt::format("expected {} numbers, got {}", width, j[i].dump()));
    for (std::size_t c = 0; c < width; ++c) {
      const double x = number_at(in, j[i][c], fmt::format("{}[{}]", name, c));
      (width == 5 && c == 0 ? first : rest).push_back(x);
    }
  }
}

std::vector<double> read_list(const input& in, const json_t& j, const char* field) {
  std::vector<double> out;
  if (!j.contains(field)) return out;
  const json_t& v = j[field];
  if (!v.is_array())
    fail(in, field, fmt::format("expected an array of numbers, got {}", v.type_name()));
  for (std::size_t i = 0; i < v.size(); ++i)
    out.push_back(number_at(in, v[i], fmt::format("{}[{}]", field, i)));
  return out;
}

}  // namespace

json_t rotation_document_json(const rotation_document& d) {
  json_t j;
  j["version"] = document_version;
  j["type"] = rotation_document_type;
  j["method"] = std::string(to_string(d.method));
  j["keys"] = rows4(d.quaternions, &d.times);
  if (d.method == rotation_method::kochanek_bartels) {
    j["tension"] = json_numbers(d.tension);
    j["continuity"] = json_numbers(d.continuity);
    j["bias"] = json_numbers(d.bias);
  }
  if (d.method == rotation_method::gltf_cubic) {
    j["in_tangents"] = rows4(d.in_tangents, nullptr);
    j["out_tangents"] = rows4(d.out_tangents, nullptr);
  }
  return j;
}

bool is_rotation_document(const input& in) {
  if (!looks_like_json(in.text)) return false;
  const json_t j = json_t::parse(in.text, nullptr, false);
  return j.is_object() && j.contains("type") && j["type"].is_string() &&
         j["type"].get<std::string>() == rotation_document_type;
}

rotation_document read_rotation_document(const input& in) {
  json_t j;
  try {
    j = json_t::parse(in.text);
  } catch (const json_t::exception& e) {
    fail(in, "", fmt::format("invalid JSON: {}", e.what()));
  }
  if (!j.is_object()) fail(in, "", "expected a rotation document (a JSON object)");
  for (const auto& [key, value] : j.items())
    if (key != "version" && key != "type" && key != "method" && key != "keys" && key != "tension" &&
        key != "continuity" && key != "bias" && key != "in_tangents" && key != "out_tangents" &&
        key != "meta")
      fail(in, "", fmt::format("unknown field '{}' in a rotation document", key));
  if (j.contains("version") &&
      (!j["version"].is_number_integer() || j["version"].get<long long>() != document_version))
    fail(in, "version",
         fmt::format("unsupported version {} (this tool reads version {})", j["version"].dump(),
                     document_version));
  if (!j.contains("type") || j["type"] != rotation_document_type)
    fail(in, "type", "expected \"rotation_spline\"");
  rotation_document d;
  if (!j.contains("method") || !j["method"].is_string())
    fail(in, "method",
         "expected a string (slerp, squad, catmull-rom, kochanek-bartels, step, "
         "gltf-cubic)");
  try {
    d.method = parse_rotation_method(j["method"].get<std::string>());
  } catch (const invalid_input& e) {
    fail(in, "method", e.what());
  }
  if (!j.contains("keys")) fail(in, "", "missing field 'keys'");
  read_rows(in, j["keys"], "keys", 5, d.times, d.quaternions);
  d.tension = read_list(in, j, "tension");
  d.continuity = read_list(in, j, "continuity");
  d.bias = read_list(in, j, "bias");
  std::vector<double> unused;
  if (j.contains("in_tangents"))
    read_rows(in, j["in_tangents"], "in_tangents", 4, unused, d.in_tangents);
  if (j.contains("out_tangents"))
    read_rows(in, j["out_tangents"], "out_tangents", 4, unused, d.out_tangents);
  try {
    (void)d.spline();
  } catch (const invalid_input& e) {
    fail(in, "", e.what());
  }
  return d;
}

}  // namespace splinekit::cli
