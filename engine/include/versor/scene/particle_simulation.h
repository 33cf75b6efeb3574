// Particles emitted from a baked surface: the emitter's settings, the deterministic schedule of
// emissions over fixed time steps, and the CPU twin of the GPU passes (shaders/particles_emit and
// particles_step.comp.glsl), which the tests hold the GPU to. Emission e picks its texel by area
// (area_distribution.h) and every random number it needs from random_bits(seed, e, draw), so
// that a seed emits the same particles on the CPU and the GPU, every run.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "versor/math/quaternion.h"
#include "versor/scene/baked_surface_view.h"

namespace versor {

enum class ParticleLaunch { normal, tangent };  // the axis of the launch cone, in the texel's frame

struct ParticleSettings {
  uint32_t capacity = 65536;  // live particles at most: emission e takes slot e % capacity
  float rate = 4000.0f;       // emissions per second
  ParticleLaunch launch = ParticleLaunch::normal;
  float speed = 1.5f;            // world units per second
  float cone = 0.35f;            // half-angle of the launch cone, radians
  float lifetime = 2.0f;         // seconds
  float lifetime_jitter = 0.5f;  // each lifetime is lifetime +- up to this, uniformly
  vec3 gravity{0.0f, -9.81f, 0.0f};
  float drag = 0.3f;                    // velocity falls by exp(-drag) per second
  vec4 ground{0.0f, 1.0f, 0.0f, 0.0f};  // particles bounce off n . p = w (n = xyz); n = 0: none
  float restitution = 0.4f;             // share of the speed into the ground kept after a bounce
  float size = 0.03f;                   // world units
  float spin = 3.0f;                    // radians per second about a random axis
  uint32_t seed = 1;
  float time_step = 1.0f / 60.0f;  // seconds; the simulation runs in steps of this
};

// The emissions of step `step` (0, 1, ...): first and count, so that after n steps
// floor(rate * time_step * n) particles were emitted; never more than the capacity in one step
// (the earliest of a larger burst are skipped, as their slots would be taken within the step).
struct EmissionRange {
  uint64_t first = 0;
  uint32_t count = 0;
};
EmissionRange emissions_of_step(const ParticleSettings& settings, uint64_t step);

struct Particle {
  vec3 position{0.0f};
  float age = 0.0f;
  vec3 velocity{0.0f};
  float lifetime = 0.0f;                  // age >= lifetime: dead (or the slot was never used)
  quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // the particle's frame to world
  vec3 spin{0.0f};                        // angular velocity, radians per second, world
  float size = 0.0f;
  bool alive() const { return age < lifetime; }
};

// The CPU twin: one emitter's particles, stepped as the GPU steps them.
class ParticleSimulation {
 public:
  // Precondition: settings.capacity >= 1 and a distribution with at least one texel.
  ParticleSimulation(const ParticleSettings& settings, const BakedSurfaceView& surface);

  // One time step: this step's emissions, then every live particle moves.
  void step();

  const std::vector<Particle>& particles() const { return particles_; }
  uint64_t steps() const { return steps_; }

 private:
  Particle emit(uint64_t emission) const;

  ParticleSettings settings_;
  BakedSurfaceView surface_;
  std::vector<Particle> particles_;
  uint64_t steps_ = 0;
};

}  // namespace versor
