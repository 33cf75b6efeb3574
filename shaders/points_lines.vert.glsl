#version 460
#extension GL_GOOGLE_include_directive : require

// Points and lines: placed by their node's spatial and projected like every mesh vertex (no
// matrix); no tangent frame, so no lighting.

#include "quat.glsl"
#include "shared/material.h"
#include "shared/points_lines.h"
#include "shared/varyings.h"
#include "shared/view.h"

layout(std430, set = 0, binding = VERSOR_POINTS_BINDING_VIEW) readonly buffer ViewBlock { GpuView view; };
layout(std430, set = 0, binding = VERSOR_POINTS_BINDING_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, set = 0, binding = VERSOR_POINTS_BINDING_POSITIONS) readonly buffer Positions { vec4 positions[]; };
layout(std430, set = 0, binding = VERSOR_POINTS_BINDING_COLORS) readonly buffer Colors { vec4 colors[]; };
layout(std430, set = 0, binding = VERSOR_POINTS_BINDING_NODES) readonly buffer Nodes { GpuSpatial nodes[]; };
layout(push_constant) uniform Constants { GpuPointsConstants draw; };

VERSOR_POINTS_VARYINGS(VERSOR_VARYING_OUT)

void main() {
  GpuSpatial node = nodes[draw.node_index + gl_InstanceIndex];
  vec3 world = trans_for(positions[gl_VertexIndex].xyz, node);
  gl_Position = project_view(trans_inv(world, view.camera.camera_to_world), view.camera.projection);
  gl_PointSize = draw.point_size;
  out_color = materials[draw.material_index].base_color * colors[gl_VertexIndex];
}
