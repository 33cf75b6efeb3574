// glTF cameras and scenes: the Cameras model's orthographic camera draws parallel edges where its
// perspective camera, at the same place, draws a trapezoid, with the square's corners where a
// GLM orthographic matrix (an independent oracle) puts them, in all four pipelines; MultipleScenes
// draws each of its scenes by choice, the file's default scene without one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "assets.h"
#include "coverage.h"
#include "gpu_test.h"
#include "pipelines.h"
#include "versor/error.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/renderer.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using CamerasScenesTest = test::GpuTest;

constexpr VkExtent2D kSize{320, 240};

// The covered pixels' extent in each row: first and last covered column, or (-1, -1).
struct RowSpan {
  int first = -1, last = -1;
};
std::vector<RowSpan> covered_rows(const gpu::RgbaImage& image) {
  std::vector<RowSpan> rows(image.height);
  for (uint32_t y = 0; y < image.height; ++y) {
    for (uint32_t x = 0; x < image.width; ++x) {
      gpu::RgbaImage one;
      one.width = one.height = 1;
      one.pixels.assign(image.pixel(x, y), image.pixel(x, y) + 4);
      if (test::covered_fraction(one) > 0.5) {
        if (rows[y].first < 0) rows[y].first = int(x);
        rows[y].last = int(x);
      }
    }
  }
  return rows;
}

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
Box covered_box(const std::vector<RowSpan>& rows) {
  Box b;
  for (size_t y = 0; y < rows.size(); ++y) {
    if (rows[y].first < 0) continue;
    b.x0 = std::min(b.x0, rows[y].first);
    b.x1 = std::max(b.x1, rows[y].last);
    b.y0 = std::min(b.y0, int(y));
    b.y1 = std::max(b.y1, int(y));
  }
  return b;
}

TEST_F(CamerasScenesTest, OrthographicCameraDrawsWhereAnOrthographicMatrixPutsTheSquare) {
  const auto file = test::asset_model("Cameras/Cameras.gltf");
  VERSOR_REQUIRE_MODEL(file);
  Scene scene = import_gltf(file);
  ASSERT_EQ(scene.cameras.size(), 2u);
  ASSERT_TRUE(scene.cameras[1].camera.orthographic);
  ASSERT_FALSE(scene.cameras[0].camera.orthographic);
  // The oracle, from the file's numbers: the unit square (0..1 in x and y) turned by the node's
  // rotation, seen from (0.5, 0.5, 3) through glm::ortho with ymag 1 and the image's aspect.
  const glm::mat4 model = glm::mat4_cast(glm::quat(0.92375f, -0.383f, 0.0f, 0.0f) /
                                         glm::length(glm::vec4(-0.383f, 0, 0, 0.92375f)));
  const glm::mat4 view = glm::translate(glm::mat4(1.0f), glm::vec3(-0.5f, -0.5f, -3.0f));
  const float aspect = float(kSize.width) / float(kSize.height);
  const glm::mat4 projection = glm::ortho(-aspect, aspect, -1.0f, 1.0f, 0.01f, 100.0f);
  float px0 = 1e9f, px1 = -1e9f, py0 = 1e9f, py1 = -1e9f;
  for (const glm::vec3 corner :
       {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(1, 1, 0)}) {
    const glm::vec4 clip = projection * view * model * glm::vec4(corner, 1.0f);
    const float x = (clip.x / clip.w * 0.5f + 0.5f) * float(kSize.width);
    const float y = (0.5f - clip.y / clip.w * 0.5f) * float(kSize.height);  // image rows go down
    px0 = std::min(px0, x), px1 = std::max(px1, x), py0 = std::min(py0, y), py1 = std::max(py1, y);
  }
  OffscreenRenderer renderer(context(), kSize);
  for (const auto& [tangents, lighting] : test::kAllPipelines) {
    const std::string name = std::string(tangents == TangentPath::quat ? "quat" : "tbn") +
                             (lighting == LightingPath::forward ? " forward" : " deferred");
    for (size_t camera : {size_t(0), size_t(1)}) {
      use_scene_camera(scene, camera);
      GpuScene gpu(context(), scene);
      const auto image = renderer.render(gpu, scene, nullptr, tangents, lighting);
      const auto rows = covered_rows(image);
      const Box box = covered_box(rows);
      ASSERT_GE(box.x1, 0) << name << " camera " << camera << ": nothing drawn";
      const int top = rows[size_t(box.y0 + 2)].last - rows[size_t(box.y0 + 2)].first;
      const int bottom = rows[size_t(box.y1 - 2)].last - rows[size_t(box.y1 - 2)].first;
      std::printf("%-16s camera %zu: box x %d..%d y %d..%d, width near the top %d, bottom %d\n",
                  name.c_str(), camera, box.x0, box.x1, box.y0, box.y1, top, bottom);
      if (camera == 1) {
        EXPECT_LE(std::abs(top - bottom), 1) << name << ": orthographic edges are parallel";
        EXPECT_NEAR(box.x0, px0, 1.0) << name;
        EXPECT_NEAR(box.x1 + 1, px1, 1.0) << name;
        EXPECT_NEAR(box.y0, py0, 1.0) << name;
        EXPECT_NEAR(box.y1 + 1, py1, 1.0) << name;
      } else {
        // The same place in perspective: the far (top) edge is shorter.
        EXPECT_GT(bottom - top, 8) << name << ": perspective foreshortens";
      }
    }
  }
}

TEST_F(CamerasScenesTest, EveryScenesOfAFileCanBeChosen) {
  const auto file = test::asset_model("MultipleScenes/MultipleScenes.gltf");
  VERSOR_REQUIRE_MODEL(file);
  // Scene 0 holds node 0 (a triangle), scene 1, the file's default, node 1 (a square).
  ImportOptions options;
  const Scene by_default = import_gltf(file, options);
  options.gltf_scene = 0;
  const Scene first = import_gltf(file, options);
  options.gltf_scene = 1;
  const Scene second = import_gltf(file, options);
  ASSERT_EQ(first.instances.size(), 1u);
  ASSERT_EQ(second.instances.size(), 1u);
  EXPECT_EQ(first.nodes[size_t(first.instances[0].node)].name, "node 0");
  EXPECT_EQ(second.nodes[size_t(second.instances[0].node)].name, "node 1");
  EXPECT_EQ(by_default.nodes[size_t(by_default.instances[0].node)].name, "node 1");
  options.gltf_scene = 2;
  try {
    import_gltf(file, options);
    ADD_FAILURE() << "scene 2 of 2 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has 2 scene(s); there is no scene 2"), std::string::npos)
        << e.what();
  }
  // Through the embedding API: the two scenes draw different pictures, the default the second's.
  Renderer renderer(adopted_device());
  std::vector<gpu::RgbaImage> images;
  for (int choice : {0, 1, -1}) {
    renderer.load_scene(file, SceneChoice{choice, -1});
    images.push_back(renderer.render_image(kSize));
    EXPECT_GT(test::covered_fraction(images.back()), test::kMinimumCoverage) << choice;
  }
  EXPECT_NE(images[0].pixels, images[1].pixels);
  EXPECT_EQ(images[1].pixels, images[2].pixels);
  // A camera the file does not have is refused, naming the file; the scene stays.
  try {
    renderer.load_scene(file, SceneChoice{-1, 3});
    ADD_FAILURE() << "camera 3 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(renderer.render_image(kSize).pixels, images[2].pixels);
}

}  // namespace
}  // namespace versor::render
