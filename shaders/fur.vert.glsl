#version 460
#extension GL_GOOGLE_include_directive : require

// Fur, vertex stage: each strand a ribbon facing the camera (fur_ribbon.glsl), into the camera's
// view as every vertex of Versor goes: trans_inv by the camera's spatial, then the four
// projection numbers.

#include "bindings.glsl"
#include "lighting.glsl"
#include "quat.glsl"
#include "shared/fur.h"
#include "shared/varyings.h"

VERSOR_FUR_DRAW_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform DrawBlock { GpuFurDraw draw; };

vec3 toward_viewer(vec3 world) { return toward_eye(view, world); }

#include "fur_ribbon.glsl"

VERSOR_FUR_VARYINGS(VERSOR_VARYING_OUT)

void main() {
  RibbonVertex v = ribbon_vertex(gl_InstanceIndex, gl_VertexIndex);
  out_world = v.world;
  out_tangent = v.tangent;
  out_u = v.u;
  gl_Position = project_view(trans_inv(v.world, view.camera.camera_to_world), view.camera.projection);
}
