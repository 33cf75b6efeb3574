// The deferred pipeline against the forward pipeline, an independent rendering of the same scene
// (per-vertex or per-fragment tangent-space lighting, no G-buffer, no tile culling): the pictures
// must agree within the agreement threshold on every model, in both tangent-frame variants, with
// many lights (the forward pass loops over every light, so a light the tile culling wrongly drops
// shows), and at sizes that are not whole tiles. And the hemisphere evidence: the G-buffer's
// interpolated quaternions are right only after the hemisphere preprocessing.
#include <gtest/gtest.h>

#include <optional>

#include <utility>

#include <cstdio>
#include <filesystem>
#include <random>

#include "agreement.h"
#include "assets.h"
#include "coverage.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "versor/error.h"
#include "versor/geometry/hemisphere.h"
#include "versor/gpu/image_file.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using DeferredTest = test::GpuTest;

struct Frame {
  TangentPath tangents;
  LightingPath path;
};

image_metric::Comparison compare(gpu::Context& context, const Scene& scene_a, Frame a,
                                 const Scene& scene_b, Frame b, VkExtent2D size = {320, 240},
                                 const char* save_as = nullptr) {
  OffscreenRenderer renderer(context, size);
  // The reference pipeline reads float streams only; one upload serves both frames of a scene.
  const auto options = [](Frame f) {
    return f.tangents == TangentPath::tbn ? GpuSceneOptions{VertexFormat::float32, true}
                                      : GpuSceneOptions{};
  };
  GpuScene gpu_a(context, scene_a, nullptr, options(a));
  std::optional<GpuScene> own_b;
  if (&scene_a != &scene_b || a.tangents != b.tangents)
    own_b.emplace(context, scene_b, nullptr, options(b));
  GpuScene& gpu_b = own_b ? *own_b : gpu_a;
  const gpu::RgbaImage image_a = renderer.render(gpu_a, scene_a, nullptr, a.tangents, a.path);
  const gpu::RgbaImage image_b = renderer.render(gpu_b, scene_b, nullptr, b.tangents, b.path);
  EXPECT_GT(test::covered_fraction(image_a), test::kMinimumCoverage) << scene_a.name << ": blank";
  EXPECT_GT(test::covered_fraction(image_b), test::kMinimumCoverage) << scene_b.name << ": blank";
  if (save_as) {
    // For the documentation (docs/images/hemisphere_*.png are copies of these).
    const std::filesystem::path dir = std::filesystem::path(VERSOR_TEST_OUTPUT_DIR) / "deferred";
    std::filesystem::create_directories(dir);
    gpu::write_png(dir / (std::string(save_as) + ".png"), image_b);
    gpu::write_png(dir / (std::string(save_as) + "_diff.png"),
                   image_metric::difference_image(image_a, image_b, test::kAgreement));
  }
  return image_metric::compare(image_a, image_b, test::kAgreement);
}

constexpr Frame kForwardQuat{TangentPath::quat, LightingPath::forward};
constexpr Frame kForwardTbn{TangentPath::tbn, LightingPath::forward};
constexpr Frame kDeferredQuat{TangentPath::quat, LightingPath::deferred};
constexpr Frame kDeferredTbn{TangentPath::tbn, LightingPath::deferred};

// `file` as the agreement tests draw it, with or without the hemisphere preprocessing.
Scene load(const std::filesystem::path& file, bool hemisphere = true) {
  ImportOptions options = test::images_left_encoded();
  options.hemisphere = hemisphere;
  return test::load_framed(file, options);
}

// Forward against deferred, in both tangent paths, from one upload of the scene through
// `renderer` (made once for many scenes: its pipelines are what costs most to make).
void expect_agreement(gpu::Context& context, OffscreenRenderer& renderer, const std::string& name,
                      const Scene& scene) {
  GpuScene gpu(context, scene);
  const auto render = [&](Frame f) {
    gpu::RgbaImage image = renderer.render(gpu, scene, nullptr, f.tangents, f.path);
    EXPECT_GT(test::covered_fraction(image), test::kMinimumCoverage) << name << ": blank";
    return image;
  };
  const auto quat =
      image_metric::compare(render(kForwardQuat), render(kDeferredQuat), test::kAgreement);
  const auto tbn =
      image_metric::compare(render(kForwardTbn), render(kDeferredTbn), test::kAgreement);
  std::printf("%-28s deferred vs forward: quat %s\n%-28s                      tbn  %s\n",
              name.c_str(), quat.summary(test::kAgreement).c_str(), "",
              tbn.summary(test::kAgreement).c_str());
  EXPECT_TRUE(quat.passed) << name << " quat: " << quat.summary(test::kAgreement);
  EXPECT_TRUE(tbn.passed) << name << " tbn: " << tbn.summary(test::kAgreement);
}

void expect_agreement(gpu::Context& context, const std::string& name, const Scene& scene,
                      VkExtent2D size = {320, 240}) {
  OffscreenRenderer renderer(context, size);
  expect_agreement(context, renderer, name, scene);
}

