// GPU camera: where it is (a spatial, camera to world) and how it projects. There is no
// projection matrix: project_view() in quat.glsl uses these four numbers, in one of two forms.
#ifndef VERSOR_SHARED_CAMERA_H
#define VERSOR_SHARED_CAMERA_H

#include "prelude.h"
#include "spatial.h"

VERSOR_SHARED_BEGIN

struct GpuCamera {
  GpuSpatial camera_to_world;  // the camera looks down its -z axis with +y up
  // Perspective: x: 1 / (aspect * tan(fov_y / 2)), y: 1 / tan(fov_y / 2), z: near plane, w: 0.
  // Orthographic: x: 1 / (aspect * ymag), y: 1 / ymag, z: 1 / (far - near), w: far / (far - near)
  // (w > 0 tells the forms apart).
  vec4 projection;
};
VERSOR_CHECK_LAYOUT(GpuCamera, 48);
VERSOR_CHECK_OFFSET(GpuCamera, projection, 32);

VERSOR_SHARED_END

#endif
