// Perspective projection without a matrix (Table 2.1: "manual only"). The CPU twin of
// project_perspective() in shaders/quat.glsl: camera looks down -z with +y up, Vulkan clip space
// (y down, depth in [0, 1]), reverse-Z with an infinite far plane (depth = near / -z).
#pragma once

#include "versor/math/quaternion.h"

namespace versor {

struct Perspective {
  float fov_y = 0.8f;        // vertical field of view, radians, in (0, pi)
  float aspect = 1.0f;       // width / height, > 0
  float near_plane = 0.05f;  // > 0

  // The four numbers project_perspective() takes (GpuCamera.projection).
  vec4 shader_parameters() const;
  // Clip-space position of a camera-space point.
  vec4 project(const vec3& camera_space) const;
};

}  // namespace versor
