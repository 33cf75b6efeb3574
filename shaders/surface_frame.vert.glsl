#version 460
#extension GL_GOOGLE_include_directive : require

// Vertex stage of the G-buffer pass and of the forward pass's many-lights variant: the same vertex
// pulling and spatials as forward.vert.glsl, but the tangent frame itself travels to the fragment
// stage, as the world-to-tangent quaternion, with the world position. Linear
// interpolation of quaternions is only right when a triangle's three lie in one 4D hemisphere,
// which the hemisphere preprocessing (Algorithm 2.2) guarantees.

#include "quat.glsl"
#include "shared/varyings.h"

#include "quat_vertex_inputs.glsl"

VERSOR_FRAME_VARYINGS(VERSOR_VARYING_OUT)

void main() {
  QuatVertex vertex = pull_vertex(gl_VertexIndex, draw.float_streams);
  GpuSpatial node = nodes[draw.node_index + gl_InstanceIndex];
  vec3 world = trans_for(vertex.position, node);
  gl_Position = project_view(trans_inv(world, view.camera.camera_to_world), view.camera.projection);
  out_world_to_tangent = qtangent_world(vertex.frame, node.rotation);
  out_handedness = vertex.handedness;
  out_world = world;
  out_color = vertex.color;
  out_uv23 = vertex.uv23;
  out_uv = vertex.uv01;
  out_world_scale = node.position_scale.w;
}
