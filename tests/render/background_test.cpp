// What the pixels no surface covers show: with `background = environment`, the environment's
// radiance along each pixel's ray (an analytic environment, its value computed on the CPU from
// the ray through the camera spatial); with the flat background, its colour; in both lighting
// paths and both tangent paths.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "gpu_test.h"
#include "pipelines.h"
#include "sphere_scene.h"
#include "srgb.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/render/resources/environment.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/camera.h"

namespace versor::render {
namespace {

using BackgroundTest = test::GpuTest;

constexpr VkExtent2D kSize{96, 64};

// Smooth in the direction, so that the prefiltered chain's bilinear lookup reproduces it.
vec3 analytic_radiance(vec3 d) {
  return vec3(0.3f + 0.25f * d.x, 0.4f + 0.3f * d.y, 0.5f - 0.2f * d.z);
}

EnvironmentImage analytic_environment() {
  EnvironmentImage image;
  image.name = "analytic environment";
  image.width = 256;
  image.height = 128;
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x)
      image.radiance.push_back(analytic_radiance(environment_direction(image, float(x), float(y))));
  return image;
}

// A small sphere in the middle; the camera turned so that the rays cover much of the sphere of
// directions' variation.
Scene small_sphere() {
  Scene scene;
  scene.name = "background";
  scene.shading = ShadingModel::pbr;
  scene.meshes.push_back(uv_sphere(0.3f, 32, 16, false));
  scene.materials.push_back(Material{});
  scene.instances.push_back(Instance{"sphere", 0, 0, Spatial{}});
  scene.camera.fov_y = glm::radians(70.0f);
  scene.camera.camera_to_world = look_at(vec3(1.5f, 1.0f, 3.0f), vec3(0.0f));
  return scene;
}

TEST_F(BackgroundTest, EnvironmentAndFlatBackgroundsShowWhatTheySay) {
  const Scene scene = small_sphere();
  GpuScene gpu_scene(context(), scene,
                     std::make_shared<const Environment>(context(), analytic_environment()));
  OffscreenRenderer renderer(context(), kSize);
  const uint32_t corners[][2] = {{3, 3}, {90, 4}, {5, 58}, {88, 60}, {48, 5}, {10, 32}};
  for (auto [kind, path] : test::kAllPipelines) {
    const std::string where = to_string(kind) + " " + to_string(path);
    ViewOptions environment;
    environment.environment_background = true;
    ViewOptions flat;
    flat.environment_background = false;
    flat.background = vec3(0.1f, 0.6f, 0.3f);
    const auto sky = renderer.render(gpu_scene, scene, nullptr, kind, path, {}, environment);
    const auto plain = renderer.render(gpu_scene, scene, nullptr, kind, path, {}, flat);
    float worst = 0.0f;
    for (auto [x, y] : corners) {
      const vec3 expected =
          analytic_radiance(test::pixel_ray(scene, kSize.width, kSize.height, x, y));
      for (int c = 0; c < 3; ++c) {
        const float d = std::abs(float(sky.pixel(x, y)[c]) - test::srgb_255(expected[c]));
        worst = std::max(worst, d);
        EXPECT_LE(d, 3.0f) << where << " pixel " << x << "," << y << " channel " << c;
        EXPECT_NEAR(plain.pixel(x, y)[c], test::srgb_255(flat.background[c]), 1.0f)
            << where << " pixel " << x << "," << y << " channel " << c;
      }
    }
    std::printf("%-14s environment background within %.1f/255 of the ray's radiance\n",
                where.c_str(), double(worst));
  }
}

}  // namespace
}  // namespace versor::render
