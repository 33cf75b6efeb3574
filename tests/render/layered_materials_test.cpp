// KHR_materials_ior, _specular, _clearcoat, _sheen and _iridescence on the analytic sphere against
// a CPU evaluation written from the extensions' specifications (the film's reflectance from its
// reference, Belcour and Barla's evaluation) (tests/support/gltf_brdf.h): one
// directional light and a uniform environment, at chosen pixels, in both tangent paths and both
// lighting paths, within 2/255. Each case is also shown to be visible: the layered expectation
// differs from the material without its layers by more than 6/255 at some pixel, so that a
// renderer that drew the material as if the extensions were absent would fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "assets.h"
#include "gltf_brdf.h"
#include "gpu_test.h"
#include "pipelines.h"
#include "sphere_scene.h"
#include "srgb.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/render/resources/environment.h"

namespace versor::render {
namespace {

using LayeredMaterialsTest = test::GpuTest;

constexpr uint32_t kSize = 129;
const vec3 kSky(0.35f, 0.45f, 0.6f);
const vec3 kLightColor(1.6f, 1.5f, 1.4f);
const vec3 kTowardsLight = glm::normalize(vec3(-0.4f, 0.5f, 0.8f));

struct Case {
  const char* name;
  test::GltfSurface surface;
  test::GltfLayers layers;
};

Material layered_material(const Case& k) {
  Material m;
  m.name = k.name;
  m.base_color = k.surface.base_color;
  m.metallic = k.surface.metallic;
  m.roughness = k.surface.roughness;
  m.dielectric.ior = k.layers.ior;
  m.dielectric.factor = k.layers.specular;
  m.dielectric.color = k.layers.specular_color;
  m.clearcoat.factor = k.layers.clearcoat;
  m.clearcoat.roughness = k.layers.clearcoat_roughness;
  m.sheen.color = k.layers.sheen_color;
  m.sheen.roughness = k.layers.sheen_roughness;
  m.iridescence.factor = k.layers.iridescence;
  m.iridescence.ior = k.layers.iridescence_ior;
  m.iridescence.thickness_max = k.layers.iridescence_thickness;
  return m;
}

vec3 expected(const Case& k, const test::GltfLayers& layers, const Scene& scene, vec3 p) {
  const vec3 n = glm::normalize(p);
  const vec3 v = glm::normalize(scene.camera.camera_to_world.position - p);
  // No clearcoat normal texture: the coat's normal is the surface's.
  return test::gltf_direct_layered(k.surface, layers, n, n, kTowardsLight, v, kLightColor) +
         test::gltf_uniform_environment_layered(k.surface, layers, n, n, v, kSky);
}

TEST_F(LayeredMaterialsTest, SphereMatchesTheExtensionsBrdfs) {
  const auto environment =
      std::make_shared<const Environment>(context(), uniform_environment(kSky));
  const std::pair<uint32_t, uint32_t> pixels[] = {{64, 64}, {40, 50}, {90, 45}, {70, 95},
                                                  {30, 80}, {100, 80}, {55, 30}, {20, 64}};
  test::GltfLayers ior_specular;
  ior_specular.ior = 1.8f;
  ior_specular.specular = 0.6f;
  ior_specular.specular_color = vec3(1.0f, 0.8f, 0.5f);
  test::GltfLayers tinted_strong;
  tinted_strong.ior = 2.0f;
  tinted_strong.specular_color = vec3(12.0f, 4.0f, 1.0f);  // HDR colour factor: red F0 clamped to 1
  test::GltfLayers coat;
  coat.clearcoat = 1.0f;
  coat.clearcoat_roughness = 0.3f;
  test::GltfLayers half_coat;
  half_coat.clearcoat = 0.5f;
  half_coat.clearcoat_roughness = 0.3f;
  test::GltfLayers sheen;
  sheen.sheen_color = vec3(0.9f, 0.6f, 0.3f);
  sheen.sheen_roughness = 0.5f;
  test::GltfLayers film;
  film.iridescence = 1.0f;
  film.iridescence_ior = 1.8f;
  film.iridescence_thickness = 550.0f;
  test::GltfLayers thin_film_on_metal;
  thin_film_on_metal.iridescence = 1.0f;
  thin_film_on_metal.iridescence_thickness = 450.0f;
  test::GltfLayers all;
  all.ior = 1.4f;
  all.specular_color = vec3(0.9f, 1.0f, 0.7f);
  all.clearcoat = 0.7f;
  all.clearcoat_roughness = 0.35f;
  all.sheen_color = vec3(0.5f, 0.5f, 0.6f);
  all.sheen_roughness = 0.7f;
  const Case cases[] = {
      {"ior and specular", {vec3(0.3f, 0.5f, 0.2f), 0.0f, 0.4f}, ior_specular},
      {"specular colour over 1", {vec3(0.2f, 0.2f, 0.25f), 0.0f, 0.5f}, tinted_strong},
      {"clearcoat", {vec3(0.7f, 0.1f, 0.1f), 0.0f, 0.7f}, coat},
      {"half a clearcoat on rough metal", {vec3(0.9f, 0.7f, 0.3f), 1.0f, 0.8f}, half_coat},
      {"sheen", {vec3(0.2f, 0.2f, 0.6f), 0.0f, 0.8f}, sheen},
      {"iridescence", {vec3(0.1f, 0.1f, 0.1f), 0.0f, 0.35f}, film},
      {"iridescence on metal", {vec3(0.6f, 0.6f, 0.6f), 1.0f, 0.3f}, thin_film_on_metal},
      {"every layer", {vec3(0.5f, 0.3f, 0.2f), 0.3f, 0.6f}, all},
  };
  OffscreenRenderer renderer(context(), {kSize, kSize});
  float worst = 0.0f;
  for (const Case& k : cases) {
    Scene scene = test::unit_sphere_scene(layered_material(k), k.name);
    scene.light.direction_to_light = kTowardsLight;
    scene.light.color = kLightColor;
    GpuScene gpu_scene(context(), scene, environment);
    std::vector<vec3> want;
    float visible = 0.0f;  // the layers' largest effect at the pixels, in 8-bit sRGB steps
    for (auto [x, y] : pixels) {
      vec3 p;
      ASSERT_TRUE(test::unit_sphere_point(scene, kSize, kSize, x, y, p));
      want.push_back(expected(k, k.layers, scene, p));
      const vec3 plain = expected(k, test::GltfLayers{}, scene, p);
      for (int c = 0; c < 3; ++c)
        visible = std::max(visible, std::abs(test::srgb_255(want.back()[c]) - test::srgb_255(plain[c])));
    }
    EXPECT_GT(visible, 6.0f) << k.name << ": the layers must change the picture to be tested";
    for (auto [kind, path] : test::kAllPipelines) {
      const gpu::RgbaImage image = renderer.render(gpu_scene, scene, nullptr, kind, path);
      for (size_t i = 0; i < std::size(pixels); ++i) {
        const auto [x, y] = pixels[i];
        for (int c = 0; c < 3; ++c) {
          const float difference =
              std::abs(float(image.pixel(x, y)[c]) - test::srgb_255(want[i][c]));
          worst = std::max(worst, difference);
          EXPECT_LE(difference, 2.0f)
              << k.name << " " << to_string(kind) << " " << to_string(path) << " pixel " << x
              << "," << y << " channel " << c << ": " << int(image.pixel(x, y)[c]) << " against "
              << test::srgb_255(want[i][c]);
        }
      }
    }
    std::printf("%s: the layers change the expected pixels by up to %.1f/255\n", k.name,
                double(visible));
  }
  std::printf("worst difference from the CPU layered BRDF: %.2f/255\n", double(worst));
}

// The clearcoat normal map turns the coat's normal in the surface's own tangent frame, the frame
// the base normal uses: a one-texel map tilting it towards the TANGENT (texel 170, 128, 248)
// moves the coat's highlight, and every pipeline draws it where the CPU puts it, the deferred
// ones reading the coat's normal back through the frame they stored. The coat is smooth enough
// (roughness 0.3) that the tilt moves the pixels by far more than the tolerance.
TEST_F(LayeredMaterialsTest, ClearcoatNormalMapTurnsTheCoatInTheSurfaceFrame) {
  const auto environment =
      std::make_shared<const Environment>(context(), uniform_environment(kSky));
  Case k{"coat normal map", {vec3(0.2f, 0.3f, 0.6f), 0.0f, 0.8f}, {}};
  k.layers.clearcoat = 1.0f;
  k.layers.clearcoat_roughness = 0.3f;
  const uint8_t texel[4] = {170, 128, 248, 255};
  Scene scene = test::unit_sphere_scene(layered_material(k), k.name);
  scene.light.direction_to_light = kTowardsLight;
  scene.light.color = kLightColor;
  scene.images.push_back(ImageData{"tilted normal", {}, 1, 1, {texel, texel + 4}});
  scene.textures.push_back(Texture{0, -1});
  scene.materials[0].clearcoat.normal_texture.texture = 0;
  const vec3 tilt = glm::normalize(vec3(texel[0], texel[1], texel[2]) / 255.0f * 2.0f - 1.0f);
  GpuScene gpu_scene(context(), scene, environment);
  OffscreenRenderer renderer(context(), {kSize, kSize});
  const std::pair<uint32_t, uint32_t> pixels[] = {{64, 64}, {40, 50}, {50, 42}, {58, 46},
                                                  {70, 95}, {100, 80}, {55, 30}, {45, 58}};
  float worst = 0.0f, moved = 0.0f;
  for (auto [kind, path] : test::kAllPipelines) {
    const gpu::RgbaImage image = renderer.render(gpu_scene, scene, nullptr, kind, path);
    for (auto [x, y] : pixels) {
      vec3 p;
      ASSERT_TRUE(test::unit_sphere_point(scene, kSize, kSize, x, y, p));
      const vec3 n = glm::normalize(p);
      const vec3 t = test::unit_sphere_tangent(p);
      const vec3 nc = glm::normalize(tilt.x * t + tilt.y * glm::cross(n, t) + tilt.z * n);
      const vec3 v = glm::normalize(scene.camera.camera_to_world.position - p);
      const vec3 want =
          test::gltf_direct_layered(k.surface, k.layers, n, nc, kTowardsLight, v, kLightColor) +
          test::gltf_uniform_environment_layered(k.surface, k.layers, n, nc, v, kSky);
      const vec3 untilted = expected(k, k.layers, scene, p);
      for (int c = 0; c < 3; ++c) {
        moved = std::max(moved, std::abs(test::srgb_255(want[c]) - test::srgb_255(untilted[c])));
        const float difference = std::abs(float(image.pixel(x, y)[c]) - test::srgb_255(want[c]));
        worst = std::max(worst, difference);
        EXPECT_LE(difference, 2.0f) << to_string(kind) << " " << to_string(path) << " pixel " << x
                                    << "," << y << " channel " << c << ": "
                                    << int(image.pixel(x, y)[c]) << " against "
                                    << test::srgb_255(want[c]);
      }
    }
  }
  EXPECT_GT(moved, 6.0f) << "the tilt must change the picture to be tested";
  std::printf("coat normal map: worst %.2f/255; the tilt changes pixels by up to %.1f/255\n",
              double(worst), double(moved));
}

// The share of pixels whose colour differs by more than 5/255 in any channel.
double changed_share(const gpu::RgbaImage& a, const gpu::RgbaImage& b) {
  size_t changed = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])) > 5) {
          ++changed;
          break;
        }
  return double(changed) / double(a.width * a.height);
}