TEST_F(DeferredTest, AgreesWithForwardOnTheDefaultScene) {
  expect_agreement(context(), "default scene", make_default_scene());
}

TEST_F(DeferredTest, AgreesWithForwardOnEverySharedModel) {
  const auto models = test::drawable_asset_models();
  VERSOR_REQUIRE_MODELS(models);
  OffscreenRenderer renderer(context(), {320, 240});
  for (const auto& file : models)
    expect_agreement(context(), renderer, file.filename().string(), load(file));
}

// The forward pass shades every pixel with every light; the deferred one only with its tile's
// list. Agreement with 64 and 256 lights means the culling keeps every light that reaches a pixel.
TEST_F(DeferredTest, TileCullingKeepsEveryLightThatReachesAPixel) {
  for (uint32_t lights : {64u, 256u}) {
    expect_agreement(context(), "lights" + std::to_string(lights), make_light_grid_scene(lights));
  }
}

// Sizes that are not whole tiles, and a tall one: the last row and column of tiles are partial.
TEST_F(DeferredTest, AgreesAtSizesThatAreNotWholeTiles) {
  const Scene scene = make_light_grid_scene(64);
  for (VkExtent2D size : {VkExtent2D{37, 23}, VkExtent2D{101, 257}, VkExtent2D{1, 1}}) {
    const auto c = compare(context(), scene, kForwardQuat, scene, kDeferredQuat, size);
    EXPECT_TRUE(c.passed) << size.width << "x" << size.height << ": "
                          << c.summary(test::kAgreement);
  }
}

// Bytes per texel of the formats a G-buffer may use, written out here from the Vulkan spec's
// format table, so that the count below follows the formats the G-buffer really makes.
uint32_t texel_bytes(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
    case VK_FORMAT_D32_SFLOAT:
      return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32_UINT:
      return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
    case VK_FORMAT_R32G32B32A32_UINT:
      return 16;
    default:
      ADD_FAILURE() << "a G-buffer format this test does not know: " << format;
      return 0;
  }
}

TEST_F(DeferredTest, GBufferBytesPerPixel) {
  // Depth + orientation + base colour + surface + layers against depth + normal + tangent + base
  // colour + surface + layers: the claim is 32 bytes against 36 for the same information (16 of
  // them the material extensions' layers, docs/materials.md), and it must hold for the formats the
  // targets are made of. The G-buffer pass also writes the lit target (emissive light), the
  // lighting pass's output, which is not stored information.
  for (auto [tangents, claimed] :
       {std::pair{TangentPath::quat, 32u}, std::pair{TangentPath::tbn, 36u}}) {
    uint32_t bytes = texel_bytes(ForwardPass::kDepthFormat);
    uint32_t lit_targets = 0;
    for (VkFormat f : GBuffer::target_formats(tangents)) {
      if (f == GBuffer::kLitFormat) {
        ++lit_targets;
        continue;
      }
      bytes += texel_bytes(f);
    }
    EXPECT_EQ(lit_targets, 1u) << to_string(tangents);
    EXPECT_EQ(bytes, claimed) << to_string(tangents);
    EXPECT_EQ(GBuffer::bytes_per_pixel(tangents), bytes) << to_string(tangents);
    uint32_t described = 0;
    for (const GBuffer::StoredTarget& t : GBuffer::stored_targets(tangents)) {
      EXPECT_EQ(t.bytes, texel_bytes(t.format)) << t.name;
      described += t.bytes;
    }
    EXPECT_EQ(described, bytes) << to_string(tangents);
  }
}

TEST_F(DeferredTest, ATargetWithoutGBufferIsRefusedWithAMessage) {
  const Scene scene = make_default_scene();
  GpuScene gpu_scene(context(), scene);
  ScenePasses passes(context(), OffscreenRenderer::kColorFormat);
  try {
    passes.record(VK_NULL_HANDLE, gpu_scene, FrameTargets{}, TangentPath::quat,
                  LightingPath::deferred);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("G-buffer"), std::string::npos) << e.what();
  }
}

// q and -q are the same frame, so a mesh may carry either sign at each vertex; the forward pass
// (light vectors rotated per vertex) does not care. The G-buffer pass interpolates the quaternions
// themselves: across a triangle whose corners lie in opposite 4D hemispheres the blend passes
// near zero and the normal turns wildly. The hemisphere preprocessing (Algorithm 2.2) removes such
// triangles, after which the deferred picture agrees with the forward one again.
Scene with_random_signs(Scene scene) {
  std::mt19937 random(7);
  for (Mesh& mesh : scene.meshes) {
    for (TangentFrame& frame : mesh.tangent_frames) {
      if (random() & 1u) frame.rotation = -frame.rotation;
    }
  }
  return scene;
}

size_t marked_triangles(const Scene& scene) {
  size_t marked = 0;
  for (const Mesh& mesh : scene.meshes) {
    for (size_t t = 0; t < mesh.triangle_count(); ++t) marked += negative_pairs(mesh, t) > 0;
  }
  return marked;
}

