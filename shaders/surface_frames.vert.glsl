#version 460
#extension GL_GOOGLE_include_directive : require

// Oriented instances on a baked surface: at every grid.x-th texel of the bake, the tangent frame
// drawn as three short sticks (tangent red, bitangent green, normal blue), placed and turned by
// the baked position and quaternion alone. Instance = sample, vertex = stick end (6 per sample).

#include "bindings.glsl"
#include "quat.glsl"
#include "shared/forward.h"
#include "shared/surface_bake.h"
#include "shared/varyings.h"

VERSOR_SURFACE_FRAMES_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform Constants { GpuSurfaceFramesConstants constants; };

VERSOR_SURFACE_FRAMES_VARYINGS(VERSOR_VARYING_OUT)

void main() {
  uint sample_index = uint(gl_InstanceIndex);
  ivec2 texel = ivec2(sample_index % constants.grid.y, sample_index / constants.grid.y) * int(constants.grid.x) +
                int(constants.grid.x / 2u);
  vec4 position = texelFetch(baked_position, texel, 0);
  int axis = gl_VertexIndex / 2;
  out_color = vec3(axis == 0, axis == 1, axis == 2);
  if (position.w == 0.0) {  // no surface at this texel: a point outside the clip volume
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  vec4 world_to_tangent = texelFetch(baked_orientation, texel, 0);
  vec3 direction = qtangent_to_object(world_to_tangent, position.w, vec3(axis == 0, axis == 1, axis == 2));
  vec3 normal = qtangent_to_object(world_to_tangent, position.w, vec3(0.0, 0.0, 1.0));
  float length = constants.size.x;
  // Lifted off the surface a little so that the tangent sticks are not hidden in it.
  vec3 world = position.xyz + normal * (0.05 * length) + direction * ((gl_VertexIndex & 1) * length);
  gl_Position = project_view(trans_inv(world, view.camera.camera_to_world), view.camera.projection);
}
