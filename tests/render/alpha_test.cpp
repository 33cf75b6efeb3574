// glTF alphaMode, checked against what the files and the definition say: AlphaBlendModeTest's
// cut-out panels are cut where their labels put the cutoff (.25, .50, .75 of the panel's height),
// its blended panel shows the wall through it as its alpha falls, and overlapping transparent
// planes blend back to front whatever order the scene lists them in. Every picture in both
// lighting paths and both tangent paths.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "assets.h"
#include "gpu_test.h"
#include "pipelines.h"
#include "srgb.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/gpu/image_file.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/camera.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using AlphaTest = test::GpuTest;

constexpr VkExtent2D kSize{480, 270};

uint32_t material_named(const Scene& scene, const std::string& name) {
  for (uint32_t i = 0; i < scene.materials.size(); ++i)
    if (scene.materials[i].name == name) return i;
  ADD_FAILURE() << "no material " << name;
  return 0;
}

bool same_pixel(const gpu::RgbaImage& a, const gpu::RgbaImage& b, uint32_t x, uint32_t y) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])) > 3) return false;
  return true;
}

struct Box {
  uint32_t x0 = UINT32_MAX, y0 = UINT32_MAX, x1 = 0, y1 = 0;
  bool empty() const { return x1 < x0; }
};

TEST_F(AlphaTest, CutoffPanelsAreCutWhereTheirLabelsSay) {
  const auto file = test::asset_model("AlphaBlendModeTest/AlphaBlendModeTest.gltf");
  VERSOR_REQUIRE_MODEL(file);
  Scene scene = test::load_framed(file);
  OffscreenRenderer renderer(context(), kSize);
  for (auto [name, cutoff] : {std::pair{"MatCutoff25", 0.25f}, std::pair{"MatCutoffDefault", 0.5f},
                              std::pair{"MatCutoff75", 0.75f}}) {
    const uint32_t m = material_named(scene, name);
    // The panel itself: the material made opaque and glowing magenta.
    Scene marked = scene;
    marked.materials[m].alpha_mode = AlphaMode::opaque;
    marked.materials[m].base_color = vec3(0.0f);
    marked.materials[m].base_color_texture.texture = -1;
    marked.materials[m].emissive = vec3(100.0f, 0.0f, 100.0f);
    // The same without the cut-out: alphaMode removed.
    Scene uncut = scene;
    uncut.materials[m].alpha_mode = AlphaMode::opaque;
    GpuScene gpu_marked(context(), marked), gpu_uncut(context(), uncut), gpu(context(), scene);
    for (auto [kind, path] : test::kAllPipelines) {
      const std::string where = std::string(name) + " " + to_string(kind) + " " + to_string(path);
      const auto panel = renderer.render(gpu_marked, marked, nullptr, kind, path);
      const auto without = renderer.render(gpu_uncut, uncut, nullptr, kind, path);
      const auto with = renderer.render(gpu, scene, nullptr, kind, path);
      Box box;
      for (uint32_t y = 0; y < kSize.height; ++y) {
        for (uint32_t x = 0; x < kSize.width; ++x) {
          const uint8_t* p = panel.pixel(x, y);
          if (p[0] == 255 && p[2] == 255 && p[1] < 200) {
            box.x0 = std::min(box.x0, x), box.x1 = std::max(box.x1, x);
            box.y0 = std::min(box.y0, y), box.y1 = std::max(box.y1, y);
          }
        }
      }
      ASSERT_FALSE(box.empty()) << where;
      // Down the panel's middle column: cut (the wall shows, unlike the uncut picture) from the
      // top to the cutoff, drawn below it. The cut ends where three rows in a row match.
      const uint32_t x = (box.x0 + box.x1) / 2;
      uint32_t last_cut = box.y0;
      while (last_cut + 3 <= box.y1 && !(same_pixel(with, without, x, last_cut + 1) &&
                                         same_pixel(with, without, x, last_cut + 2) &&
                                         same_pixel(with, without, x, last_cut + 3)))
        ++last_cut;
      ASSERT_FALSE(same_pixel(with, without, x, box.y0 + 1)) << where << ": the mask cuts nothing";
      const float fraction = float(last_cut - box.y0 + 1) / float(box.y1 - box.y0 + 1);
      std::printf("%-40s panel rows %u-%u, cut down to row %u: %.3f of its height (cutoff %.2f)\n",
                  where.c_str(), box.y0, box.y1, last_cut, double(fraction), double(cutoff));
      // Within three rows of the 46-row panel (the perspective and the pixel grid).
      EXPECT_NEAR(fraction, cutoff, 0.065f) << where;
      // Below the cut the panel is drawn as without the mask (but for texels that the mip chain
      // blends across the cutoff: at most a fifth of the rows).
      uint32_t same = 0, rows = 0;
      for (uint32_t y = last_cut + 2; y + 1 < box.y1; ++y, ++rows)
        same += same_pixel(with, without, x, y) ? 1 : 0;
      EXPECT_GE(same * 5, rows * 4) << where << ": " << same << " of " << rows << " rows";
    }
  }
}

