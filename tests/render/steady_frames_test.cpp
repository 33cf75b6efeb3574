// Frames as an embedding program draws them for hours, with the options it gets by default
// (shadows on, compact vertices, 2 frames in flight, the procedural sky): after the first few,
// the driver compiles no shader and resident memory stays where it was.
//
// Lavapipe compiles a new shader at a draw whose uniform values decide a branch or a loop of the
// shader (docs/robustness.md, "Shader compiles per draw"); each compile costs time and memory
// that the driver keeps until the pipeline goes. The compile counter
// (tools/compile-counter, preloaded by this test's CTest entry) counts them.
//
// VERSOR_STEADY_FRAMES sets the memory test's frames (default 2,000: 40 s on lavapipe, 2 cores).
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <string>

#include "assets.h"
#include "gpu_test.h"
#include "process_memory.h"
#include "versor/gpu/driver_compiles.h"
#include "versor/math/quaternion.h"
#include "versor/renderer.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/grid_scene.h"
#include "versor/scene/scene_file.h"

namespace versor {
namespace {

using SteadyFramesTest = test::GpuTest;

uint64_t compiles() {
  const std::optional<uint64_t> count = gpu::driver_shader_compiles();
  return count.value_or(0);
}

// Fails the test unless the counter is loaded (it always is under CTest, on lavapipe).
#define VERSOR_REQUIRE_COUNTER()                                                              \
  do {                                                                                        \
    if (!gpu::driver_shader_compiles())                                                       \
      FAIL() << "the compile counter is not loaded: run with "                                \
                "LD_PRELOAD=build/lib/libversor_compile_counter.so on lavapipe (ctest does)"; \
  } while (false)

// One way of drawing that users have: its options, its scene and what changes every frame.
struct Configuration {
  std::string name;
  std::function<void(RendererOptions&)> options;   // empty: the defaults
  std::function<void(Renderer&)> load;             // empty: the built-in scene
  std::function<void(Renderer&, int frame)> step;  // empty: nothing moves
};

// Draws `warm_up` frames, then `steady` more, and returns the compiles during the steady ones.
uint64_t steady_compiles(Renderer& renderer, const Configuration& c, int warm_up, int steady) {
  const VkExtent2D size{160, 90};
  int frame = 0;
  for (; frame < warm_up; ++frame) {
    if (c.step) c.step(renderer, frame);
    renderer.render_image(size);
  }
  const uint64_t before = compiles();
  for (; frame < warm_up + steady; ++frame) {
    if (c.step) c.step(renderer, frame);
    renderer.render_image(size);
  }
  return compiles() - before;
}

TEST_F(SteadyFramesTest, TheCounterSeesTheDriverCompile) {
  VERSOR_REQUIRE_COUNTER();
  // A Renderer's first frame makes its pipelines: the driver compiles their shaders.
  const uint64_t before = compiles();
  Renderer renderer(adopted_device());
  renderer.render_image({64, 36});
  EXPECT_GT(compiles(), before + 4) << "the first frame compiled (almost) nothing";
}

TEST_F(SteadyFramesTest, NoShaderIsCompiledAfterTheFirstFrames) {
  VERSOR_REQUIRE_COUNTER();
  const auto cesium = test::asset_model("CesiumMan/CesiumMan.glb");
  const auto morph = test::asset_model("AnimatedMorphCube/AnimatedMorphCube.gltf");
  const auto helmet = test::asset_model("FlightHelmet/FlightHelmet.gltf");
  const auto modes = test::asset_model("MeshPrimitiveModes/MeshPrimitiveModes.gltf");
  for (const auto& file : {cesium, morph, helmet, modes}) VERSOR_REQUIRE_MODEL(file);
  const auto animate = [](Renderer& r, int frame) { r.pose(0, 0.05f * float(frame)); };
  const Configuration configurations[] = {
      {"the default scene, default options"},
      {"deferred", [](RendererOptions& o) { o.lighting = render::LightingPath::deferred; }},
      {"the TBN reference", [](RendererOptions& o) { o.tangents = render::TangentPath::tbn; }},
      {"deferred TBN reference",
       [](RendererOptions& o) {
         o.lighting = render::LightingPath::deferred;
         o.tangents = render::TangentPath::tbn;
       }},
      {"float vertices",
       [](RendererOptions& o) { o.vertex_format = render::VertexFormat::float32; }},
      {"64 lights, forward", {}, [](Renderer& r) { r.set_scene(make_light_grid_scene(64)); }},
      {"256 lights, deferred",
       [](RendererOptions& o) { o.lighting = render::LightingPath::deferred; },
       [](Renderer& r) { r.set_scene(make_light_grid_scene(256)); }},
      {"CesiumMan walking (skinning)", {}, [&](Renderer& r) { r.load_scene(cesium); }, animate},
      {"CesiumMan walking, deferred",
       [](RendererOptions& o) { o.lighting = render::LightingPath::deferred; },
       [&](Renderer& r) { r.load_scene(cesium); }, animate},
      {"AnimatedMorphCube (morph targets)", {}, [&](Renderer& r) { r.load_scene(morph); }, animate},
      {"FlightHelmet", {}, [&](Renderer& r) { r.load_scene(helmet); }},
      {"points and lines", {}, [&](Renderer& r) { r.load_scene(modes); }},
      {"particles and fur on the torus",
       {},
       [](Renderer& r) {
         r.add_particles(1, ParticleSettings{});
         FurSettings fur;
         fur.strands = 2000;
         r.add_fur(1, fur);
       },
       [](Renderer& r, int frame) {
         r.advance_particles(0.05f * float(frame));
         r.advance_fur(0.05f * float(frame));
       }},
      {"a 24 x 24 grid from inside (culling and occlusion)",
       {},
       [&](Renderer& r) {
         Scene grid = make_grid_scene(load_scene_file(helmet), 24);
         view_grid_from_inside(grid);
         r.set_scene(std::move(grid));
       },
       [](Renderer& r, int frame) {
         Scene& s = r.scene();
         const quat turn = glm::angleAxis(0.02f * float(frame % 3), vec3(0.0f, 1.0f, 0.0f));
         s.camera.camera_to_world.rotation =
             glm::normalize(multiply(s.camera.camera_to_world.rotation, turn));
       }},
  };
  for (const Configuration& c : configurations) {
    SCOPED_TRACE(c.name);
    RendererOptions options;
    if (c.options) c.options(options);
    Renderer renderer(adopted_device(), options);
    if (c.load) c.load(renderer);
    EXPECT_EQ(steady_compiles(renderer, c, 3, 6), 0u)
        << c.name << ": the driver compiled shaders on steady frames";
  }
}

int steady_frame_count() {
  const char* env = std::getenv("VERSOR_STEADY_FRAMES");
  return env != nullptr ? std::max(40, std::atoi(env)) : 2000;
}

// Resident memory can only be judged without AddressSanitizer's quarantine of freed memory.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kJudgeResident = false;
#else
constexpr bool kJudgeResident = true;
#endif

TEST_F(SteadyFramesTest, MemoryStaysFlatOverFramesReloadsAndSizeChanges) {
  VERSOR_REQUIRE_COUNTER();
  const auto cesium = test::asset_model("CesiumMan/CesiumMan.glb");
  VERSOR_REQUIRE_MODEL(cesium);
  // Default options, as an embedding program gets them, on a device of its own with the
  // validation layer's standard checks: its CTest entry sets VERSOR_VALIDATION=on, since
  // synchronization validation (which the suite's device has) keeps a record of every frame's
  // command buffer after its pool is gone: about 10 KiB a frame, 16 MiB over 1,500 frames
  // (docs/robustness.md, "Resident memory over long runs").
  RendererOptions options;
  options.validation = true;
  Renderer renderer(options);
  const VkExtent2D sizes[] = {{1, 1}, {64, 36}, {97, 61}, {160, 90}, {256, 144}};
  const int frames = steady_frame_count();
  // Memory is compared between two frames that draw the same scene at the same size and the
  // same number of frames after its load (scenes change every 20 frames, sizes every 3, so the
  // pattern repeats every 120): the warm frame is the last such frame before a quarter of the run.
  constexpr int kPattern = 120;
  const int warm_up = frames - 1 - kPattern * ((frames - 1 - frames / 4) / kPattern);
  size_t warm_resident = 0;
  uint64_t steady_frame_compiles = 0;  // in frames other than the first two after a reload
  for (int frame = 0; frame < frames; ++frame) {
    // Every 20 frames another scene: a file, or the built-in scene again.
    if (frame % 20 == 0) {
      if ((frame / 20) % 2 == 0)
        renderer.load_scene(cesium);
      else
        renderer.set_scene(make_default_scene());
    }
    if (!renderer.scene().animations.empty()) renderer.pose(0, 0.04f * float(frame));
    const uint64_t before = compiles();
    renderer.render_image(sizes[(frame / 3) % std::size(sizes)]);
    if (frame % 20 >= 2) steady_frame_compiles += compiles() - before;
    if (frame == warm_up) warm_resident = cli::resident_bytes();
  }
  const size_t resident = cli::resident_bytes();
  const double growth = cli::mebibytes(resident) - cli::mebibytes(warm_resident);
  std::printf("resident memory: %.1f MiB after frame %d, %.1f MiB after frame %d (%+.1f MiB)\n",
              cli::mebibytes(warm_resident), warm_up + 1, cli::mebibytes(resident), frames, growth);
  if (kJudgeResident) {
    EXPECT_LT(growth, 16.0) << "resident memory grew over steady frames";
  }
  const gpu::ValidationLog& log = renderer.context().validation_log();
  EXPECT_EQ(log.count(), 0u) << "validation messages";
  for (const std::string& m : log.messages()) ADD_FAILURE() << m;
  // A new scene makes its pipelines at its first frame; a new size makes only targets.
  EXPECT_EQ(steady_frame_compiles, 0u) << "shaders compiled in frames after a scene's first two";
}

}  // namespace
}  // namespace versor
