#version 460
#extension GL_GOOGLE_include_directive : require

// G-buffer pass, fragment stage (vertex stage: surface_frame.vert.glsl): the interpolated frame
// is normalized and turned by the smallest rotation that takes its normal onto the normal-map
// normal; that quaternion, the whole surface orientation, goes into one 32-bit target with the
// handedness in its top bit. For an anisotropic material the frame is also turned about that
// normal until its tangent is the anisotropy direction: the lighting reads the direction from the
// same 32 bits, with no second target. The clearcoat normal is stored in that frame.

#include "draw_inputs.glsl"
#include "gbuffer_outputs.glsl"
#include "gbuffer_packing.glsl"
#include "material_shading.glsl"
#include "quat.glsl"
#include "shared/varyings.h"

VERSOR_FRAME_VARYINGS(VERSOR_VARYING_IN)
layout(location = VERSOR_GBUFFER_ORIENTATION) out uint out_orientation;

void main() {
  GpuMaterial material = materials[draw.material_index];
  MaterialSample m = sample_material(material, in_uv, in_uv23, in_color);
  apply_alpha_mode(material, m.opacity);
  vec4 world_to_tangent = normalize(in_world_to_tangent);
  float handedness = in_handedness >= 0.0 ? 1.0 : -1.0;
  vec3 n = gl_FrontFacing ? m.normal : -m.normal;  // double-sided: the back face's normal reversed
  vec4 frame = qtangent_with_normal(world_to_tangent, handedness, n);
  if (m.anisotropy > 0.0) {
    vec3 t = anisotropy_tangent_space(m.anisotropy_direction, m.normal);
    frame = qframe_with_tangent(frame, qtangent_to_object(world_to_tangent, handedness, t));
  }
  out_orientation = pack_frame_32(frame, handedness);
  // The clearcoat normal in the stored frame: the lighting turns it back to world space with the
  // frame it unpacks.
  vec3 nc = gl_FrontFacing ? m.clearcoat_normal : -m.clearcoat_normal;
  write_material_targets(material, m, qrot(frame, qtangent_to_object(world_to_tangent, handedness, nc)));
}
