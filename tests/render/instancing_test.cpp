// EXT_mesh_gpu_instancing: SimpleInstancing's 125 copies of a cube, drawn by one instanced draw,
// against the same copies as 125 separate instances (the plain path, an independent oracle for the
// instanced one) in all four pipelines; without the copies the picture changes.
#include <gtest/gtest.h>

#include <cstdio>

#include "assets.h"
#include "coverage.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "pipelines.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using InstancingTest = test::GpuTest;

TEST_F(InstancingTest, OneInstancedDrawMatchesSeparateInstances) {
  const auto file = test::asset_model("SimpleInstancing/SimpleInstancing.gltf");
  VERSOR_REQUIRE_MODEL(file);
  ImportReport report;
  Scene instanced = test::load_framed(file, {}, &report);
  ASSERT_EQ(instanced.instances.size(), 1u);
  const Instance& cubes = instanced.instances[0];
  // The file's TRANSLATION accessor: 125 copies with min (0, 0, 0) and max (10, 10, 10); the
  // node has no transform of its own.
  ASSERT_EQ(cubes.copies.size(), 125u);
  vec3 lo(1e9f), hi(-1e9f);
  for (size_t k = 0; k < cubes.copy_count(); ++k) {
    lo = glm::min(lo, cubes.copy_to_world(k).position);
    hi = glm::max(hi, cubes.copy_to_world(k).position);
  }
  EXPECT_NEAR(glm::length(lo - vec3(0.0f)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(hi - vec3(10.0f)), 0.0f, 1e-5f);
  std::printf("copies with non-uniform scale, approximated: %zu report entries\n",
              report.transforms.size());

  Scene separate = instanced;
  separate.instances.clear();
  for (size_t k = 0; k < cubes.copy_count(); ++k) {
    Instance one = cubes;
    one.copies.clear();
    one.node_to_world = cubes.copy_to_world(k);
    separate.instances.push_back(one);
  }
  Scene single = instanced;
  single.instances[0].copies.clear();  // the feature removed: one cube at the node

  OffscreenRenderer renderer(context(), {320, 240});
  GpuScene instanced_gpu(context(), instanced), separate_gpu(context(), separate),
      single_gpu(context(), single);
  ASSERT_EQ(instanced_gpu.draws().size(), 1u);
  EXPECT_EQ(instanced_gpu.draws()[0].instance_count, 125u);
  const image_metric::Tolerance exact{1, 0.0};
  for (const auto& [tangents, lighting] : test::kAllPipelines) {
    const auto a = renderer.render(instanced_gpu, instanced, nullptr, tangents, lighting);
    const auto b = renderer.render(separate_gpu, separate, nullptr, tangents, lighting);
    const auto c = renderer.render(single_gpu, single, nullptr, tangents, lighting);
    const auto same = image_metric::compare(b, a, exact);
    const auto removed = image_metric::compare(a, c, exact);
    std::printf("%s %s: instanced vs separate %s; without the copies %s\n",
                tangents == TangentPath::quat ? "quat" : "tbn",
                lighting == LightingPath::forward ? "forward" : "deferred",
                same.summary(exact).c_str(), removed.summary(exact).c_str());
    EXPECT_GT(test::covered_fraction(a), 0.1);
    EXPECT_TRUE(same.passed);
    EXPECT_GT(removed.failing_fraction, 0.05);
  }
}

}  // namespace
}  // namespace versor::render
