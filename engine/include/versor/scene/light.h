// Lights of the forward pass.
#pragma once

#include "versor/math/quaternion.h"

namespace versor {

struct DirectionalLight {
  vec3 direction_to_light = glm::normalize(vec3(0.5f, 1.0f, 0.3f));  // world space, unit
  vec3 color{1.0f};                                                  // linear RGB
};

}  // namespace versor
