// A baked surface as the CPU twins of the surface emitters read it (particle_simulation.h,
// fur_simulation.h): per texel, row by row, the position with the handedness in w and the
// world-to-tangent quaternion (x, y, z, w), as SurfaceBaker bakes them, and the bake's area
// distribution. The view owns nothing.
#pragma once

#include <cstdint>
#include <span>

#include "versor/geometry/area_distribution.h"
#include "versor/math/quaternion.h"
#include "versor/math/tangent_frame.h"

namespace versor {

struct BakedSurfaceView {
  std::span<const vec4> position;
  std::span<const vec4> orientation;
  uint32_t width = 0;
  const AreaDistribution* distribution = nullptr;

  // Texel `texel`'s tangent frame (its quaternion and handedness).
  TangentFrame frame(uint32_t texel) const {
    return {from_vec4(orientation[texel]), position[texel].w >= 0.0f ? 1.0f : -1.0f};
  }
};

}  // namespace versor
