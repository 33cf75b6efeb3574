// What the tests of the surface effects (fur, particles) share: the default scene they grow on
// (SurfaceEffectTest), stepping an effect on the GPU, drawing it as a layer over the frame the
// way the Renderer does, the pictures that say it is drawn at all and drawn alike by the forward
// and deferred frames, and the skinned tube whose pose the effects follow.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "agreement.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "versor/geometry/compact_vertices.h"
#include "versor/geometry/skinning.h"
#include "versor/gpu/commands.h"
#include "versor/render/effects/fur_pass.h"
#include "versor/render/effects/particle_pass.h"
#include "versor/render/effects/surface_fur.h"
#include "versor/render/effects/surface_particles.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/animation.h"
#include "versor/scene/default_scene.h"

namespace versor::test {

// The instance of the default scene (make_default_scene) that the effects grow on: the torus.
inline constexpr uint32_t kTorus = 1;

// The particle stream the tests emit from the torus: 4096 slots, 3000 emissions a second (so
// that after a second of steps most slots are alive).
inline ParticleSettings torus_particles() {
  ParticleSettings s;
  s.capacity = 4096;
  s.rate = 3000.0f;
  return s;
}

// Fixture of the surface-effect tests: GpuTest, with the default scene and its GPU copy for the
// tests that grow an effect on it (made on the first call, once per test, and destroyed before
// the test's validation messages are counted).
class SurfaceEffectTest : public GpuTest {
 protected:
  const Scene& scene() const { return scene_; }
  render::GpuScene& gpu_scene() {
    if (!gpu_scene_) gpu_scene_ = std::make_unique<render::GpuScene>(context(), scene_);
    return *gpu_scene_;
  }
  void TearDown() override {
    gpu_scene_.reset();
    GpuTest::TearDown();
  }

 private:
  const Scene scene_ = make_default_scene();
  std::unique_ptr<render::GpuScene> gpu_scene_;
};

// Records the steps of `effect` (a SurfaceFur or SurfaceParticles) up to `time` seconds and waits
// for them; `what` names the submission in an error.
template <class Effect>
void step_until(gpu::Context& context, Effect& effect, float time, const char* what) {
  gpu::submit_and_wait(context, what, [&](VkCommandBuffer cmd) { effect.record_until(cmd, time); });
}

// `particles` drawn over the frame in the Renderer's default colour and opacity
// (Renderer::add_particles). `pass`, `gpu_scene` and `particles` must outlive the overlay.
inline render::Overlay particles_layer(const render::ParticlePass& pass,
                                       const render::GpuScene& gpu_scene,
                                       const render::SurfaceParticles& particles) {
  return render::Overlay{[&pass, &gpu_scene, &particles](VkCommandBuffer cmd, VkExtent2D extent) {
    pass.record(cmd, gpu_scene, particles, vec3(1.0f, 0.55f, 0.2f), 1.0f, extent);
  }};
}

// `fur` drawn over the frame and cast into the shadow views, in `look`. `pass`, `gpu_scene` and
// `fur` must outlive the overlay.
inline render::Overlay fur_layer(const render::FurPass& pass, const render::GpuScene& gpu_scene,
                                 const render::SurfaceFur& fur, const render::FurLook& look) {
  return render::Overlay{[&pass, &gpu_scene, &fur, look](VkCommandBuffer cmd, VkExtent2D extent) {
                           pass.record(cmd, gpu_scene, fur, look, extent);
                         },
                         [&pass, &gpu_scene, &fur, look](VkCommandBuffer cmd, uint32_t view) {
                           pass.record_shadow(cmd, gpu_scene, fur, look, view);
                         }};
}

// The scene drawn (quaternion tangent path) with an effect's overlay by the forward and the
// deferred frame and without it, and the two comparisons that the tests hold an effect to, by
// kAgreement: `paths`, deferred against forward, must pass; `shown`, the forward frame against
// the one without the effect, must not.
struct EffectPictures {
  gpu::RgbaImage forward, deferred, without;
  image_metric::Comparison paths, shown;
};

inline EffectPictures draw_effect(render::OffscreenRenderer& renderer, render::GpuScene& gpu_scene,
                                  const Scene& scene, const render::Overlay& overlay) {
  EffectPictures p;
  p.forward = renderer.render(gpu_scene, scene, nullptr, render::TangentPath::quat,
                              render::LightingPath::forward, overlay);
  p.deferred = renderer.render(gpu_scene, scene, nullptr, render::TangentPath::quat,
                               render::LightingPath::deferred, overlay);
  p.without = renderer.render(gpu_scene, scene);
  p.paths = image_metric::compare(p.forward, p.deferred, kAgreement);
  p.shown = image_metric::compare(p.without, p.forward, kAgreement);
  return p;
}

// The diagonal of the box around `positions` (not empty): the size that distances are taken
// relative to.
inline float box_size(const std::vector<vec3>& positions) {
  Bounds box{positions[0], positions[0]};
  for (const vec3& p : positions) box = {glm::min(box.min, p), glm::max(box.max, p)};
  return glm::length(box.max - box.min);
}

// The skinned tube (make_skinned_tube_scene(31, 16, 8)) on the GPU, posed by its animation, with
// the CPU's skinning of it to hold an effect's points to.
struct SkinnedTube {
  Scene scene = make_skinned_tube_scene(31, 16, 8);
  render::GpuScene gpu_scene;
  // The tube's mesh as its compact vertex stream decodes it: what the GPU skins.
  Mesh decoded = decode_compact_vertices(scene.meshes[0], compact_vertices(scene.meshes[0]));

  // The tube in its pose at `time` seconds of its animation.
  SkinnedTube(gpu::Context& context, float time) : gpu_scene(context, scene) { pose(time); }

  // Poses the tube at `time` seconds and updates the GPU's copy for a frame.
  void pose(float time) {
    pose_scene(scene, 0, time);
    gpu_scene.update_frame(scene, {64, 64});
  }

  const Mesh& mesh() const { return scene.meshes[0]; }

  // The CPU's dual-quaternion skinning of the decoded mesh in the current pose.
  std::vector<vec3> skinned_positions() const {
    return skin_dual_quaternion(decoded, bone_spatials(scene, scene.skins[0])).positions;
  }
};

}  // namespace versor::test
