#version 460
#extension GL_GOOGLE_include_directive : require

// Particle emission: emission e of this step takes slot e % capacity (the oldest particle gives
// way) and starts at the texel its first random draw picks by area (surface_sampling.glsl), at
// the baked position, launched into a cone around the baked normal (or tangent), its frame the
// baked one. Every draw is random_bits(seed, e, VERSOR_DRAW_*): the same seed emits the same
// particles; the CPU twin is engine/scene/particle_simulation.cpp.

#include "bindings.glsl"
#include "quat.glsl"
#include "shared/particles.h"

layout(local_size_x = VERSOR_PARTICLES_GROUP) in;

VERSOR_PARTICLES_STEP_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform StepBlock { GpuParticleStep step; };

#include "surface_sampling.glsl"

float draw(uint e, uint k) { return random_unit(random_bits(step.counts.w, e, k)); }

void main() {
  uint j = gl_GlobalInvocationID.x;
  if (j >= step.counts.z) return;
  uint e = step.counts.y + j;
  uint k = pick_surface_texel(random_bits(step.counts.w, e, VERSOR_DRAW_TEXEL), step.surface.x);
  uint texel = surface_texels[k];
  ivec2 at = ivec2(texel % step.surface.y, texel / step.surface.y);
  vec4 position = texelFetch(baked_position, at, 0);
  vec4 world_to_tangent = texelFetch(baked_orientation, at, 0);
  float h = position.w >= 0.0 ? 1.0 : -1.0;
  // A direction in the cone, uniform over its solid angle, around tangent-space +z (the normal)
  // or +x (the tangent).
  float c = 1.0 - draw(e, VERSOR_DRAW_CONE_HEIGHT) * (1.0 - cos(step.launch.y));
  float s = sqrt(max(1.0 - c * c, 0.0)), turn = 6.28318531 * draw(e, VERSOR_DRAW_CONE_TURN);
  vec3 local = vec3(s * cos(turn), s * sin(turn), c);
  if (step.surface.z == VERSOR_LAUNCH_TANGENT) local = local.zxy;
  vec3 direction = qtangent_to_object(world_to_tangent, h, local);
  float life = step.launch.z + step.launch.w * (2.0 * draw(e, VERSOR_DRAW_LIFETIME) - 1.0);
  // A spin about a random axis (uniform on the sphere).
  float z = 2.0 * draw(e, VERSOR_DRAW_SPIN_AXIS) - 1.0, a = 6.28318531 * draw(e, VERSOR_DRAW_SPIN_TURN);
  float r = sqrt(max(1.0 - z * z, 0.0));
  vec3 axis = vec3(r * cos(a), r * sin(a), z);
  GpuParticle p;
  p.position_age = vec4(position.xyz, 0.0);
  p.velocity_life = vec4(direction * step.launch.x, max(life, 0.0));
  p.rotation = qconj(world_to_tangent);  // the baked frame, tangent to world
  p.spin_size = vec4(axis * step.step.w, step.step.z);
  particles[e % step.counts.x] = p;
}
