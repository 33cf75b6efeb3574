// POINTS and LINES primitives (MeshPrimitiveModes): every point, and the middle of every segment,
// lands on a drawn pixel where a GLM view-projection matrix (an independent oracle) projects it,
// in all four pipelines; without the points and lines those pixels show the background. The
// triangle modes of the same file are drawn as before.
#include <gtest/gtest.h>

#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "assets.h"
#include "coverage.h"
#include "gpu_test.h"
#include "pipelines.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using PointsLinesTest = test::GpuTest;

constexpr VkExtent2D kSize{320, 240};

bool drawn(const gpu::RgbaImage& image, int x, int y) {
  gpu::RgbaImage one;
  one.width = one.height = 1;
  one.pixels.assign(image.pixel(uint32_t(x), uint32_t(y)),
                    image.pixel(uint32_t(x), uint32_t(y)) + 4);
  return test::covered_fraction(one) > 0.5;
}

TEST_F(PointsLinesTest, EveryPointAndSegmentIsDrawnWhereAMatrixProjectsIt) {
  const auto file = test::asset_model("MeshPrimitiveModes/MeshPrimitiveModes.gltf");
  VERSOR_REQUIRE_MODEL(file);
  ImportReport report;
  Scene scene = test::load_framed(file, {}, &report);
  ASSERT_EQ(scene.points_and_lines.size(), 4u);  // POINTS, LINES, LINE_LOOP, LINE_STRIP
  EXPECT_EQ(scene.instances.size(), 3u);         // TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN
  // The oracle: the camera's and the nodes' spatials as GLM matrices, glm::perspective for the
  // projection (y flipped for Vulkan's image rows).
  const float aspect = float(kSize.width) / float(kSize.height);
  const Spatial& eye = scene.camera.camera_to_world;
  const glm::mat4 view =
      glm::inverse(glm::translate(glm::mat4(1.0f), eye.position) * glm::mat4_cast(eye.rotation));
  const glm::mat4 projection =
      glm::perspective(scene.camera.fov_y, aspect, scene.camera.near_plane, 1000.0f);
  std::vector<glm::ivec2> samples;  // pixels every pipeline must draw
  for (const PointsOrLines& p : scene.points_and_lines) {
    const glm::mat4 model = glm::translate(glm::mat4(1.0f), p.node_to_world.position) *
                            glm::mat4_cast(p.node_to_world.rotation) *
                            glm::scale(glm::mat4(1.0f), vec3(p.node_to_world.scale));
    const size_t step = p.kind == PrimitiveKind::points ? 1 : 2;
    for (size_t i = 0; i + step - 1 < p.indices.size(); i += step) {
      vec3 at = p.positions[p.indices[i]];
      if (step == 2) at = 0.5f * (at + p.positions[p.indices[i + 1]]);
      const glm::vec4 clip = projection * view * model * glm::vec4(at, 1.0f);
      samples.push_back(glm::ivec2(int((clip.x / clip.w * 0.5f + 0.5f) * float(kSize.width)),
                                   int((0.5f - clip.y / clip.w * 0.5f) * float(kSize.height))));
    }
  }
  ASSERT_GT(samples.size(), 20u);
  Scene without = scene;
  without.points_and_lines.clear();
  OffscreenRenderer renderer(context(), kSize);
  GpuScene gpu(context(), scene), gpu_without(context(), without);
  for (const auto& [tangents, lighting] : test::kAllPipelines) {
    const auto image = renderer.render(gpu, scene, nullptr, tangents, lighting);
    const auto bare = renderer.render(gpu_without, without, nullptr, tangents, lighting);
    size_t hit = 0, hit_without = 0;
    for (const glm::ivec2& s : samples) {
      // Within one pixel: rasterization rules put a 1-pixel line on one side of the exact spot.
      bool found = false, found_without = false;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          found = found || drawn(image, s.x + dx, s.y + dy);
          found_without = found_without || drawn(bare, s.x + dx, s.y + dy);
        }
      }
      hit += found;
      hit_without += found_without;
    }
    std::printf("%s %s: %zu of %zu point and segment samples drawn; without them %zu\n",
                tangents == TangentPath::quat ? "quat" : "tbn",
                lighting == LightingPath::forward ? "forward" : "deferred", hit, samples.size(),
                hit_without);
    EXPECT_EQ(hit, samples.size());
    EXPECT_EQ(hit_without, 0u);
  }
}

}  // namespace
}  // namespace versor::render
