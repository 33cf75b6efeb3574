// GPU particles against their CPU twin and against the equations of motion: particles streaming
// off the default scene's torus for one second (60 steps) match the CPU twin slot by slot; with
// no drag, ground or jitter each particle is where semi-implicit Euler puts it; a seed gives the
// same particles every run and another seed others; nothing alive is below the ground; drawn,
// they change the picture and forward and deferred frames agree on them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "gpu_test.h"
#include "readback.h"
#include "shared/particles.h"
#include "surface_effects.h"
#include "versor/error.h"

namespace versor::render {
namespace {

using ParticlesTest = test::SurfaceEffectTest;
using test::kTorus;

ParticleSettings settings() {
  ParticleSettings s = test::torus_particles();
  s.seed = 11;
  return s;
}

std::vector<Particle> run_on_gpu(gpu::Context& context, SurfaceParticles& particles, float time) {
  test::step_until(context, particles, time, "stepping particles");
  const uint32_t n = particles.settings().capacity;
  const std::vector<vec4> raw = test::read_vec4s(context, particles.particles(), size_t(n) * 4);
  std::vector<Particle> out(n);
  for (uint32_t i = 0; i < n; ++i) {
    out[i].position = vec3(raw[4 * i]);
    out[i].age = raw[4 * i].w;
    out[i].velocity = vec3(raw[4 * i + 1]);
    out[i].lifetime = raw[4 * i + 1].w;
    out[i].rotation = from_vec4(raw[4 * i + 2]);
    out[i].spin = vec3(raw[4 * i + 3]);
    out[i].size = raw[4 * i + 3].w;
  }
  return out;
}

ParticleSimulation cpu_twin(gpu::Context& context, const SurfaceParticles& gpu,
                            const ParticleSettings& s, BakedTexels& texels) {
  texels = SurfaceBaker(context).read_back(gpu.baked());
  return ParticleSimulation(s, BakedSurfaceView{texels.position, texels.orientation,
                                                texels.extent.width, &gpu.distribution()});
}

TEST_F(ParticlesTest, GpuParticlesMatchTheirCpuTwin) {
  const ParticleSettings s = settings();
  SurfaceParticles gpu(context(), gpu_scene(), scene(), kTorus, s);
  const std::vector<Particle> on_gpu = run_on_gpu(context(), gpu, 1.0f);
  EXPECT_EQ(gpu.steps(), 60u);
  BakedTexels texels;
  ParticleSimulation cpu = cpu_twin(context(), gpu, s, texels);
  for (int k = 0; k < 60; ++k) cpu.step();
  size_t alive = 0, alive_differs = 0, far = 0;
  float worst_position = 0.0f, worst_velocity = 0.0f, worst_rotation = 0.0f;
  for (size_t i = 0; i < on_gpu.size(); ++i) {
    const Particle &g = on_gpu[i], &c = cpu.particles()[i];
    if (g.alive() != c.alive()) ++alive_differs;
    if (!c.alive()) continue;
    ++alive;
    const float dp = glm::length(g.position - c.position);
    worst_position = std::max(worst_position, dp);
    worst_velocity = std::max(worst_velocity, glm::length(g.velocity - c.velocity));
    worst_rotation =
        std::max(worst_rotation, glm::length(to_vec4(g.rotation) - to_vec4(c.rotation)));
    if (dp > 1e-3f) ++far;
    EXPECT_GE(glm::dot(vec3(s.ground), g.position) - s.ground.w, -1e-5f) << "below the ground";
  }
  std::printf(
      "%zu live particles after 60 steps; GPU against CPU: position %.2e, velocity %.2e, "
      "rotation %.2e at most, %zu further than 1e-3 apart, %zu alive on one side only\n",
      alive, double(worst_position), double(worst_velocity), double(worst_rotation), far,
      alive_differs);
  EXPECT_GT(alive, 2500u);
  EXPECT_EQ(alive_differs, 0u);
  EXPECT_EQ(far, 0u);
  EXPECT_LT(worst_velocity, 1e-2f);
  EXPECT_LT(worst_rotation, 1e-4f);
}

// No drag, no ground, no jitter, no spin: after n steps of dt a particle launched at x0 with v0
// is at x0 + n dt v0 + g dt^2 n (n + 1) / 2 (velocity first, then position: semi-implicit Euler).
TEST_F(ParticlesTest, MotionFollowsSemiImplicitEuler) {
  ParticleSettings s = settings();
  s.drag = 0.0f;
  s.ground = vec4(0.0f);
  s.lifetime_jitter = 0.0f;
  s.spin = 0.0f;
  s.rate = 600.0f;  // 10 per step
  SurfaceParticles gpu(context(), gpu_scene(), scene(), kTorus, s);
  const std::vector<Particle> on_gpu = run_on_gpu(context(), gpu, 0.5f);  // 30 steps
  BakedTexels texels;
  ParticleSimulation cpu = cpu_twin(context(), gpu, s, texels);
  cpu.step();  // the first step's particles, moved once: their launch is one step back
  float worst = 0.0f;
  const float dt = s.time_step;
  for (uint32_t i = 0; i < 10; ++i) {
    const Particle& first = cpu.particles()[i];
    const vec3 v0 = first.velocity - s.gravity * dt;
    const vec3 x0 = first.position - first.velocity * dt;
    const float n = 30.0f;
    const vec3 expected = x0 + n * dt * v0 + s.gravity * (dt * dt * n * (n + 1.0f) * 0.5f);
    worst = std::max(worst, glm::length(on_gpu[i].position - expected));
    EXPECT_NEAR(on_gpu[i].age, 30.0f * dt, 1e-5f);
  }
  std::printf("after 30 steps the GPU's particles are at most %.2e from the analytic position\n",
              double(worst));
  EXPECT_LT(worst, 1e-4f);
}

TEST_F(ParticlesTest, ASeedEmitsTheSameParticlesEveryRun) {
  const auto bytes_of = [&](uint32_t seed) {
    ParticleSettings s = settings();
    s.seed = seed;
    SurfaceParticles gpu(context(), gpu_scene(), scene(), kTorus, s);
    test::step_until(context(), gpu, 0.5f, "stepping particles");
    return test::read_vec4s(context(), gpu.particles(), size_t(s.capacity) * 4);
  };
  const auto a = bytes_of(11), b = bytes_of(11), c = bytes_of(12);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(vec4)), 0);
  size_t same = 0;
  for (size_t i = 0; i < a.size(); i += 4) same += a[i] == c[i] && a[i].w < a[i + 1].w;
  EXPECT_LT(same, 10u) << "another seed should emit other particles";
}