// Each extension's test model is drawn differently from the same file with the extension's
// numbers removed (the material as if the file had not used it), in all four pipelines.
TEST_F(LayeredMaterialsTest, EachModelChangesWithoutItsExtension) {
  struct ModelCase {
    const char* file;
    void (*remove)(Material&);
    double at_least;  // about half the share measured in every pipeline (the comments)
  };
  const ModelCase models[] = {
      // 4.1%: the test panel fills a part of the picture
      {"ClearCoatTest/ClearCoatTest.gltf", [](Material& m) { m.clearcoat = Clearcoat{}; }, 0.02},
      {"ClearCoatCarPaint/ClearCoatCarPaint.gltf", [](Material& m) { m.clearcoat = Clearcoat{}; },
       0.08},  // 15.7%
      {"SheenCloth/SheenCloth.gltf", [](Material& m) { m.sheen = Sheen{}; }, 0.01},  // 2.2%
      {"SpecularTest/SpecularTest.gltf", [](Material& m) { m.dielectric = DielectricSpecular{}; },
       0.035},  // 7.0%
      {"TransmissionTest/TransmissionTest.gltf", [](Material& m) { m.transmission = Transmission{}; },
       0.09},  // 19.4% at 320 x 240
      {"AttenuationTest/AttenuationTest.gltf", [](Material& m) { m.volume = Volume{}; },
       0.012},  // 2.7% at 320 x 240
      {"IridescenceSuzanne/IridescenceSuzanne.gltf",
       [](Material& m) { m.iridescence = Iridescence{}; }, 0.02},
  };
  OffscreenRenderer renderer(context(), {160, 120});  // the models are slow to draw on lavapipe
  for (const ModelCase& k : models) {
    const auto file = test::material_model(k.file);
    VERSOR_REQUIRE_MODEL(file);
    const Scene scene = test::load_framed(file);
    Scene without = scene;
    for (Material& m : without.materials) k.remove(m);
    GpuScene gpu(context(), scene), gpu_without(context(), without);
    for (auto [kind, path] : test::kAllPipelines) {
      const double share = changed_share(renderer.render(gpu, scene, nullptr, kind, path),
                                         renderer.render(gpu_without, without, nullptr, kind, path));
      std::printf("%s %s %s: %.1f%% of pixels change without the extension\n", k.file,
                  to_string(kind).c_str(), to_string(path).c_str(), 100.0 * share);
      EXPECT_GT(share, k.at_least) << k.file << " " << to_string(kind) << " " << to_string(path);
    }
  }
}

}  // namespace
}  // namespace versor::render
