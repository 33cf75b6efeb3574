#version 460
#extension GL_GOOGLE_include_directive : require

// Points and lines: placed by their node's spatial and projected like every mesh vertex (no
// matrix); no tangent frame, so no lighting.

#include "bindings.glsl"
#include "quat.glsl"
#include "shared/material.h"
#include "shared/points_lines.h"
#include "shared/varyings.h"
#include "shared/view.h"

VERSOR_POINTS_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform Constants { GpuPointsConstants draw; };

VERSOR_POINTS_VARYINGS(VERSOR_VARYING_OUT)

void main() {
  GpuSpatial node = nodes[draw.node_index + gl_InstanceIndex];
  vec3 world = trans_for(positions[gl_VertexIndex].xyz, node);
  gl_Position = project_view(trans_inv(world, view.camera.camera_to_world), view.camera.projection);
  gl_PointSize = draw.point_size;
  out_color = materials[draw.material_index].base_color * colors[gl_VertexIndex];
}