TEST_F(AlphaTest, BlendedPanelShowsTheWallThroughItAsItsAlphaFalls) {
  const auto file = test::asset_model("AlphaBlendModeTest/AlphaBlendModeTest.gltf");
  VERSOR_REQUIRE_MODEL(file);
  Scene scene = test::load_framed(file);
  const uint32_t m = material_named(scene, "MatBlend");
  Scene opaque = scene, gone = scene;
  opaque.materials[m].alpha_mode = AlphaMode::opaque;  // the feature removed
  gone.materials[m].opacity = 0.0f;                    // fully transparent: the wall alone
  Scene marked = opaque;
  marked.materials[m].base_color = vec3(0.0f);
  marked.materials[m].base_color_texture.texture = -1;
  marked.materials[m].emissive = vec3(100.0f, 0.0f, 100.0f);
  OffscreenRenderer renderer(context(), kSize);
  GpuScene g(context(), scene), g_opaque(context(), opaque), g_gone(context(), gone),
      g_marked(context(), marked);
  for (auto [kind, path] : test::kAllPipelines) {
    const std::string where = to_string(kind) + " " + to_string(path);
    const auto with = renderer.render(g, scene, nullptr, kind, path);
    const auto solid = renderer.render(g_opaque, opaque, nullptr, kind, path);
    const auto wall = renderer.render(g_gone, gone, nullptr, kind, path);
    const auto panel = renderer.render(g_marked, marked, nullptr, kind, path);
    Box box;
    for (uint32_t y = 0; y < kSize.height; ++y)
      for (uint32_t x = 0; x < kSize.width; ++x)
        if (panel.pixel(x, y)[0] == 255 && panel.pixel(x, y)[2] == 255 &&
            panel.pixel(x, y)[1] < 200)
          box.x0 = std::min(box.x0, x), box.x1 = std::max(box.x1, x), box.y0 = std::min(box.y0, y),
          box.y1 = std::max(box.y1, y);
    ASSERT_FALSE(box.empty()) << where;
    // Per row of the panel's middle third, how far the picture lies from the wall towards the
    // opaque panel (0: the wall alone, 1: the panel alone), averaged over the row.
    const auto cover = [&](uint32_t y, double* contrast = nullptr) {
      double num = 0.0, den = 0.0;
      for (uint32_t x = box.x0 + (box.x1 - box.x0) / 3; x <= box.x1 - (box.x1 - box.x0) / 3; ++x) {
        for (int c = 0; c < 3; ++c) {
          const double a = wall.pixel(x, y)[c], b = solid.pixel(x, y)[c], p = with.pixel(x, y)[c];
          num += (p - a) * (b - a);
          den += (b - a) * (b - a);
        }
      }
      if (contrast) *contrast = den;
      return den > 0.0 ? num / den : 0.0;
    };
    // The rows where the panel stands out from the wall (its stand below it does not).
    std::vector<uint32_t> rows;
    for (uint32_t y = box.y0; y <= box.y1; ++y) {
      double contrast = 0.0;
      cover(y, &contrast);
      if (contrast > 1000.0) rows.push_back(y);
    }
    ASSERT_GT(rows.size(), 20u) << where;
    const size_t n = rows.size();
    const double top = cover(rows[n / 10]), middle = cover(rows[n / 2]),
                 bottom = cover(rows[n - 1 - n / 10]);
    std::printf(
        "%-18s blended panel covers the wall by %.2f near its top, %.2f in the middle, "
        "%.2f near its bottom\n",
        where.c_str(), top, middle, bottom);
    EXPECT_LT(top, middle) << where;
    EXPECT_LT(middle, bottom) << where;
    EXPECT_GT(bottom - top, 0.5) << where;   // from mostly wall to mostly panel
    EXPECT_NEAR(middle, 0.5, 0.2) << where;  // the texture's alpha is 0.5 half-way down
  }
}

