#include "versor/scene/particle_simulation.h"

#include <algorithm>
#include <cmath>

#include "shared/particles.h"
#include "shared/random.h"
#include "versor/math/tangent_frame.h"

namespace versor {

namespace {

uint64_t emitted_after(const ParticleSettings& s, uint64_t steps) {
  return uint64_t(std::floor(double(s.rate) * double(s.time_step) * double(steps)));
}

}  // namespace

EmissionRange emissions_of_step(const ParticleSettings& settings, uint64_t step) {
  const uint64_t begin = emitted_after(settings, step), end = emitted_after(settings, step + 1);
  const uint64_t first = std::max(begin, end - std::min<uint64_t>(end, settings.capacity));
  return {first, uint32_t(end - first)};
}

ParticleSimulation::ParticleSimulation(const ParticleSettings& settings,
                                       const BakedSurfaceView& surface)
    : settings_(settings), surface_(surface), particles_(settings.capacity) {}

Particle ParticleSimulation::emit(uint64_t emission) const {
  const uint32_t seed = settings_.seed, e = uint32_t(emission);
  const auto draw = [&](uint32_t k) {
    return shader::random_unit(shader::random_bits(seed, e, k));
  };
  const AreaDistribution& d = *surface_.distribution;
  const uint32_t texel = d.texels[pick_texel(d, shader::random_bits(seed, e, VERSOR_DRAW_TEXEL))];
  const vec4 position = surface_.position[texel];
  const quat world_to_tangent = from_vec4(surface_.orientation[texel]);
  const float h = position.w >= 0.0f ? 1.0f : -1.0f;
  const float c = 1.0f - draw(VERSOR_DRAW_CONE_HEIGHT) * (1.0f - std::cos(settings_.cone));
  const float s = std::sqrt(std::max(1.0f - c * c, 0.0f));
  const float turn = 6.28318531f * draw(VERSOR_DRAW_CONE_TURN);
  vec3 local(s * std::cos(turn), s * std::sin(turn), c);
  if (settings_.launch == ParticleLaunch::tangent) local = vec3(local.z, local.x, local.y);
  const TangentFrame frame{world_to_tangent, h};
  const vec3 direction = frame.from_tangent(local);
  const float life =
      settings_.lifetime + settings_.lifetime_jitter * (2.0f * draw(VERSOR_DRAW_LIFETIME) - 1.0f);
  const float z = 2.0f * draw(VERSOR_DRAW_SPIN_AXIS) - 1.0f;
  const float a = 6.28318531f * draw(VERSOR_DRAW_SPIN_TURN);
  const float r = std::sqrt(std::max(1.0f - z * z, 0.0f));
  Particle p;
  p.position = vec3(position);
  p.velocity = direction * settings_.speed;
  p.lifetime = std::max(life, 0.0f);
  p.rotation = glm::conjugate(world_to_tangent);
  p.spin = vec3(r * std::cos(a), r * std::sin(a), z) * settings_.spin;
  p.size = settings_.size;
  return p;
}

void ParticleSimulation::step() {
  const EmissionRange range = emissions_of_step(settings_, steps_);
  for (uint32_t j = 0; j < range.count; ++j)
    particles_[(range.first + j) % settings_.capacity] = emit(range.first + j);
  const float dt = settings_.time_step;
  const vec3 n(settings_.ground);
  for (Particle& p : particles_) {
    if (!p.alive()) continue;
    vec3 v = (p.velocity + settings_.gravity * dt) * std::exp(-settings_.drag * dt);
    vec3 x = p.position + v * dt;
    const float below = glm::dot(n, x) - settings_.ground.w;
    if (glm::dot(n, n) > 0.0f && below < 0.0f) {
      x -= (1.0f + settings_.restitution) * below * n;
      const float into = glm::dot(v, n);
      if (into < 0.0f) v -= (1.0f + settings_.restitution) * into * n;
    }
    const float speed = glm::length(p.spin), angle = speed * dt;
    if (angle > 0.0f) {
      const quat turn = glm::angleAxis(angle, p.spin / speed);
      p.rotation = glm::normalize(turn * p.rotation);
    }
    p.position = x;
    p.velocity = v;
    p.age += dt;
  }
  ++steps_;
}

}  // namespace versor
