// KHR_materials_anisotropy in pictures: the highlight of a light on a smooth anisotropic metal
// stretches along the direction the material gives (the highlight's principal axis measured in
// the image against the direction the tangent and rotation project to), in every pipeline; on
// AnisotropyRotationTest the bands whose tangents the file tilts by 30 degrees and whose rotation,
// texture or both turn the direction back are drawn as the untilted band would be, and are not
// once the rotation and texture are removed; AnisotropyStrengthTest changes when its strengths
// are set to zero. tests/render/pbr_oracle_test.cpp checks the lobe's values against the CPU.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "agreement.h"
#include "assets.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "pipelines.h"
#include "sphere_scene.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using AnisotropyTest = test::GpuTest;

constexpr float kPi = std::numbers::pi_v<float>;

// A smooth white metal sphere seen from +z, lit from the camera: the highlight sits at the
// sphere's front, where its TANGENT (increasing longitude) is world -x and the bitangent n x t is
// world -y, so that the direction (cos r, sin r) appears in the image (y down) as (-cos r, sin r).
Scene lit_sphere(float anisotropy, float rotation) {
  Material m;
  m.name = "brushed metal";
  m.base_color = vec3(0.9f);
  m.metallic = 1.0f;
  m.roughness = 0.2f;
  m.anisotropy_strength = anisotropy;
  m.anisotropy_rotation = rotation;
  Scene scene = test::unit_sphere_scene(m, "anisotropic sphere");
  scene.light.direction_to_light = vec3(0.0f, 0.0f, 1.0f);
  scene.light.color = vec3(3.0f);
  scene.ambient = vec3(0.0f);
  return scene;
}

struct Highlight {
  float angle;       // of the principal axis in the image (x right, y down), in [0, pi)
  float elongation;  // major over minor standard deviation
};

// The brightness-weighted second moments of the pixels brighter than half the brightest, within
// kWindow pixels of the image's centre (the sphere's front): a strongly stretched highlight runs
// across the whole sphere, and only near its middle is its shape the lobe's rather than the
// sphere's.
constexpr int kWindow = 14;

Highlight measure_highlight(const gpu::RgbaImage& image) {
  const int cx = int(image.width / 2), cy = int(image.height / 2);
  const auto inside = [&](int x, int y) {
    return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= kWindow * kWindow;
  };
  float peak = 0.0f;
  for (int y = cy - kWindow; y <= cy + kWindow; ++y)
    for (int x = cx - kWindow; x <= cx + kWindow; ++x) {
      if (!inside(x, y)) continue;
      const auto p = image.pixel(uint32_t(x), uint32_t(y));
      peak = std::max(peak, float(p[0] + p[1] + p[2]));
    }
  double w = 0, mx = 0, my = 0, xx = 0, yy = 0, xy = 0;
  for (int y = cy - kWindow; y <= cy + kWindow; ++y)
    for (int x = cx - kWindow; x <= cx + kWindow; ++x) {
      if (!inside(x, y)) continue;
      const auto p = image.pixel(uint32_t(x), uint32_t(y));
      const double weight = double(p[0] + p[1] + p[2]) - 0.5 * double(peak);
      if (weight <= 0.0) continue;
      w += weight, mx += weight * x, my += weight * y;
      xx += weight * x * x, yy += weight * y * y, xy += weight * x * y;
    }
  mx /= w, my /= w;
  const double cxx = xx / w - mx * mx, cyy = yy / w - my * my, cxy = xy / w - mx * my;
  const double half_difference = 0.5 * (cxx - cyy);
  const double radius = std::sqrt(half_difference * half_difference + cxy * cxy);
  const double major = 0.5 * (cxx + cyy) + radius, minor = 0.5 * (cxx + cyy) - radius;
  float angle = float(0.5 * std::atan2(2.0 * cxy, cxx - cyy));
  if (angle < 0.0f) angle += kPi;
  return {angle, float(std::sqrt(major / std::max(minor, 1e-9)))};
}

// The difference between two axis angles, which are the same modulo pi.
float axis_difference(float a, float b) {
  const float d = std::fmod(std::abs(a - b), kPi);
  return std::min(d, kPi - d);
}

