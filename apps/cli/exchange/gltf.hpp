// SPDX-License-Identifier: MIT
#pragma once
// glTF 2.0 files (.gltf with the buffer embedded as a base64 data URI, and binary .glb) that
// hold animation channels: one node per channel target, one animation, one sampler per
// channel (splinekit/gltf.hpp converts between samplers and splinekit forms). docs/gltf.md.

#include <splinekit/gltf.hpp>
#include <string>
#include <variant>
#include <vector>

#include "../io/document.hpp"
#include "../io/input.hpp"

namespace splinekit::cli {

/// One animated property of one node: translation or scale (a curve of dim 3), rotation (a
/// rotation spline). Reading fills `sampler` with what the file held.
struct animation_channel {
  std::string node;            ///< the node's name (written as nodes[i].name)
  std::size_t node_index = 0;  ///< its index in the file (set by read_gltf)
  gltf_path path = gltf_path::translation;
  std::variant<curve, rotation_spline<double>> value =
      curve{ppoly<double>({0, 1}, {0, 0, 0}, 1, 3)};
  double tolerance = 1e-6;  ///< writing a form that no sampler holds exactly (sampled)
  gltf_sampler sampler;     ///< read: the sampler as stored; written: what was written
  double max_error = 0;     ///< written: the sampled error (0 when exact)
};

/// Writes the channels to `path`: binary glTF when it ends in ".glb", else JSON .gltf with an
/// embedded buffer. Atomic (no partial file).
/// @throws data_error  a channel whose curve is not 3-D, a weights channel (needs a mesh
///         with morph targets), or the library's invalid_input (times < 0, ...)
void write_gltf(const std::vector<animation_channel>& channels, const std::string& path);

/// The bytes write_gltf would write (binary when `glb`).
[[nodiscard]] std::string gltf_bytes(std::vector<animation_channel>& channels, bool glb);

/// Reads every animation channel of a .gltf (embedded data URIs) or .glb file; translation
/// and scale become ppoly curves (CUBICSPLINE: the Hermite data's ppoly), rotations rotation
/// splines, weights curves of one column per morph target.
/// @throws data_error  naming the file and the JSON member ("animations[0].samplers[1]:
///         ...") for malformed or unsupported content
[[nodiscard]] std::vector<animation_channel> read_gltf(const input& in);

}  // namespace splinekit::cli
