// SPDX-License-Identifier: MIT
#pragma once
// What `splinekit eval` prints for a rotation document (defined in cmd_rotation.cpp):
// unit quaternions (k = 0), the angular velocity (k = 1) or acceleration (k = 2), world frame.

#include <splinekit/rotation.hpp>
#include <string>
#include <vector>

#include "common.hpp"

namespace splinekit::cli {

/// text: a table "t w x y z" (or "t omega_x ..."); csv: one row per time; json: {"t": [...],
/// "quaternions" | "angular_velocity" | "angular_acceleration": [[...], ...]}.
/// @throws usage_error  k outside 0..2
[[nodiscard]] std::string rotation_eval_output(const rotation_spline<double>& r,
                                               const std::vector<double>& ts, int k, boundary b,
                                               output_format f);

}  // namespace splinekit::cli