TEST_F(AnisotropyTest, TheHighlightStretchesAlongTheMaterialsDirection) {
  OffscreenRenderer renderer(context(), {161, 161});
  ViewOptions view;
  view.environment_light = false;
  {
    const Scene scene = lit_sphere(0.0f, 0.0f);
    GpuScene gpu_scene(context(), scene);
    const Highlight round = measure_highlight(renderer.render(
        gpu_scene, scene, nullptr, TangentPath::quat, LightingPath::forward, {}, view));
    std::printf("isotropic: elongation %.2f\n", double(round.elongation));
    EXPECT_LT(round.elongation, 1.15f);
  }
  for (float rotation : {0.0f, 0.6f, kPi / 2.0f, 2.2f}) {
    const Scene scene = lit_sphere(0.8f, rotation);
    GpuScene gpu_scene(context(), scene);
    const float expected = std::fmod(kPi - rotation, kPi);
    for (auto [kind, path] : test::kAllPipelines) {
      const Highlight h =
          measure_highlight(renderer.render(gpu_scene, scene, nullptr, kind, path, {}, view));
      std::printf("rotation %.2f %s %s: axis at %.1f degrees (expected %.1f), elongation %.2f\n",
                  double(rotation), to_string(kind).c_str(), to_string(path).c_str(),
                  double(glm::degrees(h.angle)), double(glm::degrees(expected)),
                  double(h.elongation));
      EXPECT_LT(axis_difference(h.angle, expected), glm::radians(3.0f))
          << rotation << " " << to_string(kind) << " " << to_string(path);
      EXPECT_GT(h.elongation, 2.0f) << rotation << " " << to_string(kind) << " " << to_string(path);
    }
  }
}

size_t instance_named(const Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.instances.size(); ++i)
    if (scene.instances[i].name == name) return i;
  ADD_FAILURE() << "no instance " << name;
  return 0;
}

// The file's bands without their grid textures, so that only the light differs between them.
Scene rotation_test_scene(const std::filesystem::path& file) {
  Scene scene = test::load_framed(file);
  for (Material& m : scene.materials)
    if (m.anisotropy_strength > 0.0f) m.base_color_texture.texture = -1;
  return scene;
}

TEST_F(AnisotropyTest, RotationTestBandsTurnedBackMatchTheUntiltedBand) {
  const auto file = test::asset_model("AnisotropyRotationTest/AnisotropyRotationTest.gltf");
  VERSOR_REQUIRE_MODEL(file);
  const Scene scene = rotation_test_scene(file);
  // The oracle: the untilted band's mesh and material where the turned-back bands are.
  const size_t basic = instance_named(scene, "Band 3L");
  Scene oracle = scene;
  Scene unturned = scene;
  for (const char* band : {"Band 2L", "Band 4L", "Band 2R"}) {
    Instance& instance = oracle.instances[instance_named(scene, band)];
    instance.mesh = scene.instances[basic].mesh;
    instance.material = scene.instances[basic].material;
    Material& m = unturned.materials[scene.instances[instance_named(scene, band)].material];
    m.anisotropy_rotation = 0.0f;
    m.anisotropy_texture.texture = -1;
  }
  OffscreenRenderer renderer(context(), {480, 360});
  GpuScene gpu_scene(context(), scene), gpu_oracle(context(), oracle),
      gpu_unturned(context(), unturned);
  for (auto [kind, path] : test::kAllPipelines) {
    const auto drawn = renderer.render(gpu_scene, scene, nullptr, kind, path);
    const auto expected = renderer.render(gpu_oracle, oracle, nullptr, kind, path);
    const auto without = renderer.render(gpu_unturned, unturned, nullptr, kind, path);
    const auto c = image_metric::compare(expected, drawn, test::kAgreement);
    const auto r = image_metric::compare(expected, without, test::kAgreement);
    std::printf("%s %s: turned back vs untilted %s\n%14s without rotation and texture %s\n",
                to_string(kind).c_str(), to_string(path).c_str(),
                c.summary(test::kAgreement).c_str(), "", r.summary(test::kAgreement).c_str());
    EXPECT_TRUE(c.passed) << to_string(kind) << " " << to_string(path);
    EXPECT_FALSE(r.passed) << to_string(kind) << " " << to_string(path);
  }
}

TEST_F(AnisotropyTest, StrengthTestChangesWithoutItsStrengths) {
  const auto file = test::asset_model("AnisotropyStrengthTest/AnisotropyStrengthTest.gltf");
  VERSOR_REQUIRE_MODEL(file);
  Scene scene = test::load_framed(file);
  Scene isotropic = scene;
  for (Material& m : isotropic.materials) m.anisotropy_strength = 0.0f;
  OffscreenRenderer renderer(context(), {320, 240});
  GpuScene gpu_scene(context(), scene), gpu_isotropic(context(), isotropic);
  for (LightingPath path : {LightingPath::forward, LightingPath::deferred}) {
    const auto drawn = renderer.render(gpu_scene, scene, nullptr, TangentPath::quat, path);
    const auto without =
        renderer.render(gpu_isotropic, isotropic, nullptr, TangentPath::quat, path);
    const auto c = image_metric::compare(without, drawn, test::kAgreement);
    std::printf("%s: with the file's strengths against none: %s\n", to_string(path).c_str(),
                c.summary(test::kAgreement).c_str());
    EXPECT_GT(c.failing_fraction, 0.02) << to_string(path);
  }
}

}  // namespace
}  // namespace versor::render
