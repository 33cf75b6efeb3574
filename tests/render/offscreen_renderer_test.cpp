// The forward pass checked against oracles that need no golden image: an analytic Phong value,
// and the mirror symmetry of a mirrored-UV sphere (which only holds when the handedness bit is
// applied).
#include "versor/render/frame/offscreen_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "agreement.h"
#include "coverage.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "versor/error.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/scene/default_scene.h"

namespace versor::render {
namespace {

using OffscreenRendererTest = test::GpuTest;

uint8_t srgb_byte(float linear) {
  const float c = glm::clamp(linear, 0.0f, 1.0f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<uint8_t>(std::lround(s * 255.0f));
}

Scene single_sphere(bool mirrored_uv, NormalPattern pattern) {
  Scene scene;
  scene.name = "single sphere";
  scene.meshes.push_back(uv_sphere(1.0f, 128, 64, mirrored_uv));
  Material m;
  m.name = "test";
  m.base_color = vec3(0.6f, 0.5f, 0.4f);
  m.specular = 0.5f;
  m.shininess = 20.0f;
  m.pattern = pattern;
  m.pattern_cells = 6.0f;
  scene.materials.push_back(m);
  scene.instances.push_back(Instance{"sphere", 0, 0, Spatial{}});
  scene.camera.fov_y = glm::radians(40.0f);
  scene.ambient = vec3(0.05f);
  return scene;
}

gpu::RgbaImage mirrored_left_right(const gpu::RgbaImage& image) {
  gpu::RgbaImage out = image;
  for (uint32_t y = 0; y < image.height; ++y) {
    for (uint32_t x = 0; x < image.width; ++x) {
      std::copy_n(image.pixel(image.width - 1 - x, y), 4, out.pixel(x, y));
    }
  }
  return out;
}

TEST_F(OffscreenRendererTest, CentrePixelMatchesAnalyticPhong) {
  Scene scene = single_sphere(false, NormalPattern::none);
  scene.camera.camera_to_world = look_at(vec3(0, 0, 4), vec3(0));
  scene.light.direction_to_light = glm::normalize(vec3(0.3f, 0.4f, 1.0f));
  scene.light.color = vec3(0.9f);
  GpuScene gpu_scene(context(), scene);
  OffscreenRenderer renderer(context(), {129, 129});
  const gpu::RgbaImage image = renderer.render(gpu_scene, scene);

  // At the image centre the camera sees (0, 0, 1): N = V = +z, so N.L = L.z and R.V = L.z.
  const Material& m = scene.materials[0];
  const float n_dot_l = scene.light.direction_to_light.z;
  const vec3 expected = m.base_color * (scene.ambient + n_dot_l * scene.light.color) +
                        m.specular * std::pow(n_dot_l, m.shininess) * scene.light.color;
  const uint8_t* centre = image.pixel(64, 64);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(centre[c], srgb_byte(expected[c]), 2) << "channel " << c;
  }
  // A corner shows the clear colour, not the sphere.
  EXPECT_LT(std::abs(int(image.pixel(0, 0)[0]) - int(srgb_byte(0.16f))), 2);
}

TEST_F(OffscreenRendererTest, PointAndSpotLightsFollowGltfFalloffInBothPipelines) {
  // A point light 2 units in front of the sphere's nearest point: N.L = 1, R.V = 1 at the image
  // centre, and glTF's inverse-square falloff gives intensity / 4 there.
  Scene scene = single_sphere(false, NormalPattern::none);
  scene.camera.camera_to_world = look_at(vec3(0, 0, 4), vec3(0));
  PunctualLight point;
  point.type = LightType::point;
  point.position = vec3(0, 0, 3);
  point.intensity = 2.0f;
  point.color = vec3(1.0f, 0.8f, 0.6f);
  scene.lights = {point};
  const Material& m = scene.materials[0];
  const vec3 radiance = point.color * point.intensity / 4.0f;
  const vec3 expected = m.base_color * (scene.ambient + radiance) + m.specular * radiance;
  GpuScene gpu_scene(context(), scene);
  OffscreenRenderer renderer(context(), {129, 129});
  for (TangentPath tangents : {TangentPath::quat, TangentPath::tbn}) {
    const gpu::RgbaImage image = renderer.render(gpu_scene, scene, nullptr, tangents);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(image.pixel(64, 64)[c], srgb_byte(expected[c]), 2) << "channel " << c;
  }
  // A spot light at the same place, its axis turned by theta from the centre pixel's direction:
  // glTF's cone factor smoothstep(cos outer, cos inner, cos theta) at the centre, inside the
  // inner cone (full), between the cones (partial) and outside (ambient only), in every pipeline.
  for (float theta : {0.0f, 0.35f, 0.6f}) {
    PunctualLight spot = point;
    spot.type = LightType::spot;
    spot.inner_cone = 0.2f;
    spot.outer_cone = 0.5f;
    spot.direction = vec3(std::sin(theta), 0.0f, -std::cos(theta));
    scene.lights = {spot};
    const float e0 = std::cos(spot.outer_cone), e1 = std::cos(spot.inner_cone);
    const float u = std::clamp((std::cos(theta) - e0) / (e1 - e0), 0.0f, 1.0f);
    const float cone = u * u * (3.0f - 2.0f * u);
    const vec3 spot_radiance = radiance * cone;
    const vec3 spot_expected =
        m.base_color * (scene.ambient + spot_radiance) + m.specular * spot_radiance;
    GpuScene spot_scene(context(), scene);
    for (auto [tangents, path] : {std::pair{TangentPath::quat, LightingPath::forward},
                              std::pair{TangentPath::tbn, LightingPath::forward},
                              std::pair{TangentPath::quat, LightingPath::deferred}}) {
      const gpu::RgbaImage image = renderer.render(spot_scene, scene, nullptr, tangents, path);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(image.pixel(64, 64)[c], srgb_byte(spot_expected[c]), 2)
            << "theta " << theta << " cone factor " << cone << " channel " << c << " "
            << to_string(tangents) << " " << to_string(path);
    }
  }
}

// The mirrored-UV sphere seen along +x, lit by a light in the mirror plane (z = 0): geometry, UVs
// and normal map are symmetric, so the picture must be left-right symmetric. It is only when the
// handedness bit flips the tangent on the mirrored half (Algorithm 2.1, step 6).
struct SymmetryResult {
  image_metric::Comparison comparison;
  gpu::RgbaImage image;
};

SymmetryResult render_symmetry(gpu::Context& context, bool force_right_handed) {
  Scene scene = single_sphere(true, NormalPattern::bumps);
  if (force_right_handed) {
    for (TangentFrame& f : scene.meshes[0].tangent_frames) f.handedness = 1.0f;
  }
  scene.camera.camera_to_world = look_at(vec3(4, 0, 0), vec3(0));
  scene.light.direction_to_light = glm::normalize(vec3(0.5f, 0.8f, 0.0f));
  // No shadow: the shadow map's texel grid is not symmetric about the mirror plane, so the
  // sphere's self-shadow edge aliases differently on its two halves (0.33% of the pixels).
  scene.light.casts_shadows = false;
  GpuScene gpu_scene(context, scene);
  OffscreenRenderer renderer(context, {256, 256});
  gpu::RgbaImage image = renderer.render(gpu_scene, scene);
  const image_metric::Tolerance tolerance{8, 0.002};
  return {image_metric::compare(image, mirrored_left_right(image), tolerance), std::move(image)};
}

TEST_F(OffscreenRendererTest, MirroredUvSphereRendersSymmetric) {
  const SymmetryResult result = render_symmetry(context(), false);
  std::printf("mirror symmetry with handedness: %s\n",
              result.comparison.summary({8, 0.002}).c_str());
  EXPECT_TRUE(result.comparison.passed) << result.comparison.summary({8, 0.002});
  // A blank picture is symmetric too: the sphere must be there.
  EXPECT_GT(test::covered_fraction(result.image), 0.2);
}

TEST_F(OffscreenRendererTest, IgnoringHandednessBreaksTheSymmetry) {
  // The negative control of the test above: same scene, handedness forced to +1.
  const SymmetryResult result = render_symmetry(context(), true);
  std::printf("mirror symmetry without handedness: %s\n",
              result.comparison.summary({8, 0.002}).c_str());
  EXPECT_FALSE(result.comparison.passed);
  EXPECT_GT(result.comparison.failing_fraction, 0.02);
}

TEST_F(OffscreenRendererTest, DefaultSceneRendersAtSeveralSizes) {
  const Scene scene = make_default_scene();
  GpuScene gpu_scene(context(), scene);
  for (VkExtent2D size : {VkExtent2D{64, 48}, VkExtent2D{333, 17}}) {
    OffscreenRenderer renderer(context(), size);
    FrameTiming timing;
    const gpu::RgbaImage image = renderer.render(gpu_scene, scene, &timing);
    EXPECT_EQ(image.width, size.width);
    EXPECT_EQ(image.height, size.height);
    EXPECT_GT(timing.cpu_ms, 0.0);
    // The scene drawn at that size: covered, and as the deferred pipeline draws it.
    EXPECT_GT(test::covered_fraction(image), test::kMinimumCoverage);
    const gpu::RgbaImage deferred =
        renderer.render(gpu_scene, scene, nullptr, TangentPath::quat, LightingPath::deferred);
    const auto c = image_metric::compare(image, deferred, test::kAgreement);
    EXPECT_TRUE(c.passed) << size.width << "x" << size.height << ": "
                          << c.summary(test::kAgreement);
  }
}

TEST_F(OffscreenRendererTest, BadSceneIsRefusedBeforeUpload) {
  Scene scene = single_sphere(false, NormalPattern::none);
  scene.instances[0].material = 7;
  try {
    GpuScene gpu_scene(context(), scene);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "scene 'single sphere', instance 'sphere': material 7 does not exist");
  }
}

}  // namespace
}  // namespace versor::render
