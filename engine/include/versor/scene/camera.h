// A camera as a spatial (camera to world) plus the perspective parameters; no view or projection
// matrices anywhere.
#pragma once

#include "versor/math/perspective.h"
#include "versor/math/spatial.h"

namespace versor {

struct Camera {
  Spatial camera_to_world;  // the camera looks down its -z axis with +y up; scale 1
  float fov_y = 0.8f;       // radians (perspective)
  float near_plane = 0.05f;
  // An orthographic camera (glTF's "orthographic" type): half the view's height (ymag; the width
  // follows from the image's aspect) and a far plane.
  bool orthographic = false;
  float half_height = 1.0f;
  float far_plane = 100.0f;

  Perspective perspective(float aspect) const { return Perspective{fov_y, aspect, near_plane}; }
  // The projection's four numbers (GpuCamera.projection) in the camera's form.
  vec4 projection_parameters(float aspect) const {
    return orthographic
               ? Orthographic{half_height, aspect, near_plane, far_plane}.shader_parameters()
               : perspective(aspect).shader_parameters();
  }
};

// The camera-to-world spatial of a camera at `eye` looking at `target`, with `up` projected to be
// the screen's up direction. Throws versor::Error when eye == target or up is parallel to the
// view direction.
Spatial look_at(const vec3& eye, const vec3& target, const vec3& up = vec3(0, 1, 0));

}  // namespace versor
