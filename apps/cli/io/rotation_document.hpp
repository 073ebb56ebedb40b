// SPDX-License-Identifier: MIT
#pragma once
// The rotation document (docs/format.md, "Rotation documents"): a rotation spline's keys
// (t, w, x, y, z), its method and, for Kochanek-Bartels, the per-key tension, continuity and
// bias; gltf-cubic documents carry the in- and out-tangents of each key.

#include <optional>
#include <splinekit/rotation.hpp>
#include <string>
#include <vector>

#include "input.hpp"
#include "numbers.hpp"

namespace splinekit::cli {

/// The document type string of rotation documents.
inline constexpr const char* rotation_document_type = "rotation_spline";

/// What a rotation document holds, as written (keys not normalized).
struct rotation_document {
  rotation_method method = rotation_method::slerp;
  std::vector<double> times, quaternions;  ///< 4 per key: w, x, y, z
  std::vector<double> tension, continuity, bias;
  std::vector<double> in_tangents, out_tangents;  ///< gltf-cubic only, 4 per key
  /// The spline (the library checks the keys; its invalid_input propagates).
  [[nodiscard]] rotation_spline<double> spline() const;
};

/// The rotation document of `r` (its input keys, negated where needed for one hemisphere).
[[nodiscard]] rotation_document rotation_document_of(const rotation_spline<double>& r);

/// The JSON of a rotation document ("version" first).
[[nodiscard]] json_t rotation_document_json(const rotation_document& d);

/// True when `in` is a JSON object whose "type" is "rotation_spline".
[[nodiscard]] bool is_rotation_document(const input& in);

/// Parses and validates a rotation document.
/// @throws data_error  "NAME: field 'keys[2]': ..." for a malformed field, "NAME: key 3: ..."
///         for a key the library rejects
[[nodiscard]] rotation_document read_rotation_document(const input& in);

}  // namespace splinekit::cli
