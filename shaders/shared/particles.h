// GPU particles emitted from a baked surface (particles_emit.comp.glsl, particles_step.comp.glsl):
// the particle layout, the emitter's per-step constants and the bindings. Host code:
// engine/render/effects/particle_pass.cpp; the CPU twin: engine/scene/particle_simulation.cpp.
#ifndef VERSOR_SHARED_PARTICLES_H
#define VERSOR_SHARED_PARTICLES_H

#include "prelude.h"
#include "surface_bake.h"

// Bindings 0-3 are the surface sampling tables and bake (VERSOR_SURFACE_SAMPLING_BINDING_*).
#define VERSOR_PARTICLES_BINDING_PARTICLES 5  // GpuParticle[capacity]

// The emission and motion passes' binding list (versor/gpu/binding_list.h, shaders/bindings.glsl).
#define VERSOR_PARTICLES_STEP_BINDINGS(X) \
  VERSOR_SURFACE_SAMPLING_INPUT_BINDINGS(X) \
  X(VERSOR_PARTICLES_BINDING_PARTICLES, storage_buffer, compute, , Particles, GpuParticle particles[])
#define VERSOR_PARTICLES_GROUP 64
// Drawing (particles.vert/frag.glsl): the particles and the frame's view.
#define VERSOR_PARTICLES_DRAW_BINDING_PARTICLES 0
#define VERSOR_PARTICLES_DRAW_BINDING_VIEW 1

// The draws' binding list (versor/gpu/binding_list.h).
#define VERSOR_PARTICLES_DRAW_BINDINGS(X) \
  X(VERSOR_PARTICLES_DRAW_BINDING_PARTICLES, storage_buffer, vertex, readonly, Particles, GpuParticle particles[]) \
  VERSOR_VIEW_BINDING(X, VERSOR_PARTICLES_DRAW_BINDING_VIEW, vertex_fragment)

// Launch directions: a cone around the emitting texel's normal or around its tangent.
#define VERSOR_LAUNCH_NORMAL 0u
#define VERSOR_LAUNCH_TANGENT 1u

// The random draws of one emission, by draw number (random_bits(seed, emission, draw)).
#define VERSOR_DRAW_TEXEL 0u
#define VERSOR_DRAW_CONE_HEIGHT 1u
#define VERSOR_DRAW_CONE_TURN 2u
#define VERSOR_DRAW_LIFETIME 3u
#define VERSOR_DRAW_SPIN_AXIS 4u
#define VERSOR_DRAW_SPIN_TURN 5u

VERSOR_SHARED_BEGIN

struct GpuParticle {
  vec4 position_age;   // world xyz; w: age in seconds (a slot never used yet: age >= lifetime)
  vec4 velocity_life;  // world units per second; w: lifetime in seconds
  vec4 rotation;       // unit quaternion (x, y, z, w): the particle's frame to world
  vec4 spin_size;      // xyz: angular velocity (radians per second, world); w: size (world units)
};
VERSOR_CHECK_LAYOUT(GpuParticle, 64);

struct GpuParticleStep {
  uvec4 counts;   // x: capacity, y: first emission number of this step, z: emissions, w: seed
  uvec4 surface;  // x: covered texels, y: the bake's width, z: VERSOR_LAUNCH_*, w: unused
  vec4 launch;    // x: speed, y: cone half-angle (radians), z: lifetime, w: lifetime jitter (+-)
  vec4 forces;    // xyz: gravity (world units per second squared), w: drag (per second)
  vec4 ground;    // plane n . p = w that particles bounce off (n = xyz, unit); n = 0: none
  vec4 step;      // x: time step (seconds), y: restitution (0-1), z: size, w: spin (rad / s)
};
VERSOR_CHECK_LAYOUT(GpuParticleStep, 96);

struct GpuParticleDraw {
  vec4 color;    // linear RGB; a: opacity (1: opaque, drawn with depth writes)
  uvec4 counts;  // x: capacity (instances drawn), yzw: unused
};
VERSOR_CHECK_LAYOUT(GpuParticleDraw, 32);

VERSOR_SHARED_END

#endif
