// A camera as a spatial (camera to world) plus the perspective parameters; no view or projection
// matrices anywhere.
#pragma once

#include "versor/math/perspective.h"
#include "versor/math/spatial.h"

namespace versor {

struct Camera {
  Spatial camera_to_world;  // the camera looks down its -z axis with +y up; scale 1
  float fov_y = 0.8f;       // radians
  float near_plane = 0.05f;

  Perspective perspective(float aspect) const { return Perspective{fov_y, aspect, near_plane}; }
};

// The camera-to-world spatial of a camera at `eye` looking at `target`, with `up` projected to be
// the screen's up direction. Throws versor::Error when eye == target or up is parallel to the
// view direction.
Spatial look_at(const vec3& eye, const vec3& target, const vec3& up = vec3(0, 1, 0));

}  // namespace versor