// Three overlapping planes, each 50% opaque and glowing red, green and blue (unlit: no light,
// no ambient, no environment), listed nearest first. Back to front over the background b:
// c = e_far/2 + b/2, then e_mid/2 + c/2, then e_near/2 + c/2.
TEST_F(AlphaTest, OverlappingPlanesBlendBackToFrontWhateverTheirOrder) {
  Scene scene;
  scene.name = "transparent planes";
  scene.shading = ShadingModel::pbr;
  scene.meshes.push_back(ground_plane(2.0f, 1.0f));  // in the xz plane, facing +y
  const vec3 glow[3] = {vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, 1.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f)};
  for (int i = 0; i < 3; ++i) {
    Material m;
    m.name = "glass " + std::to_string(i);
    m.base_color = vec3(0.0f);
    m.metallic = 1.0f;  // no diffuse; no light reaches it anyway
    m.emissive = glow[i];
    m.opacity = 0.5f;
    m.alpha_mode = AlphaMode::blend;
    scene.materials.push_back(m);
    // Turned to face the camera (+z), at z = 1, 0, -1: the first listed is the nearest.
    Spatial s;
    s.rotation = glm::angleAxis(glm::radians(90.0f), vec3(1.0f, 0.0f, 0.0f));
    s.position = vec3(0.0f, 0.0f, 1.0f - float(i));
    scene.instances.push_back(Instance{"plane " + std::to_string(i), 0, uint32_t(i), s});
  }
  scene.camera.fov_y = glm::radians(40.0f);
  scene.camera.camera_to_world = look_at(vec3(0.0f, 0.0f, 6.0f), vec3(0.0f));
  scene.light.color = vec3(0.0f);
  scene.ambient = vec3(0.0f);
  ViewOptions view;
  view.environment_light = false;
  view.background = vec3(0.0f);
  const auto srgb = test::srgb_255;
  vec3 back_to_front(0.0f), front_to_back(0.0f);
  for (int i = 2; i >= 0; --i) back_to_front = 0.5f * glow[i] + 0.5f * back_to_front;
  for (int i = 0; i < 3; ++i) front_to_back = 0.5f * glow[i] + 0.5f * front_to_back;
  OffscreenRenderer renderer(context(), {129, 129});
  GpuScene gpu(context(), scene);
  for (auto [kind, path] : test::kAllPipelines) {
    const auto image = renderer.render(gpu, scene, nullptr, kind, path, {}, view);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(image.pixel(64, 64)[c], srgb(back_to_front[c]), 2.0f)
          << to_string(kind) << " " << to_string(path) << " channel " << c;
    }
    // The order matters here: the scene's own order would give another colour (red and blue
    // swap their weights).
    EXPECT_GT(std::abs(srgb(back_to_front.r) - srgb(front_to_back.r)), 20.0f);
  }
}

}  // namespace
}  // namespace versor::render
