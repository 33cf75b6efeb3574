// The vertex inputs of the quaternion path's draws (shared/forward.h bindings): vertices pulled
// by gl_VertexIndex (quat_vertex_streams.glsl) and node spatials, with every draw's inputs
// (draw_inputs.glsl). Included by forward.vert.glsl and surface_frame.vert.glsl.
#ifndef VERSOR_QUAT_VERTEX_INPUTS_GLSL
#define VERSOR_QUAT_VERTEX_INPUTS_GLSL

#include "draw_inputs.glsl"
#include "quat_vertex_streams.glsl"

#endif
