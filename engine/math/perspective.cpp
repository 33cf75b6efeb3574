#include "versor/math/perspective.h"

#include <cassert>
#include <cmath>

namespace versor {

vec4 Perspective::shader_parameters() const {
  assert(fov_y > 0.0f && fov_y < glm::pi<float>() && aspect > 0.0f && near_plane > 0.0f);
  const float focal = 1.0f / std::tan(0.5f * fov_y);
  return vec4(focal / aspect, focal, near_plane, 0.0f);
}

vec4 Perspective::project(const vec3& v) const {
  const vec4 p = shader_parameters();
  return vec4(v.x * p.x, -v.y * p.y, p.z, -v.z);
}

}  // namespace versor
