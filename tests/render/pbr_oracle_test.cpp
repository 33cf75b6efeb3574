// The metallic-roughness pictures against a CPU evaluation of glTF's Appendix B BRDF
// (tests/support/gltf_brdf.h): a sphere lit by one directional light and a uniform environment,
// at chosen pixels, in both tangent paths and both lighting paths, within 2/255. The pixels'
// surface points come from intersecting their rays with the analytic sphere.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <utility>

#include "gltf_brdf.h"
#include "gpu_test.h"
#include "pipelines.h"
#include "shared/environment.h"
#include "sphere_scene.h"
#include "srgb.h"
#include "versor/render/resources/environment.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/camera.h"

namespace versor::render {
namespace {

using PbrOracleTest = test::GpuTest;

constexpr uint32_t kSize = 129;
const vec3 kSky(0.35f, 0.45f, 0.6f);  // the uniform environment's radiance
const vec3 kLightColor(1.6f, 1.5f, 1.4f);
const vec3 kTowardsLight = glm::normalize(vec3(-0.4f, 0.5f, 0.8f));

float srgb(float linear) {
  return test::srgb_255(linear);
}

Scene sphere_scene(const test::GltfSurface& surface) {
  Material m;
  m.name = "metallic-roughness";
  m.base_color = surface.base_color;
  m.metallic = surface.metallic;
  m.roughness = surface.roughness;
  Scene scene = test::unit_sphere_scene(m, "PBR sphere");
  scene.light.direction_to_light = kTowardsLight;
  scene.light.color = kLightColor;
  return scene;
}

bool surface_point(const Scene& scene, uint32_t x, uint32_t y, vec3& point) {
  return test::unit_sphere_point(scene, kSize, kSize, x, y, point);
}

using Pixel = std::pair<uint32_t, uint32_t>;

// Renders the scene in both tangent paths and both lighting paths and compares each of `pixels`
// with expected(p), p the pixel's point on the sphere, within 2/255; returns the worst difference.
template <class Expected>
float compare_pixels(OffscreenRenderer& renderer, GpuScene& gpu_scene, const Scene& scene,
                     std::span<const Pixel> pixels, const std::string& what, Expected expected) {
  float worst = 0.0f;
  for (auto [kind, path] : test::kAllPipelines) {
    const gpu::RgbaImage image = renderer.render(gpu_scene, scene, nullptr, kind, path);
    for (auto [x, y] : pixels) {
      vec3 p;
      if (!surface_point(scene, x, y, p)) {
        ADD_FAILURE() << "pixel " << x << "," << y << " misses the sphere";
        continue;
      }
      const vec3 e = expected(p);
      for (int c = 0; c < 3; ++c) {
        const float difference = std::abs(float(image.pixel(x, y)[c]) - srgb(e[c]));
        worst = std::max(worst, difference);
        EXPECT_LE(difference, 2.0f) << what << " " << to_string(kind) << " " << to_string(path)
                                    << " pixel " << x << "," << y << " channel " << c << ": "
                                    << int(image.pixel(x, y)[c]) << " against " << srgb(e[c]);
      }
    }
  }
  return worst;
}

TEST_F(PbrOracleTest, SphereMatchesTheAppendixBBrdfWithImageBasedLight) {
  const auto environment =
      std::make_shared<const Environment>(context(), uniform_environment(kSky));
  const Pixel pixels[] = {{64, 64}, {40, 50}, {90, 45}, {70, 95}, {30, 80}, {100, 80}, {55, 30}};
  const test::GltfSurface surfaces[] = {{vec3(0.8f, 0.4f, 0.2f), 0.0f, 0.5f},
                                        {vec3(0.9f, 0.7f, 0.3f), 1.0f, 0.4f},
                                        {vec3(0.3f, 0.6f, 0.8f), 0.5f, 0.8f},
                                        {vec3(0.7f, 0.7f, 0.7f), 0.0f, 1.0f}};
  OffscreenRenderer renderer(context(), {kSize, kSize});
  float worst = 0.0f;
  for (const test::GltfSurface& surface : surfaces) {
    const Scene scene = sphere_scene(surface);
    GpuScene gpu_scene(context(), scene, environment);
    const std::string what = "metallic " + std::to_string(surface.metallic) + " roughness " +
                             std::to_string(surface.roughness);
    worst = std::max(worst, compare_pixels(renderer, gpu_scene, scene, pixels, what, [&](vec3 p) {
                       const vec3 n = glm::normalize(p);
                       const vec3 v = glm::normalize(scene.camera.camera_to_world.position - p);
                       return test::gltf_direct(surface, n, kTowardsLight, v, kLightColor) +
                              test::gltf_uniform_environment(surface, n, v, kSky);
                     }));
  }
  std::printf("worst difference from the CPU BRDF: %.2f/255\n", double(worst));
}

// KHR_materials_anisotropy on the same sphere: its TANGENT runs along the lines of latitude
// (increasing longitude), the bitangent n x t down the lines of longitude; the anisotropy
// direction is the tangent turned counter-clockwise by the rotation. The CPU evaluates the
// extension's anisotropic GGX lobe with that direction; in a uniform environment the image-based
// term does not depend on the direction, so it is the isotropic one.
TEST_F(PbrOracleTest, AnisotropicSphereMatchesTheExtensionsBrdf) {
  const auto environment =
      std::make_shared<const Environment>(context(), uniform_environment(kSky));
  const Pixel pixels[] = {{64, 64}, {40, 50},  {48, 42}, {56, 46},
                          {70, 95}, {100, 80}, {55, 30}, {45, 58}};
  struct Case {
    test::GltfSurface surface;
    float anisotropy, rotation;
  };
  const Case cases[] = {{{vec3(0.9f, 0.7f, 0.3f), 1.0f, 0.4f}, 0.8f, 0.0f},
                        {{vec3(0.8f, 0.8f, 0.8f), 1.0f, 0.3f}, 0.6f, 0.7f},
                        {{vec3(0.8f, 0.4f, 0.2f), 0.0f, 0.5f}, 1.0f, 1.5708f}};
  OffscreenRenderer renderer(context(), {kSize, kSize});
  float worst = 0.0f;
  for (const Case& k : cases) {
    Scene scene = sphere_scene(k.surface);
    scene.materials[0].anisotropy_strength = k.anisotropy;
    scene.materials[0].anisotropy_rotation = k.rotation;
    GpuScene gpu_scene(context(), scene, environment);
    const std::string what =
        "anisotropy " + std::to_string(k.anisotropy) + " rotation " + std::to_string(k.rotation);
    worst = std::max(worst, compare_pixels(renderer, gpu_scene, scene, pixels, what, [&](vec3 p) {
                       const vec3 n = glm::normalize(p);
                       const vec3 tangent = test::unit_sphere_tangent(p);
                       const vec3 t = std::cos(k.rotation) * tangent +
                                      std::sin(k.rotation) * glm::cross(n, tangent);
                       const vec3 v = glm::normalize(scene.camera.camera_to_world.position - p);
                       return test::gltf_direct_anisotropic(k.surface, k.anisotropy, n, t,
                                                            kTowardsLight, v, kLightColor) +
                              test::gltf_uniform_environment(k.surface, n, v, kSky);
                     }));
  }
  std::printf("worst difference from the CPU anisotropic BRDF: %.2f/255\n", double(worst));
}

// Without the environment's light the same sphere is lit by the directional light and the flat
// ambient colour only: the image-based term is what the first test measures, not something else.
TEST_F(PbrOracleTest, TurningTheEnvironmentOffLeavesTheDirectLight) {
  const test::GltfSurface surface{vec3(0.9f, 0.7f, 0.3f), 1.0f, 0.4f};
  Scene scene = sphere_scene(surface);
  scene.ambient = vec3(0.0f);
  GpuScene gpu_scene(context(), scene,
                     std::make_shared<const Environment>(context(), uniform_environment(kSky)));
  OffscreenRenderer renderer(context(), {kSize, kSize});
  ViewOptions view;
  view.environment_light = false;
  const gpu::RgbaImage image = renderer.render(gpu_scene, scene, nullptr, TangentPath::quat,
                                               LightingPath::forward, {}, view);
  vec3 p;
  ASSERT_TRUE(surface_point(scene, 40, 50, p));
  const vec3 n = glm::normalize(p);
  const vec3 v = glm::normalize(scene.camera.camera_to_world.position - p);
  const vec3 expected = test::gltf_direct(surface, n, kTowardsLight, v, kLightColor);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(image.pixel(40, 50)[c], srgb(expected[c]), 2.0f) << c;
}

// The irradiance the GPU projects from the procedural sky (at its 64-texel-wide mip level) against
// the CPU's projection of the full-size sky onto the same 9 harmonics: the diffuse light of a
// non-uniform environment, checked at the zenith, the horizon and the nadir.
TEST_F(PbrOracleTest, SkyIrradianceMatchesACpuProjection) {
  const EnvironmentImage sky = procedural_sky();
  const Environment environment(context(), sky);
  const auto* gpu = static_cast<const shader::GpuIrradiance*>(environment.irradiance().mapped());
  const auto basis = [](vec3 d) {
    return std::array<float, 9>{0.282095f,
                                0.488603f * d.y,
                                0.488603f * d.z,
                                0.488603f * d.x,
                                1.092548f * d.x * d.y,
                                1.092548f * d.y * d.z,
                                0.315392f * (3.0f * d.z * d.z - 1.0f),
                                1.092548f * d.x * d.z,
                                0.546274f * (d.x * d.x - d.y * d.y)};
  };
  // Irradiance by direct integration of radiance * max(n.l, 0) over the sky's texels, and from
  // the GPU's coefficients.
  for (vec3 n : {vec3(0, 1, 0), vec3(1, 0, 0), vec3(0, 0, -1), vec3(0, -1, 0)}) {
    vec3 direct(0.0f);
    for (uint32_t y = 0; y < sky.height; ++y) {
      for (uint32_t x = 0; x < sky.width; ++x) {
        const vec3 l = environment_direction(sky, float(x), float(y));
        const float solid_angle = (2.0f * test::kPi / float(sky.width)) *
                                  (test::kPi / float(sky.height)) *
                                  std::sin((float(y) + 0.5f) / float(sky.height) * test::kPi);
        direct +=
            sky.radiance[size_t(y) * sky.width + x] * std::max(glm::dot(n, l), 0.0f) * solid_angle;
      }
    }
    vec3 from_sh(0.0f);
    const auto y = basis(n);
    for (int i = 0; i < 9; ++i) from_sh += vec3(gpu->coefficients[i]) * y[i];
    std::printf(
        "n (%+.0f %+.0f %+.0f): irradiance %.3f %.3f %.3f integrated, %.3f %.3f %.3f from "
        "the GPU's harmonics\n",
        double(n.x), double(n.y), double(n.z), double(direct.r), double(direct.g), double(direct.b),
        double(from_sh.r), double(from_sh.g), double(from_sh.b));
    // Nine harmonics smooth the clamped cosine's response (within 2% on this sky when accepted,
    // most at the nadir, below the horizon's step): that is the approximation, bounded at 4%.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(from_sh[c], direct[c], 0.04f * direct[c] + 0.01f) << c;
  }
}

}  // namespace
}  // namespace versor::render
