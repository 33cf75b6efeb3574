#version 460
#extension GL_GOOGLE_include_directive : require

// Particles, lit like a thin two-sided card: the scene's ambient plus each of the frame's
// forward light slots, diffuse only (no shadows on particles).

#include "bindings.glsl"
#include "lighting.glsl"
#include "shared/particles.h"
#include "shared/varyings.h"
#include "tone_mapping.glsl"

VERSOR_PARTICLES_DRAW_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform DrawBlock { GpuParticleDraw draw; };

VERSOR_PARTICLE_VARYINGS(VERSOR_VARYING_IN)

layout(location = 0) out vec4 out_color;

void main() {
  vec3 n = normalize(gl_FrontFacing ? in_normal : -in_normal);
  vec3 light = view.ambient.rgb;
  for (uint i = 0u; i < min(view.counts.x, uint(VERSOR_FORWARD_MAX_LIGHTS)); ++i) {
    GpuLight l = view.lights[i];
    vec3 d = normalize(to_light(l, in_world));
    light += l.color.rgb * light_attenuation(l, in_world) * abs(dot(n, d));
  }
  out_color = vec4(tone_map(draw.color.rgb * light, view.exposure.x, view.tone_mapping.x), draw.color.a);
}
