// Projection without a matrix (Table 2.1: "manual only"). The CPU twin of project_view() in
// shaders/quat.glsl: camera looks down -z with +y up, Vulkan clip space (y down, depth in
// [0, 1]), reverse-Z. Perspective: an infinite far plane (depth = near / -z). Orthographic: depth
// linear from 1 at the near plane to 0 at the far one.
#pragma once

#include "versor/math/quaternion.h"

namespace versor {

struct Perspective {
  float fov_y = 0.8f;        // vertical field of view, radians, in (0, pi)
  float aspect = 1.0f;       // width / height, > 0
  float near_plane = 0.05f;  // > 0

  // The four numbers project_view() takes (GpuCamera.projection), w = 0.
  vec4 shader_parameters() const;
  // Clip-space position of a camera-space point.
  vec4 project(const vec3& camera_space) const;
};

struct Orthographic {
  float half_height = 1.0f;  // glTF's ymag: half the view's height in camera units, > 0
  float aspect = 1.0f;       // width / height, > 0
  float near_plane = 0.0f;   // >= 0
  float far_plane = 100.0f;  // > near_plane

  // The four numbers project_view() takes, w > 0.
  vec4 shader_parameters() const;
  vec4 project(const vec3& camera_space) const;
};

// project_view(): the clip-space position of a camera-space point for either form's parameters.
vec4 project_view(const vec4& parameters, const vec3& camera_space);

}  // namespace versor
