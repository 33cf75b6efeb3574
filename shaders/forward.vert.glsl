#version 460
#extension GL_GOOGLE_include_directive : require

// Forward pass, vertex stage. Vertices are pulled from storage buffers; the node and the camera
// are spatials; the projection is computed here (no matrix anywhere). The light and view vectors
// are brought into tangent space by the vertex quaternion and handedness: the chapter's direct
// Phong path (section 2.5.2), so the fragment stage needs no frame at all.

#include "lighting.glsl"
#include "quat.glsl"
#include "shared/varyings.h"

#include "quat_vertex_inputs.glsl"

VERSOR_FORWARD_VARYINGS(VERSOR_VARYING_OUT)

void main() {
  QuatVertex vertex = pull_vertex(gl_VertexIndex, draw.float_streams);
  GpuSpatial node = nodes[draw.node_index + gl_InstanceIndex];
  vec3 world = trans_for(vertex.position, node);
  vec3 camera_space = trans_inv(world, view.camera.camera_to_world);
  gl_Position = project_view(camera_space, view.camera.projection);

  vec4 world_to_tangent = qtangent_world(vertex.frame, node.rotation);
  float handedness = vertex.handedness;
  out_view_tangent = qtangent_from_object(world_to_tangent, handedness, toward_eye(view, world));
  for (int i = 0; i < VERSOR_FORWARD_LIGHT_SLOTS; ++i) {
    out_light_tangent[i] = qtangent_from_object(world_to_tangent, handedness, to_light(view.lights[i], world));
  }
  out_world = world;
  out_world_to_tangent = world_to_tangent;
  out_handedness = handedness;
  out_color = vertex.color;
  out_uv23 = vertex.uv23;
  out_uv = vertex.uv01;
}
