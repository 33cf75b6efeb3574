// GPU camera: where it is (a spatial, camera to world) and how it projects. There is no
// projection matrix: project_perspective() in quat.glsl uses these four numbers.
#ifndef VERSOR_SHARED_CAMERA_H
#define VERSOR_SHARED_CAMERA_H

#include "prelude.h"
#include "spatial.h"

VERSOR_SHARED_BEGIN

struct GpuCamera {
  GpuSpatial camera_to_world;  // the camera looks down its -z axis with +y up
  vec4 projection;  // x: 1 / (aspect * tan(fov_y / 2)), y: 1 / tan(fov_y / 2), z: near plane, w: 0
};

VERSOR_SHARED_END

#ifdef __cplusplus
VERSOR_CHECK_LAYOUT(versor::shader::GpuCamera, 48);
VERSOR_CHECK_OFFSET(versor::shader::GpuCamera, projection, 32);
#endif

#endif
