// GPU form of versor::Spatial and of a unit dual quaternion (chapter section 2.7.2: a spatial is
// passed as two vectors).
#ifndef VERSOR_SHARED_SPATIAL_H
#define VERSOR_SHARED_SPATIAL_H

#include "prelude.h"

VERSOR_SHARED_BEGIN

struct GpuSpatial {
  vec4 rotation;        // unit quaternion, (x, y, z, w) with w the scalar part
  vec4 position_scale;  // xyz position, w uniform scale
};
VERSOR_CHECK_LAYOUT(GpuSpatial, 32);
VERSOR_CHECK_OFFSET(GpuSpatial, position_scale, 16);

struct GpuDualQuat {
  vec4 real;  // rotation r
  vec4 dual;  // 0.5 * t * r
};
VERSOR_CHECK_LAYOUT(GpuDualQuat, 32);
VERSOR_CHECK_OFFSET(GpuDualQuat, dual, 16);

VERSOR_SHARED_END

#endif
