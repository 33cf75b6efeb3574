#version 460
#extension GL_GOOGLE_include_directive : require

// Particle motion, one fixed time step: gravity, then drag, then the move (semi-implicit Euler);
// a particle that ends below the ground plane is mirrored back above it and its velocity into
// the plane reflected, scaled by the restitution; its frame turns by its spin (a quaternion
// product). Dead particles (age >= lifetime) and slots never used are left alone. The CPU twin
// is engine/scene/particle_simulation.cpp.

#include "bindings.glsl"
#include "quat.glsl"
#include "shared/particles.h"

layout(local_size_x = VERSOR_PARTICLES_GROUP) in;

VERSOR_PARTICLES_STEP_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform StepBlock { GpuParticleStep step; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= step.counts.x) return;
  GpuParticle p = particles[i];
  if (p.position_age.w >= p.velocity_life.w) return;
  float dt = step.step.x;
  vec3 v = (p.velocity_life.xyz + step.forces.xyz * dt) * exp(-step.forces.w * dt);
  vec3 x = p.position_age.xyz + v * dt;
  vec3 n = step.ground.xyz;
  float below = dot(n, x) - step.ground.w;
  if (dot(n, n) > 0.0 && below < 0.0) {
    x -= (1.0 + step.step.y) * below * n;
    float into = dot(v, n);
    if (into < 0.0) v -= (1.0 + step.step.y) * into * n;
  }
  vec3 w = p.spin_size.xyz;
  float angle = length(w) * dt;
  if (angle > 0.0) {
    vec4 turn = vec4(w / length(w) * sin(0.5 * angle), cos(0.5 * angle));
    p.rotation = normalize(qmul(turn, p.rotation));
  }
  p.position_age = vec4(x, p.position_age.w + dt);
  p.velocity_life.xyz = v;
  particles[i] = p;
}
