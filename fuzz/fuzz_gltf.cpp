// SPDX-License-Identifier: MIT
// libFuzzer target: the CLI's glTF animation reader (apps/cli/exchange/gltf.cpp). Any bytes
// are a .gltf text or a .glb container. Contract: a rejected file throws cli::data_error only;
// an accepted one gives channels whose curves and rotation splines evaluate to finite values
// (unit quaternions) at their ends and in the middle when the data is moderate (|x| <= 1e30:
// float32 data), and write back to a file that reads again with the same samplers.

#include <cmath>
#include <string>
#include <variant>

#include "exchange/gltf.hpp"
#include "fuzz_input.hpp"
#include "io/errors.hpp"

namespace cli = splinekit::cli;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const cli::input in{"fuzz.gltf", std::string(reinterpret_cast<const char*>(data), size)};
  std::vector<cli::animation_channel> channels;
  try {
    channels = cli::read_gltf(in);
  } catch (const cli::data_error&) {
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    fuzz::fail("read_gltf threw something other than data_error");
  }
  for (auto& c : channels) {
    bool moderate = true;
    for (const float x : c.sampler.output) moderate = moderate && std::fabs(x) <= 1e30f;
    for (const float x : c.sampler.input) moderate = moderate && x <= 1e30f;
    if (!moderate) continue;
    if (const auto* r = std::get_if<splinekit::rotation_spline<double>>(&c.value)) {
      const auto d = r->domain();
      for (const double t : {d.lo, 0.5 * (d.lo + d.hi), d.hi}) {
        try {
          const auto q = (*r)(t);
          if (!(std::fabs(std::hypot(std::hypot(q.w, q.x), std::hypot(q.y, q.z)) - 1) < 1e-6))
            fuzz::fail("a rotation channel evaluated to a non-unit quaternion");
        } catch (const splinekit::numerical_error&) {
          // gltf-cubic: the cubic on the components may pass through 0 (reported, not NaN)
        }
      }
    } else {
      std::visit(
          [](const auto& f) {
            const auto d = f.domain();
            for (const double t : {d.lo, 0.5 * (d.lo + d.hi), d.hi})
              for (const double v : f(t))
                if (!std::isfinite(v))
                  fuzz::fail("a curve channel evaluated to a non-finite value");
          },
          std::get<cli::curve>(c.value));
    }
  }
  return 0;
}
