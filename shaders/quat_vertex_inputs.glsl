// The vertex inputs of the quaternion path's draws (shared/forward.h bindings): vertices pulled
// from storage buffers by gl_VertexIndex and node spatials, with every draw's inputs
// (draw_inputs.glsl). Included by forward.vert.glsl and surface_frame.vert.glsl.
#ifndef VERSOR_QUAT_VERTEX_INPUTS_GLSL
#define VERSOR_QUAT_VERTEX_INPUTS_GLSL

#include "draw_inputs.glsl"
#include "shared/forward.h"

layout(std430, set = 0, binding = VERSOR_FORWARD_BINDING_POSITIONS) readonly buffer Positions {
  vec4 positions[];  // xyz position, w handedness
};
layout(std430, set = 0, binding = VERSOR_FORWARD_BINDING_FRAMES) readonly buffer Frames {
  vec4 frames[];  // tangent-frame quaternion
};
layout(std430, set = 0, binding = VERSOR_FORWARD_BINDING_UVS) readonly buffer Uvs { vec2 uvs[]; };
layout(std430, set = 0, binding = VERSOR_FORWARD_BINDING_UVS1) readonly buffer Uvs1 { vec2 uvs1[]; };
layout(std430, set = 0, binding = VERSOR_FORWARD_BINDING_UVS2) readonly buffer Uvs2 { vec2 uvs2[]; };
layout(std430, set = 0, binding = VERSOR_FORWARD_BINDING_UVS3) readonly buffer Uvs3 { vec2 uvs3[]; };
layout(std430, set = 0, binding = VERSOR_FORWARD_BINDING_COLORS) readonly buffer Colors {
  vec4 colors[];  // COLOR_0, linear
};
layout(std430, set = 0, binding = VERSOR_FORWARD_BINDING_NODES) readonly buffer Nodes {
  GpuSpatial nodes[];
};

#endif
