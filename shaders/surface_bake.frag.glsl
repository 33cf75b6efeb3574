#version 460
#extension GL_GOOGLE_include_directive : require

// Surface bake, fragment stage: the interpolated quaternion only needs a normalize, since the
// mesh went through the hemisphere preprocessing.

#include "shared/surface_bake.h"
#include "shared/varyings.h"

VERSOR_BAKE_VARYINGS(VERSOR_VARYING_IN)

layout(location = VERSOR_BAKE_POSITION) out vec4 out_position;
layout(location = VERSOR_BAKE_ORIENTATION) out vec4 out_orientation;
layout(location = VERSOR_BAKE_AREA) out float out_area;

void main() {
  out_position = vec4(in_world, in_handedness >= 0.0 ? 1.0 : -1.0);
  out_orientation = normalize(in_world_to_tangent);
  // The world position is linear over a triangle in UV space, so its change to the next texel
  // across and down spans the world parallelogram this texel covers: a texel's share of the
  // surface, what sampling by area weights it by (texels of one UV size cover different areas on
  // different triangles).
  out_area = length(cross(dFdx(in_world), dFdy(in_world)));
}
