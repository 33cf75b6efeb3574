// Material inputs drawn as glTF defines them, against analytic values: COLOR_0 multiplies the
// base colour (interpolated across the triangle), and emissive light is emissiveFactor x
// KHR_materials_emissive_strength, added to the lit colour. Every check in four pipelines.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "assets.h"
#include "flat_square.h"
#include "gpu_test.h"
#include "pipelines.h"
#include "srgb.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/camera.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using MaterialFeaturesTest = test::GpuTest;

float srgb(float linear) {
  return test::srgb_255(linear);
}

using test::flat_square;

TEST_F(MaterialFeaturesTest, VertexColoursMultiplyTheBaseColourAcrossTheTriangle) {
  const size_t n = flat_square({}).meshes[0].vertex_count();
  // Every vertex's colour from its position: red along +x, green along the square's other axis.
  Mesh probe = ground_plane(2.0f, 1.0f);
  std::vector<vec4> colors(n);
  for (size_t v = 0; v < n; ++v) {
    const vec3 p = probe.positions[v];
    colors[v] = vec4(0.5f + 0.5f * p.x, 0.5f - 0.5f * p.z, 0.25f, 1.0f);
  }
  const Scene coloured = flat_square(colors), plain = flat_square({});
  OffscreenRenderer renderer(context(), {129, 129});
  GpuScene gpu_coloured(context(), coloured), gpu_plain(context(), plain);
  for (auto [kind, path] : test::kAllPipelines) {
    const auto image = renderer.render(gpu_coloured, coloured, nullptr, kind, path);
    const auto white = renderer.render(gpu_plain, plain, nullptr, kind, path);
    // The centre sees the square's centre: the colours' average there, (0.5, 0.5, 0.25).
    const vec3 expected(0.5f, 0.5f, 0.25f);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(image.pixel(64, 64)[c], srgb(expected[c]), 2.0f)
          << to_string(kind) << " " << to_string(path) << " channel " << c;
      EXPECT_NEAR(white.pixel(64, 64)[c], 255.0f, 1.0f) << "without COLOR_0 the square is white";
    }
    // Right of the centre more red, left less; the gradient follows the vertices' colours.
    EXPECT_GT(image.pixel(90, 64)[0], image.pixel(64, 64)[0] + 10);
    EXPECT_LT(image.pixel(38, 64)[0] + 10, image.pixel(64, 64)[0]);
  }
}

// Emissive light adds to the lit colour in every pipeline (the deferred one carries it in the lit
// target from the G-buffer pass): base 0.3 under ambient 1, plus emissive (0.2, 0.1, 0.05).
TEST_F(MaterialFeaturesTest, EmissiveLightAddsToTheLitColour) {
  Scene scene = flat_square({});
  scene.materials[0].base_color = vec3(0.3f);
  scene.materials[0].emissive = vec3(0.2f, 0.1f, 0.05f);
  OffscreenRenderer renderer(context(), {129, 129});
  GpuScene gpu(context(), scene);
  const vec3 expected(0.5f, 0.4f, 0.35f);
  for (auto [kind, path] : test::kAllPipelines) {
    const auto image = renderer.render(gpu, scene, nullptr, kind, path);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(image.pixel(64, 64)[c], srgb(expected[c]), 2.0f)
          << to_string(kind) << " " << to_string(path) << " channel " << c;
  }
}

// Textures sample the UV set they name, up to TEXCOORD_3: a two-texel texture (red | green),
// TEXCOORD_0 on the red texel everywhere and TEXCOORD_2 on the green one.
TEST_F(MaterialFeaturesTest, TexturesSampleTheUvSetTheyName) {
  Scene scene = flat_square({});
  Mesh& mesh = scene.meshes[0];
  mesh.uv_sets[0].assign(mesh.vertex_count(), vec2(0.25f, 0.5f));
  mesh.uv_sets[1].assign(mesh.vertex_count(), vec2(0.25f, 0.5f));
  mesh.uv_sets[2].assign(mesh.vertex_count(), vec2(0.75f, 0.5f));
  mesh.uv_sets[3].assign(mesh.vertex_count(), vec2(0.25f, 0.5f));
  ImageData image;
  image.name = "red | green";
  image.width = 2, image.height = 1;
  image.rgba = {255, 0, 0, 255, 0, 255, 0, 255};
  scene.images.push_back(image);
  Sampler nearest;
  nearest.mag = nearest.min = Filter::nearest;
  nearest.mipmaps = false;
  scene.samplers.push_back(nearest);
  scene.textures.push_back(Texture{0, 0});
  OffscreenRenderer renderer(context(), {129, 129});
  for (uint32_t set : {0u, 2u}) {
    scene.materials[0].base_color_texture = TextureRef{0, set, {}};
    GpuScene gpu(context(), scene);
    for (auto [kind, path] : test::kAllPipelines) {
      const gpu::RgbaImage picture = renderer.render(gpu, scene, nullptr, kind, path);
      const uint8_t* p = picture.pixel(64, 64);
      const bool green = set == 2;
      EXPECT_NEAR(p[0], green ? 0 : 255, 2)
          << "TEXCOORD_" << set << " " << to_string(kind) << " " << to_string(path);
      EXPECT_NEAR(p[1], green ? 255 : 0, 2) << "TEXCOORD_" << set;
    }
  }
}

// EmissiveStrengthTest: cubes EmitN whose emissiveFactor (0.1, 0.5, 0.9) the extension scales by N
// (Emit1 has no extension): the emissive light Versor draws is the product.
TEST(EmissiveStrength, TheExtensionScalesTheEmissiveFactor) {
  const auto file = test::asset_model("EmissiveStrengthTest/EmissiveStrengthTest.gltf");
  VERSOR_REQUIRE_MODEL(file);
  const Scene scene = import_gltf(file);
  int checked = 0;
  for (const Material& m : scene.materials) {
    if (m.name.rfind("Emit", 0) != 0) continue;
    const float strength = std::stof(m.name.substr(4));
    const vec3 expected = vec3(0.1f, 0.5f, 0.9f) * strength;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m.emissive[c], expected[c], 1e-5f) << m.name;
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

}  // namespace
}  // namespace versor::render
