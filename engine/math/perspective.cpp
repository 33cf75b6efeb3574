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
  return project_view(shader_parameters(), v);
}

vec4 Orthographic::shader_parameters() const {
  assert(half_height > 0.0f && aspect > 0.0f && near_plane >= 0.0f && far_plane > near_plane);
  const float depth_scale = 1.0f / (far_plane - near_plane);
  return vec4(1.0f / (aspect * half_height), 1.0f / half_height, depth_scale,
              far_plane * depth_scale);
}

vec4 Orthographic::project(const vec3& v) const {
  return project_view(shader_parameters(), v);
}

vec4 project_view(const vec4& p, const vec3& v) {
  if (p.w > 0.0f) return vec4(v.x * p.x, -v.y * p.y, v.z * p.z + p.w, 1.0f);
  return vec4(v.x * p.x, -v.y * p.y, p.z, -v.z);
}

}  // namespace versor