// Drawn: the particles change the picture, and the forward and deferred frames agree on them.
TEST_F(ParticlesTest, ForwardAndDeferredDrawTheSameParticles) {
  SurfaceParticles particles(context(), gpu_scene(), scene(), kTorus, settings());
  test::step_until(context(), particles, 1.0f, "stepping particles");
  OffscreenRenderer renderer(context(), {320, 240});
  const ParticlePass pass(context(), OffscreenRenderer::kColorFormat);
  const test::EffectPictures drawn = test::draw_effect(
      renderer, gpu_scene(), scene(), test::particles_layer(pass, gpu_scene(), particles));
  std::printf("particles, deferred against forward: %s\n without particles: %s\n",
              drawn.paths.summary(test::kAgreement).c_str(),
              drawn.shown.summary(test::kAgreement).c_str());
  EXPECT_TRUE(drawn.paths.passed);
  EXPECT_FALSE(drawn.shown.passed) << "the particles are not drawn";
}

// The distance from p to the nearest triangle face of a mesh given by its world positions, or to
// its nearest vertex when that is nearer.
float distance_to_mesh(const vec3& p, const std::vector<vec3>& positions,
                       const std::vector<uint32_t>& indices) {
  float best = 1e30f;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const vec3 a = positions[indices[t]], b = positions[indices[t + 1]],
               c = positions[indices[t + 2]];
    const vec3 n = glm::cross(b - a, c - a);
    const float n2 = glm::dot(n, n);
    if (n2 == 0.0f) continue;
    const vec3 q = p - glm::dot(p - a, n) / n2 * n;
    const float w1 = glm::dot(glm::cross(q - a, c - a), n) / n2;
    const float w2 = glm::dot(glm::cross(b - a, q - a), n) / n2;
    if (w1 < -1e-3f || w2 < -1e-3f || w1 + w2 > 1.001f) continue;
    best = std::min(best, std::abs(glm::dot(p - a, n)) / std::sqrt(n2));
  }
  // Over no triangle's face: as far as the nearest vertex (a bound from above, enough here).
  for (const vec3& v : positions) best = std::min(best, glm::length(p - v));
  return best;
}

// On a skinned mesh the particles leave the surface where the current pose puts it: the skinned
// tube at 1 s of its animation and at 2 s, particles that do not move (no speed, no gravity), and
// each step's new particles against the CPU's dual-quaternion skinning of the same pose.
TEST_F(ParticlesTest, ParticlesLeaveASkinnedSurfaceWhereThePosePutsIt) {
  test::SkinnedTube tube(context(), 1.0f);
  ParticleSettings s = settings();
  s.speed = 0.0f;
  s.gravity = vec3(0.0f);
  s.ground = vec4(0.0f);
  s.rate = 600.0f;  // 10 a step
  SurfaceParticles particles(context(), tube.gpu_scene, tube.scene, 0, s);
  ASSERT_TRUE(particles.follows_pose());
  const Mesh& mesh = tube.mesh();
  const auto check_step = [&](float time, uint32_t first_slot, const char* label) {
    const std::vector<Particle> now = run_on_gpu(context(), particles, time);
    const std::vector<vec3> posed = tube.skinned_positions();
    const float size = test::box_size(posed);
    float worst = 0.0f;
    for (uint32_t i = first_slot; i < first_slot + 10; ++i)
      worst = std::max(worst, distance_to_mesh(now[i].position, posed, mesh.indices));
    // And from the rest pose's surface, which a bake that did not follow the pose would give.
    float from_rest = 0.0f;
    for (uint32_t i = first_slot; i < first_slot + 10; ++i)
      from_rest = std::max(from_rest,
                           distance_to_mesh(now[i].position, tube.decoded.positions, mesh.indices));
    std::printf(
        "%s: new particles at most %.2e of the tube's size from its CPU-skinned surface "
        "(%.2e from the rest pose's)\n",
        label, double(worst / size), double(from_rest / size));
    EXPECT_GT(from_rest / size, 1e-2f) << label << ": the pose does not move the surface enough";
    return worst / size;
  };
  EXPECT_LT(check_step(1.0f / 60.0f, 0, "pose at 1 s"), 1e-4f);
  // The next pose: the new step's particles are on it, the first step's stay where they were.
  tube.pose(2.0f);
  EXPECT_LT(check_step(2.0f / 60.0f, 10, "pose at 2 s"), 1e-4f);
}

TEST_F(ParticlesTest, BadEmittersAreRefusedWithAMessage) {
  try {
    SurfaceParticles(context(), gpu_scene(), scene(), 99, settings());
    FAIL() << "instance 99 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("instance 99"), std::string::npos) << e.what();
  }
  ParticleSettings none = settings();
  none.capacity = 0;
  EXPECT_THROW(SurfaceParticles(context(), gpu_scene(), scene(), kTorus, none), Error);
}

}  // namespace
}  // namespace versor::render
