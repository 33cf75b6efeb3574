// KHR_materials_unlit: a material drawn in its base colour as it is. Oracles: the flat square
// under a bright ambient and a strong light shows exactly its base colour (sRGB-encoded) where a
// lit one shows base colour x light; UnlitTest's two objects (orange and blue, the file requires
// the extension) are flat in their factors' analytic colours across their pixels, in all four
// pipelines, and are not once the extension is removed (they are then lit and shaded).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "assets.h"
#include "flat_square.h"
#include "gpu_test.h"
#include "pipelines.h"
#include "srgb.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using UnlitTest = test::GpuTest;

bool near_colour(const uint8_t* p, vec3 linear, float tolerance) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(float(p[c]) - test::srgb_255(linear[c])) > tolerance) return false;
  return true;
}

TEST_F(UnlitTest, TheSquareShowsItsBaseColourWhateverTheLight) {
  const vec3 base(0.6f, 0.3f, 0.1f);
  Scene lit = test::flat_square({}, base, 2.5f);
  lit.light.color = vec3(3.0f);
  Scene unlit = lit;
  unlit.materials[0].unlit = true;
  OffscreenRenderer renderer(context(), {65, 65});
  GpuScene gpu_lit(context(), lit), gpu_unlit(context(), unlit);
  for (auto [kind, path] : test::kAllPipelines) {
    const std::string what = to_string(kind) + " " + to_string(path);
    const gpu::RgbaImage with = renderer.render(gpu_unlit, unlit, nullptr, kind, path);
    const gpu::RgbaImage without = renderer.render(gpu_lit, lit, nullptr, kind, path);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(with.pixel(32, 32)[c], test::srgb_255(base[c]), 1.5f) << what << " channel " << c;
    EXPECT_FALSE(near_colour(without.pixel(32, 32), base, 10.0f))
        << what << ": lit by 2.5 and a light, the square is not its base colour";
  }
}

// The share of drawn (non-background) pixels that show either object's analytic colour.
double flat_share(const gpu::RgbaImage& image, vec3 orange, vec3 blue) {
  const uint8_t* corner = image.pixel(0, 0);
  size_t drawn = 0, flat = 0;
  for (uint32_t y = 0; y < image.height; ++y) {
    for (uint32_t x = 0; x < image.width; ++x) {
      const uint8_t* p = image.pixel(x, y);
      if (p[0] == corner[0] && p[1] == corner[1] && p[2] == corner[2]) continue;
      ++drawn;
      flat += near_colour(p, orange, 1.5f) || near_colour(p, blue, 1.5f);
    }
  }
  return drawn == 0 ? 0.0 : double(flat) / double(drawn);
}

TEST_F(UnlitTest, UnlitTestIsFlatInItsFactorsAndShadedWithoutTheExtension) {
  const auto file = test::material_model("UnlitTest/UnlitTest.gltf");
  VERSOR_REQUIRE_MODEL(file);
  ImportReport report;
  const Scene scene = test::load_framed(file, {}, &report);
  ASSERT_EQ(scene.materials.size(), 2u);
  // The factors: orange (1, 0.2176, 0) and blue (0, 0.2176, 1), unlit both.
  const vec3 orange = scene.materials[0].base_color, blue = scene.materials[1].base_color;
  EXPECT_TRUE(scene.materials[0].unlit && scene.materials[1].unlit);
  Scene without = scene;
  for (Material& m : without.materials) m.unlit = false;
  OffscreenRenderer renderer(context(), {160, 120});
  GpuScene gpu(context(), scene), gpu_without(context(), without);
  for (auto [kind, path] : test::kAllPipelines) {
    const std::string what = to_string(kind) + " " + to_string(path);
    const double with_share =
        flat_share(renderer.render(gpu, scene, nullptr, kind, path), orange, blue);
    const double without_share =
        flat_share(renderer.render(gpu_without, without, nullptr, kind, path), orange, blue);
    std::printf(
        "%s: %.1f%% of drawn pixels flat in a factor's colour, %.1f%% without the "
        "extension\n",
        what.c_str(), 100.0 * with_share, 100.0 * without_share);
    EXPECT_GT(with_share, 0.99) << what;     // measured: every drawn pixel (no edge is blended)
    EXPECT_LT(without_share, 0.05) << what;  // measured: none
  }
}

}  // namespace
}  // namespace versor::render
