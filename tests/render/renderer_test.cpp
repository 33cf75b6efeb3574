// The embedding API (versor/renderer.h): standalone and on an application's device, headless
// pixels and recording into the application's own image, loading files, adding lights and nodes,
// posing animations, particles, and its errors.
#include <gtest/gtest.h>

#include "app_image.h"
#include "assets.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "refusal.h"
#include "surface_effects.h"
#include "versor/error.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/readback.h"
#include "versor/renderer.h"
#include "versor/scene/animation.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/framing.h"
#include "versor/scene/material_variants.h"
#include "versor/scene/scene_file.h"

namespace versor {
namespace {

// The renderers here adopt the suite's device (with validation and synchronization checks on).
using RendererTest = test::GpuTest;

constexpr image_metric::Tolerance kSame{0, 0.0};

TEST_F(RendererTest, RendersTheBuiltInSceneAsTheGoldenShowsIt) {
  RendererOptions options;
  options.shadows.enabled = true;  // the golden shows the rig's shadows
  Renderer renderer(adopted_device(), options);
  const gpu::RgbaImage image = renderer.render_image({320, 240});
  const gpu::RgbaImage golden =
      gpu::read_png(std::filesystem::path(VERSOR_SOURCE_DIR) / "tests/golden/default_scene.png");
  const auto c = image_metric::compare(golden, image, image_metric::Tolerance{});
  EXPECT_TRUE(c.passed) << c.summary(image_metric::Tolerance{});
}

TEST_F(RendererTest, RecordsIntoTheApplicationsImageWhatItRendersHeadless) {
  for (render::LightingPath path :
       {render::LightingPath::forward, render::LightingPath::deferred}) {
    RendererOptions options;
    options.lighting = path;
    Renderer renderer(adopted_device(), options);
    const gpu::RgbaImage headless = renderer.render_image({200, 150});
    const test::AppImage image(context(), {200, 150});
    gpu::submit_and_wait(context(), "recording into the application's image",
                         [&](VkCommandBuffer cmd) {
                           renderer.record(cmd, image.target());
                           image.record_readback(cmd);
                         });
    const auto c = image_metric::compare(headless, image.pixels(), kSame);
    EXPECT_TRUE(c.passed) << to_string(path) << ": " << c.summary(kSame);
  }
}

// What the Renderer draws after each change, against the lower-level pieces drawing the scene
// built the same way by hand (the same device draws the same bytes).
gpu::RgbaImage drawn_by_hand(gpu::Context& context, const Scene& scene, VkExtent2D size) {
  render::GpuScene gpu_scene(context, scene);
  render::OffscreenRenderer renderer(context, size);
  return renderer.render(gpu_scene, scene);
}

TEST_F(RendererTest, LightsAndNodesAddedAtRunTimeShowAndMove) {
  Renderer renderer(adopted_device());
  const gpu::RgbaImage before = renderer.render_image({160, 120});
  EXPECT_TRUE(before.pixels == drawn_by_hand(context(), make_default_scene(), {160, 120}).pixels);
  const int32_t lamp =
      renderer.add_node("lamp", Spatial{quat(1, 0, 0, 0), vec3(1.3f, 1.0f, 1.6f), 1.0f});
  PunctualLight light;
  light.name = "red lamp";
  light.color = vec3(1.0f, 0.1f, 0.1f);
  light.intensity = 3.0f;
  renderer.add_light(light, lamp);
  Scene expected = make_default_scene();
  light.position = vec3(1.3f, 1.0f, 1.6f);
  expected.lights = {light};
  const gpu::RgbaImage lit = renderer.render_image({160, 120});
  EXPECT_TRUE(lit.pixels == drawn_by_hand(context(), expected, {160, 120}).pixels);
  EXPECT_FALSE(lit.pixels == before.pixels);
  renderer.scene().nodes[size_t(lamp)].local.position = vec3(-1.3f, 1.0f, 1.6f);
  update_world(renderer.scene());
  EXPECT_EQ(renderer.scene().lights.back().position, vec3(-1.3f, 1.0f, 1.6f));
  expected.lights[0].position = vec3(-1.3f, 1.0f, 1.6f);
  const gpu::RgbaImage moved = renderer.render_image({160, 120});
  EXPECT_TRUE(moved.pixels == drawn_by_hand(context(), expected, {160, 120}).pixels);
  EXPECT_FALSE(moved.pixels == lit.pixels);
  EXPECT_THROW(renderer.add_node("orphan", Spatial{}, 99), Error);
  EXPECT_THROW(renderer.add_light(light, 99), Error);
}

// The default scene with an effect on its torus, drawn at 160 x 120 (forward frame, quaternion
// path) by the lower-level passes rather than the Renderer: an `Effect` (SurfaceParticles,
// SurfaceFur) grown with `settings` and stepped to `time`, drawn by a `Pass` through
// layer(pass, gpu_scene, effect).
template <class Effect, class Pass, class Settings, class Layer>
gpu::RgbaImage drawn_by_the_passes(gpu::Context& context, const Settings& settings, float time,
                                   const char* stepping, const Layer& layer) {
  const Scene scene = make_default_scene();
  render::GpuScene gpu_scene(context, scene);
  Effect effect(context, gpu_scene, scene, test::kTorus, settings);
  test::step_until(context, effect, time, stepping);
  const Pass pass(context, render::OffscreenRenderer::kColorFormat);
  render::OffscreenRenderer offscreen(context, {160, 120});
  return offscreen.render(gpu_scene, scene, nullptr, render::TangentPath::quat,
                          render::LightingPath::forward, layer(pass, gpu_scene, effect));
}

// What the Renderer adds to a scene goes with it: once `count` (how many of the effect it holds)
// was 1, after set_scene it is 0 and the picture is the one `without` the effect again.
void expect_gone_with_the_scene(Renderer& renderer, size_t (Renderer::*count)() const,
                                const gpu::RgbaImage& without) {
  EXPECT_EQ((renderer.*count)(), 1u);
  renderer.set_scene(make_default_scene());
  EXPECT_EQ((renderer.*count)(), 0u);
  EXPECT_TRUE(renderer.render_image({160, 120}).pixels == without.pixels);
}

// Particles through the API: the same pixels as the passes drawing the same emitter by hand,
// a picture that differs from the one without them, errors that name the instance, and emitters
// that go with a replaced scene.
TEST_F(RendererTest, ParticlesAddedThroughTheApiAreDrawnAsThePassesDrawThem) {
  Renderer renderer(adopted_device());
  const gpu::RgbaImage without = renderer.render_image({160, 120});
  const ParticleSettings settings = test::torus_particles();
  EXPECT_EQ(renderer.add_particles(test::kTorus, settings), 0u);
  renderer.advance_particles(1.0f);
  const gpu::RgbaImage with = renderer.render_image({160, 120});
  EXPECT_FALSE(with.pixels == without.pixels) << "the particles are not drawn";

  const gpu::RgbaImage by_hand =
      drawn_by_the_passes<render::SurfaceParticles, render::ParticlePass>(
          context(), settings, 1.0f, "stepping particles", test::particles_layer);
  EXPECT_TRUE(with.pixels == by_hand.pixels);

  const std::string refused = test::error_message([&] { renderer.add_particles(99, settings); });
  EXPECT_NE(refused.find("instance 99"), std::string::npos) << refused;
  EXPECT_THROW(renderer.advance_particles(std::nanf("")), Error);
  expect_gone_with_the_scene(renderer, &Renderer::particle_emitters, without);
}

// Fur through the API: the same pixels as the passes drawing (and casting) the same fur by hand,
// a picture that differs from the one without it, errors that name the instance or the setting,
// and fur that goes with a replaced scene.
TEST_F(RendererTest, FurAddedThroughTheApiIsDrawnAsThePassesDrawIt) {
  Renderer renderer(adopted_device());
  const gpu::RgbaImage without = renderer.render_image({160, 120});
  FurSettings settings;
  settings.strands = 4000;
  render::FurLook look;
  look.width = 0.01f;
  EXPECT_EQ(renderer.add_fur(test::kTorus, settings, look), 0u);
  renderer.advance_fur(0.5f);
  const gpu::RgbaImage with = renderer.render_image({160, 120});
  EXPECT_FALSE(with.pixels == without.pixels) << "the fur is not drawn";

  const gpu::RgbaImage by_hand = drawn_by_the_passes<render::SurfaceFur, render::FurPass>(
      context(), settings, 0.5f, "stepping fur",
      [&](const render::FurPass& pass, const render::GpuScene& gpu_scene,
          const render::SurfaceFur& fur) { return test::fur_layer(pass, gpu_scene, fur, look); });
  EXPECT_TRUE(with.pixels == by_hand.pixels);

  const std::string refused = test::error_message([&] { renderer.add_fur(99, settings); });
  EXPECT_NE(refused.find("instance 99"), std::string::npos) << refused;
  render::FurLook bad = look;
  bad.width = -1.0f;
  EXPECT_THROW(renderer.add_fur(1, settings, bad), Error);
  EXPECT_THROW(renderer.advance_fur(std::nanf("")), Error);
  expect_gone_with_the_scene(renderer, &Renderer::furs, without);
}

TEST_F(RendererTest, AStandaloneRendererCanBeReadyToPresent) {
  RendererOptions options;
  options.validation = true;
  options.instance_extensions = {VK_KHR_SURFACE_EXTENSION_NAME};
  options.presentation = true;  // VK_KHR_swapchain on its device
  std::shared_ptr<gpu::ValidationLog> log;
  {
    Renderer renderer(options);
    log = renderer.context().shared_validation_log();
    EXPECT_FALSE(renderer.context().external());
    EXPECT_TRUE(renderer.context().validation_enabled());
    const gpu::RgbaImage image = renderer.render_image({64, 48});
    // The built-in scene, as this suite's device draws it.
    EXPECT_TRUE(image.pixels == drawn_by_hand(context(), make_default_scene(), {64, 48}).pixels);
  }
  // Read after destruction, which reports objects left alive.
  EXPECT_EQ(log->count(), 0u);
  for (const std::string& m : log->messages()) ADD_FAILURE() << m;
}

// The GPU time of each pass, for embedders as for the viewer's panel: after render_image, that
// frame's passes by name; after record, those of the frame that last used the same slot.
TEST_F(RendererTest, ReportsTheGpuTimeOfEachPass) {
  RendererOptions options;
  options.shadows.enabled = true;
  Renderer renderer(adopted_device(), options);
  renderer.render_image({160, 120});
  const render::FrameTiming& t = renderer.last_frame_timing();
  ASSERT_FALSE(t.passes.empty()) << "lavapipe has timestamps";
  std::string names;
  double sum = 0.0;
  for (const gpu::TimedSpan& span : t.passes) {
    names += span.name + ";";
    EXPECT_GE(span.ms, 0.0) << span.name;
    sum += span.ms;
  }
  EXPECT_NE(names.find("shadows;"), std::string::npos) << names;
  EXPECT_NE(names.find("forward;"), std::string::npos) << names;
  EXPECT_NEAR(sum, t.gpu_ms, 1e-9);
  EXPECT_GT(t.gpu_ms, 0.0);
  // Recorded frames: the first has no earlier frame in its slot; with two in flight, the third
  // reads the first's.
  const test::AppImage image(context(), {160, 120});
  for (int frame = 0; frame < 3; ++frame) {
    gpu::submit_and_wait(context(), "a recorded frame",
                         [&](VkCommandBuffer cmd) { renderer.record(cmd, image.target()); });
  }
  EXPECT_FALSE(renderer.last_frame_timing().passes.empty());
  EXPECT_GT(renderer.last_frame_timing().record_ms, 0.0);
}

// Particles' steps timed as a span of the frame that ran them; with surface_effects off the
// frame is the scene's alone while the simulation still runs.
TEST_F(RendererTest, TimesTheParticleStepsAndLeavesThemOutOfFramesOnRequest) {
  Renderer renderer(adopted_device());
  const gpu::RgbaImage without = renderer.render_image({160, 120});
  for (const gpu::TimedSpan& span : renderer.last_frame_timing().passes)
    EXPECT_NE(span.name, Renderer::kSurfaceStepsSpan);
  const ParticleSettings settings = test::torus_particles();
  renderer.add_particles(1, settings);
  renderer.advance_particles(0.5f);
  const gpu::RgbaImage with = renderer.render_image({160, 120});
  const render::FrameTiming& t = renderer.last_frame_timing();
  ASSERT_FALSE(t.passes.empty()) << "lavapipe has timestamps";
  EXPECT_EQ(t.passes.front().name, Renderer::kSurfaceStepsSpan);
  EXPECT_GT(t.passes.front().ms, 0.0);
  double sum = 0.0;
  for (const gpu::TimedSpan& span : t.passes) sum += span.ms;
  EXPECT_NEAR(sum, t.gpu_ms, 1e-9);

  renderer.options().surface_effects = false;
  renderer.advance_particles(1.0f);
  EXPECT_TRUE(renderer.render_image({160, 120}).pixels == without.pixels);
  EXPECT_EQ(renderer.particles(0).steps(), 60u);  // stepped all the same
  renderer.options().surface_effects = true;
  EXPECT_FALSE(renderer.render_image({160, 120}).pixels == without.pixels);
  EXPECT_FALSE(with.pixels == without.pixels);
}

TEST_F(RendererTest, LoadsAndPosesAFileAndNamesAMissingOne) {
  const auto file = test::asset_model("CesiumMan/CesiumMan.glb");
  VERSOR_REQUIRE_MODEL(file);
  Renderer renderer(adopted_device());
  renderer.load_scene(file);
  // The same file, loaded and posed by hand as load_scene documents it.
  ImportOptions options;
  options.decode_images = false;
  Scene expected = load_scene_file(file, options);
  pose_scene(expected, 0, 0.0f);
  use_default_view(expected);
  for (float t : {0.2f, 0.9f}) {
    renderer.pose(0, t);
    pose_scene(expected, 0, t);
    const gpu::RgbaImage image = renderer.render_image({160, 120});
    EXPECT_TRUE(image.pixels == drawn_by_hand(context(), expected, {160, 120}).pixels) << t;
  }
  EXPECT_THROW(renderer.pose(5, 0.0f), Error);
  try {
    renderer.load_scene("/no/such/model.glb");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/model.glb"), std::string::npos) << e.what();
  }
  // The failed load left the previous scene in place.
  EXPECT_TRUE(renderer.render_image({160, 120}).pixels ==
              drawn_by_hand(context(), expected, {160, 120}).pixels);
}

// KHR_materials_variants through the Renderer: selecting a variant by name or index draws what
// the same scene with each instance's material set to the variant's mapping draws (the scene
// uploaded as it is), the variants differ from each other, and a variant the file does not have
// is refused with the list, leaving the picture as it was.
TEST_F(RendererTest, SelectsMaterialVariantsByNameAndIndex) {
  const auto file = test::material_model("MaterialsVariantsShoe/MaterialsVariantsShoe.gltf");
  VERSOR_REQUIRE_MODEL(file);
  Renderer renderer(adopted_device());
  renderer.load_scene(file);
  ASSERT_EQ(renderer.variants().size(), 3u);
  EXPECT_EQ(renderer.variant(), kNoVariant);
  const VkExtent2D size{160, 120};
  const gpu::RgbaImage own = renderer.render_image(size);
  renderer.select_variant("street");
  EXPECT_EQ(renderer.variant(), 2);
  const gpu::RgbaImage street = renderer.render_image(size);
  renderer.select_variant(1);
  const gpu::RgbaImage beach = renderer.render_image(size);
  // The oracle: the scene with the mapped materials set by hand, uploaded afresh.
  for (auto [variant, picture] : {std::pair{2, &street}, std::pair{1, &beach}}) {
    Scene by_hand = renderer.scene();
    for (Instance& i : by_hand.instances) i.material = i.variant_materials[size_t(variant)];
    Renderer other(adopted_device());
    other.set_scene(by_hand);
    const auto c = image_metric::compare(other.render_image(size), *picture, kSame);
    EXPECT_TRUE(c.passed) << "variant " << variant << ": " << c.summary(kSame);
  }
  const image_metric::Tolerance tolerance;
  EXPECT_FALSE(image_metric::compare(street, beach, tolerance).passed) << "the variants look alike";
  EXPECT_FALSE(image_metric::compare(own, street, tolerance).passed);
  const std::string refused = test::error_message([&] { renderer.select_variant("desert"); });
  EXPECT_NE(refused.find("no material variant 'desert'; it has 0 'midnight', 1 'beach', 2 'street'"),
            std::string::npos)
      << refused;
  EXPECT_EQ(renderer.variant(), 1);
  EXPECT_TRUE(image_metric::compare(beach, renderer.render_image(size), kSame).passed);
  renderer.select_variant(kNoVariant);
  EXPECT_TRUE(image_metric::compare(own, renderer.render_image(size), kSame).passed);
}

}  // namespace
}  // namespace versor
