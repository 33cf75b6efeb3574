// The compact vertex stream against the float one: every shared model drawn by the quaternion
// pipeline, forward and deferred, from each format. The compact stream moves positions by at
// most half a step of 1/65535 of the mesh's extent, UVs likewise, frames by at most 0.15 degrees
// (geometry/compact_vertices_test.cpp, scene/compact_vertices_models_test.cpp): the pictures must
// agree within the same threshold as the quaternion and reference pipelines do.
#include <gtest/gtest.h>

#include <cstdio>

#include "agreement.h"
#include "assets.h"
#include "coverage.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using VertexFormatTest = test::GpuTest;

struct FormatComparison {
  image_metric::Comparison forward, deferred;
};

FormatComparison compare_formats(gpu::Context& context, const Scene& scene) {
  OffscreenRenderer renderer(context, {320, 240});
  GpuScene compact(context, scene, nullptr, GpuSceneOptions{VertexFormat::compact});
  GpuScene float32(context, scene, nullptr, GpuSceneOptions{VertexFormat::float32});
  // Skinning and morphing read the compact stream too: every scene saves.
  EXPECT_LT(compact.vertex_bytes(), float32.vertex_bytes()) << scene.name;
  FormatComparison out;
  for (const LightingPath path : {LightingPath::forward, LightingPath::deferred}) {
    const gpu::RgbaImage a = renderer.render(compact, scene, nullptr, TangentPath::quat, path);
    const gpu::RgbaImage b = renderer.render(float32, scene, nullptr, TangentPath::quat, path);
    EXPECT_GT(test::covered_fraction(a), test::kMinimumCoverage) << scene.name << ": blank";
    (path == LightingPath::forward ? out.forward : out.deferred) =
        image_metric::compare(b, a, test::kAgreement);
  }
  return out;
}

TEST_F(VertexFormatTest, CompactAndFloatAgreeOnTheDefaultScene) {
  const auto c = compare_formats(context(), make_default_scene());
  std::printf("default scene compact vs float: forward %s; deferred %s\n",
              c.forward.summary(test::kAgreement).c_str(),
              c.deferred.summary(test::kAgreement).c_str());
  EXPECT_TRUE(c.forward.passed) << c.forward.summary(test::kAgreement);
  EXPECT_TRUE(c.deferred.passed) << c.deferred.summary(test::kAgreement);
}

TEST_F(VertexFormatTest, CompactAndFloatAgreeOnEverySharedModel) {
  const auto models = test::drawable_asset_models();
  VERSOR_REQUIRE_MODELS(models);
  for (const auto& file : models) {
    const Scene scene = test::load_framed(file, test::images_left_encoded());
    const auto c = compare_formats(context(), scene);
    std::printf("%-28s compact vs float: forward %s; deferred %s\n",
                file.filename().string().c_str(), c.forward.summary(test::kAgreement).c_str(),
                c.deferred.summary(test::kAgreement).c_str());
    EXPECT_TRUE(c.forward.passed) << file << ": " << c.forward.summary(test::kAgreement);
    EXPECT_TRUE(c.deferred.passed) << file << ": " << c.deferred.summary(test::kAgreement);
  }
}

// What the format saves on the device, and that the reference streams wait for the reference
// pipeline: a compact scene holds neither NORMAL/TANGENT nor float vertices for a static mesh
// until a TBN frame is drawn. (So the pictures compared above were drawn from the compact stream:
// there is no float stream to draw them from.)
TEST_F(VertexFormatTest, ReferenceStreamsAreUploadedOnlyWhenTheReferencePipelineDraws) {
  const Scene scene = make_default_scene();
  GpuScene gpu_scene(context(), scene);
  for (const GpuMesh& mesh : gpu_scene.meshes()) {
    EXPECT_EQ(mesh.buffer(VertexStream::reference_normal).handle(), VkBuffer(VK_NULL_HANDLE));
    EXPECT_EQ(mesh.buffer(VertexStream::position).handle(), VkBuffer(VK_NULL_HANDLE));
    EXPECT_EQ(mesh.index_type, VK_INDEX_TYPE_UINT16);
  }
  const VkDeviceSize compact_bytes = gpu_scene.vertex_bytes();
  size_t vertices = 0;
  for (const Mesh& mesh : scene.meshes) vertices += mesh.vertex_count();
  std::printf("default scene: %zu vertices, %.1f vertex bytes each on the device\n", vertices,
              double(compact_bytes) / double(vertices));
  EXPECT_EQ(compact_bytes, vertices * 16u);
  OffscreenRenderer renderer(context(), {64, 48});
  renderer.render(gpu_scene, scene, nullptr, TangentPath::quat);
  EXPECT_EQ(gpu_scene.vertex_bytes(), compact_bytes);
  renderer.render(gpu_scene, scene, nullptr, TangentPath::tbn);
  for (const GpuMesh& mesh : gpu_scene.meshes())
    EXPECT_NE(mesh.buffer(VertexStream::reference_normal).handle(), VkBuffer(VK_NULL_HANDLE));
  EXPECT_GT(gpu_scene.vertex_bytes(), compact_bytes);
}

}  // namespace
}  // namespace versor::render