// Keeps the triangles with (marked) or without (!marked) a negative pair of corner quaternions.
Scene keep_triangles(Scene scene, bool marked) {
  for (Mesh& mesh : scene.meshes) {
    std::vector<uint32_t> kept;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      if ((negative_pairs(mesh, t) > 0) != marked) continue;
      kept.insert(kept.end(), mesh.indices.begin() + long(3 * t),
                  mesh.indices.begin() + long(3 * t + 3));
    }
    mesh.indices = std::move(kept);
  }
  // Meshes left without triangles go, with their instances.
  std::vector<Mesh> meshes;
  std::vector<int64_t> new_index(scene.meshes.size(), -1);
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    if (scene.meshes[m].indices.empty()) continue;
    new_index[m] = int64_t(meshes.size());
    meshes.push_back(std::move(scene.meshes[m]));
  }
  std::erase_if(scene.instances, [&](const Instance& i) { return new_index[i.mesh] < 0; });
  for (Instance& i : scene.instances) i.mesh = uint32_t(new_index[i.mesh]);
  scene.meshes = std::move(meshes);
  return scene;
}

TEST_F(DeferredTest, InterpolatedQuaternionsNeedTheHemispherePreprocessing) {
  // Without the rig's shadow: the forward pass's shadow lookups offset along the normal of the
  // interpolated frame, so that with shadows forward needs the preprocessing too, and could
  // not be the sign-blind oracle below.
  Scene scene = make_default_scene();
  scene.light.casts_shadows = false;
  ASSERT_EQ(marked_triangles(scene), 0u);  // the procedural meshes come consistent
  const Scene scrambled = with_random_signs(scene);
  Scene fixed = scrambled;
  for (Mesh& mesh : fixed.meshes) make_hemisphere_consistent(mesh);
  std::printf("marked triangles: %zu before the preprocessing, %zu after\n",
              marked_triangles(scrambled), marked_triangles(fixed));
  EXPECT_GT(marked_triangles(scrambled), 0u);
  EXPECT_EQ(marked_triangles(fixed), 0u);

  // The forward picture does not change with the signs: the oracle.
  const auto forward = compare(context(), scene, kForwardQuat, scrambled, kForwardQuat);
  EXPECT_EQ(forward.max_difference, 0u) << forward.summary(test::kAgreement);

  const auto without = compare(context(), scene, kForwardQuat, scrambled, kDeferredQuat, {320, 240},
                               "hemisphere_without");
  const auto with =
      compare(context(), scene, kForwardQuat, fixed, kDeferredQuat, {320, 240}, "hemisphere_with");
  std::printf("deferred without the preprocessing: %s\ndeferred with it: %s\n",
              without.summary(test::kAgreement).c_str(), with.summary(test::kAgreement).c_str());
  EXPECT_FALSE(without.passed);
  EXPECT_GT(without.failing_fraction, 10 * test::kAgreement.max_failing_fraction);
  EXPECT_TRUE(with.passed) << with.summary(test::kAgreement);
}

// The wrong pixels are those of the marked triangles: drawn alone, the unmarked triangles agree
// even without the preprocessing, and the marked ones do not.
TEST_F(DeferredTest, TheErrorLiesOnTheMarkedTriangles) {
  const Scene scrambled = with_random_signs(make_default_scene());
  const Scene unmarked = keep_triangles(scrambled, false), marked = keep_triangles(scrambled, true);
  const auto u = compare(context(), unmarked, kForwardQuat, unmarked, kDeferredQuat);
  const auto m = compare(context(), marked, kForwardQuat, marked, kDeferredQuat);
  std::printf("unmarked triangles only: %s\nmarked triangles only: %s\n",
              u.summary(test::kAgreement).c_str(), m.summary(test::kAgreement).c_str());
  EXPECT_TRUE(u.passed) << u.summary(test::kAgreement);
  EXPECT_FALSE(m.passed);
}

// The same on a real model, as the importer gives it: without the preprocessing some of
// CesiumMan's triangles have corners in opposite hemispheres and the deferred picture fails.
TEST_F(DeferredTest, ARealModelNeedsThePreprocessingToo) {
  const auto file = test::asset_model("CesiumMan/CesiumMan.glb");
  VERSOR_REQUIRE_MODEL(file);
  const Scene raw = load(file, false), processed = load(file, true);
  std::printf("CesiumMan marked triangles: %zu as imported, %zu preprocessed\n",
              marked_triangles(raw), marked_triangles(processed));
  const auto without = compare(context(), raw, kForwardQuat, raw, kDeferredQuat, {400, 300});
  const auto with =
      compare(context(), processed, kForwardQuat, processed, kDeferredQuat, {400, 300});
  std::printf("CesiumMan deferred without: %s\n          with: %s\n",
              without.summary(test::kAgreement).c_str(), with.summary(test::kAgreement).c_str());
  EXPECT_FALSE(without.passed);
  EXPECT_TRUE(with.passed) << with.summary(test::kAgreement);
}

}  // namespace
}  // namespace versor::render
