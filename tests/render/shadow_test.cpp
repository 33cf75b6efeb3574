// Shadows against geometry: a square card over a plane, seen straight down by an orthographic
// camera, under a directional light and under a spot light. Where the card's shadow falls is
// known exactly (the card translated along the light, or projected from the spot's position);
// the test finds the lit-to-shadowed edge in the picture along lines across it and compares it
// with where the geometry puts it. Also: an unoccluded plane lit from 0 to 80 degrees shows no
// shadowed pixel (acne); a card just above the plane still casts (peter-panning); the quaternion
// and reference pipelines and forward and deferred agree on shadowed pictures; and shadows off
// gives the unshadowed picture.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "gpu_test.h"
#include "image_metric.h"
#include "versor/geometry/hemisphere.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/render/offscreen_renderer.h"
#include "versor/scene/default_scene.h"

namespace versor::render {
namespace {

using ShadowTest = test::GpuTest;

constexpr VkExtent2D kSize{320, 240};

// Shadows on whatever VERSOR_SHADOWS says (the test suite turns them off for the other tests).
// fine: one cascade over the 15 units the card scenes span, in a 1024-texel tile, so that a
// shadow texel is smaller than a pixel of the pictures and edges can be placed to 1 or 2 pixels.
GpuSceneOptions shadowed(bool fine = false) {
  GpuSceneOptions options;
  options.shadows.enabled = true;
  if (fine) {
    options.shadows.tile_size = 1024;
    options.shadows.cascades = 1;
    options.shadows.max_distance = 15.0f;
  }
  return options;
}

Material plain(const char* name, vec3 color) {
  Material m;
  m.name = name;
  m.base_color = color;
  m.specular = 0.0f;  // no highlight: lit and shadowed are two flat levels
  m.double_sided = true;
  return m;
}

// A 12 x 12 plane at y = 0 and, unless card_height < 0, a 1 x 1 card at that height, centred on
// the y axis; the camera looks straight down at (look_x, 0, 0) with 2.5 units above and below.
Scene card_scene(float card_height, float look_x) {
  Scene scene;
  scene.name = "card over a plane";
  scene.meshes = {ground_plane(12.0f, 1.0f), ground_plane(1.0f, 1.0f)};
  for (Mesh& mesh : scene.meshes) make_hemisphere_consistent(mesh);
  scene.materials = {plain("plane", vec3(0.8f)), plain("card", vec3(0.3f, 0.5f, 0.8f))};
  scene.instances = {{"plane", 0, 0, Spatial{}}};
  if (card_height >= 0.0f)
    scene.instances.push_back(
        {"card", 1, 1, Spatial{quat(1, 0, 0, 0), vec3(0, card_height, 0), 1}});
  scene.camera.camera_to_world =
      look_at(vec3(look_x, 10.0f, 0.0f), vec3(look_x, 0.0f, 0.0f), vec3(0.0f, 0.0f, -1.0f));
  scene.camera.orthographic = true;
  scene.camera.half_height = 2.5f;
  scene.camera.near_plane = 0.1f;
  scene.camera.far_plane = 20.0f;
  scene.ambient = vec3(0.1f);
  return scene;
}

// Pixel coordinates (x right, y down, texel centres at .5) of a world point.
vec2 pixel_of(const Scene& scene, const vec3& world) {
  const vec4 clip =
      project_view(scene.camera.projection_parameters(float(kSize.width) / float(kSize.height)),
                   scene.camera.camera_to_world.apply_inverse_point(world));
  const vec2 ndc = vec2(clip) / clip.w;
  return (ndc * 0.5f + 0.5f) * vec2(kSize.width, kSize.height);
}

float luminance(const gpu::RgbaImage& image, int x, int y) {
  const uint8_t* p = image.pixel(uint32_t(x), uint32_t(y));
  return (float(p[0]) + float(p[1]) + float(p[2])) / 3.0f;
}

// Along the world segment from `lit` (a point on the lit plane) to `shadowed` (one in the
// shadow), the distance in pixels from `lit` to where the brightness crosses halfway between the
// two ends' levels.
float edge_pixels_from(const gpu::RgbaImage& image, const Scene& scene, const vec3& lit,
                       const vec3& shadowed) {
  const vec2 a = pixel_of(scene, lit), b = pixel_of(scene, shadowed);
  const float length = glm::length(b - a);
  // Bilinear between pixel centres, so that the crossing is found to a fraction of a pixel.
  const auto at = [&](float t) {
    const vec2 p = a + (b - a) * (t / length) - 0.5f;
    const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
    const float fx = p.x - float(x), fy = p.y - float(y);
    return glm::mix(glm::mix(luminance(image, x, y), luminance(image, x + 1, y), fx),
                    glm::mix(luminance(image, x, y + 1), luminance(image, x + 1, y + 1), fx), fy);
  };
  const float high = at(0.0f), low = at(length), half = 0.5f * (high + low);
  EXPECT_GT(high - low, 40.0f) << "no shadow to measure";
  for (float t = 0.0f; t < length; t += 0.05f)
    if (at(t) < half) return t;
  return length;
}

gpu::RgbaImage render(gpu::Context& context, const Scene& scene,
                      TangentPath kind = TangentPath::quat,
                      LightingPath path = LightingPath::forward, bool shadows = true) {
  OffscreenRenderer renderer(context, kSize);
  GpuScene gpu(context, scene, nullptr, shadowed(true));
  ViewOptions view;
  view.shadows = shadows;
  return renderer.render(gpu, scene, nullptr, kind, path, {}, view);
}

// A directional light shining along (2, -1, 0): the card at height 1 shadows x in [1.5, 2.5],
// z in [-0.5, 0.5] of the plane.
TEST_F(ShadowTest, DirectionalShadowEdgesAreWhereTheGeometryPutsThem) {
  Scene scene = card_scene(1.0f, 1.0f);
  scene.light.direction_to_light = glm::normalize(vec3(-2.0f, 1.0f, 0.0f));
  for (const LightingPath path : {LightingPath::forward, LightingPath::deferred}) {
    const gpu::RgbaImage image = render(context(), scene, TangentPath::quat, path);
    const float px_per_unit = pixel_of(scene, vec3(1, 0, 0)).x - pixel_of(scene, vec3(0, 0, 0)).x;
    // Each edge approached from the lit side, 0.6 units out, along a line across it.
    struct Edge {
      vec3 lit, shadowed, expected;
    };
    const Edge edges[] = {{vec3(3.1f, 0, 0), vec3(2.0f, 0, 0), vec3(2.5f, 0, 0)},
                          {vec3(2.0f, 0, 1.1f), vec3(2.0f, 0, 0), vec3(2.0f, 0, 0.5f)},
                          {vec3(2.0f, 0, -1.1f), vec3(2.0f, 0, 0), vec3(2.0f, 0, -0.5f)}};
    for (const Edge& e : edges) {
      const float measured = edge_pixels_from(image, scene, e.lit, e.shadowed);
      const float expected = glm::length(e.expected - e.lit) * px_per_unit;
      std::printf("%s: edge at %.2f px from the lit point, geometry says %.2f\n",
                  to_string(path).c_str(), double(measured), double(expected));
      EXPECT_NEAR(measured, expected, 2.0f) << to_string(path);
    }
  }
}

// A spot light at (-2, 3, 0) aimed at (1, 0, 0): the card at height 1 projects from it onto
// x_s = 1.5 x + 1, z_s = 1.5 z, so its shadow spans x in [0.25, 1.75], z in [-0.75, 0.75].
TEST_F(ShadowTest, SpotShadowEdgesAreWhereTheGeometryPutsThem) {
  Scene scene = card_scene(1.0f, 1.0f);
  PunctualLight spot;
  spot.type = LightType::spot;
  spot.position = vec3(-2.0f, 3.0f, 0.0f);
  spot.direction = glm::normalize(vec3(3.0f, -3.0f, 0.0f));
  spot.outer_cone = 0.9f;
  spot.inner_cone = 0.8f;
  spot.intensity = 12.0f;
  scene.lights = {spot};
  const gpu::RgbaImage image = render(context(), scene);
  const float px_per_unit = pixel_of(scene, vec3(1, 0, 0)).x - pixel_of(scene, vec3(0, 0, 0)).x;
  struct Edge {
    vec3 lit, shadowed, expected;
  };
  const Edge edges[] = {{vec3(2.3f, 0, 0), vec3(1.2f, 0, 0), vec3(1.75f, 0, 0)},
                        {vec3(1.2f, 0, 1.3f), vec3(1.2f, 0, 0), vec3(1.2f, 0, 0.75f)},
                        {vec3(1.2f, 0, -1.3f), vec3(1.2f, 0, 0), vec3(1.2f, 0, -0.75f)}};
  for (const Edge& e : edges) {
    const float measured = edge_pixels_from(image, scene, e.lit, e.shadowed);
    const float expected = glm::length(e.expected - e.lit) * px_per_unit;
    std::printf("spot: edge at %.2f px from the lit point, geometry says %.2f\n", double(measured),
                double(expected));
    EXPECT_NEAR(measured, expected, 2.0f);
  }
}

// Nothing occludes the plane: lit from straight above to 80 degrees off its normal, the shadowed
// picture must be the unshadowed one (no acne), in both pipelines.
TEST_F(ShadowTest, AnUnoccludedPlaneHasNoShadowedPixelUpToEightyDegrees) {
  for (const float degrees : {0.0f, 30.0f, 60.0f, 70.0f, 80.0f}) {
    Scene scene = card_scene(-1.0f, 0.0f);
    const float a = glm::radians(degrees);
    scene.light.direction_to_light = vec3(std::sin(a), std::cos(a), 0.3f * std::sin(a));
    scene.light.direction_to_light = glm::normalize(scene.light.direction_to_light);
    for (const LightingPath path : {LightingPath::forward, LightingPath::deferred}) {
      const auto with = render(context(), scene, TangentPath::quat, path, true);
      const auto without = render(context(), scene, TangentPath::quat, path, false);
      const auto c = image_metric::compare(without, with, {2, 0.0});
      std::printf("plane lit at %2.0f degrees, %s: %s\n", double(degrees), to_string(path).c_str(),
                  c.summary({2, 0.0}).c_str());
      EXPECT_TRUE(c.passed) << degrees << " degrees, " << to_string(path);
    }
  }
}

// A card 0.05 above the plane under a light 60 degrees off vertical: its shadow begins where
// the geometry puts it (0.087 beyond the card's edge), not detached from it.
TEST_F(ShadowTest, AThinGapStillCastsAtTheContact) {
  Scene scene = card_scene(0.05f, 0.5f);
  const float a = glm::radians(60.0f);
  scene.light.direction_to_light = vec3(-std::sin(a), std::cos(a), 0.0f);
  const gpu::RgbaImage image = render(context(), scene);
  const float px_per_unit = pixel_of(scene, vec3(1, 0, 0)).x - pixel_of(scene, vec3(0, 0, 0)).x;
  const float shift = 0.05f * std::tan(a);
  // The shadow's far edge, from the lit side beyond it.
  const float measured =
      edge_pixels_from(image, scene, vec3(1.2f, 0, 0), vec3(0.5f + 0.5f * shift, 0, 0));
  const float expected = (1.2f - (0.5f + shift)) * px_per_unit;
  std::printf("thin gap: far edge %.2f px from the lit point, geometry says %.2f\n",
              double(measured), double(expected));
  EXPECT_NEAR(measured, expected, 2.0f);
}

// A point light in the middle of a closed room (six walls 3 units away, facing it) with a small
// card 1 unit from it towards each wall: every wall shows its card's shadow in its middle and is
// lit around it, so each of the cube's six views casts, each through its own rotation.
TEST_F(ShadowTest, EveryFaceOfAPointLightsCubeCasts) {
  Scene scene;
  scene.name = "point light in a room";
  scene.meshes = {ground_plane(6.0f, 1.0f), ground_plane(0.5f, 1.0f)};
  for (Mesh& mesh : scene.meshes) make_hemisphere_consistent(mesh);
  scene.materials = {plain("wall", vec3(0.8f)), plain("card", vec3(0.8f, 0.3f, 0.3f))};
  const vec3 light(0.0f, 1.0f, 0.0f);
  const vec3 axes[6] = {vec3(1, 0, 0),  vec3(-1, 0, 0), vec3(0, 1, 0),
                        vec3(0, -1, 0), vec3(0, 0, 1),  vec3(0, 0, -1)};
  for (const vec3& axis : axes) {
    // The plane's +y turned to face the light from `distance` along the axis.
    const auto facing = [&](float distance) {
      const vec3 from(0.0f, 1.0f, 0.0f), to = -axis;
      const float c = glm::dot(from, to);
      const quat q = c < -0.999f ? quat(0.0f, 1.0f, 0.0f, 0.0f)
                                 : glm::normalize(quat(1.0f + c, glm::cross(from, to)));
      return Spatial{q, light + distance * axis, 1.0f};
    };
    scene.instances.push_back({"wall", 0, 0, facing(3.0f)});
    scene.instances.push_back({"card", 1, 1, facing(1.0f)});
  }
  PunctualLight bulb;
  bulb.type = LightType::point;
  bulb.position = light;
  bulb.intensity = 20.0f;
  scene.lights = {bulb};
  scene.ambient = vec3(0.05f);
  scene.camera.fov_y = glm::radians(90.0f);
  scene.camera.near_plane = 0.05f;
  OffscreenRenderer renderer(context(), {64, 64});
  GpuScene gpu(context(), scene, nullptr, shadowed());
  for (size_t f = 0; f < 6; ++f) {
    // From between the card and the wall, looking at the wall's middle.
    const vec3 up = std::abs(axes[f].y) > 0.5f ? vec3(0, 0, 1) : vec3(0, 1, 0);
    scene.camera.camera_to_world = look_at(light + 2.0f * axes[f], light + 3.0f * axes[f], up);
    const gpu::RgbaImage image = renderer.render(gpu, scene);
    const float middle = luminance(image, 32, 32), rim = luminance(image, 2, 32);
    std::printf("cube face %zu: wall %.0f in the card's shadow, %.0f beside it\n", f,
                double(middle), double(rim));
    EXPECT_LT(middle + 40.0f, rim) << "face " << f << ": no shadow in the middle of its wall";
  }
  ASSERT_EQ(gpu.shadows().plan().views.size(), 6u);
}

// The shadowed default scene: forward against deferred, and the quaternion pipeline (spatials)
// against the reference one (matrices), within the agreement threshold of every other picture.
TEST_F(ShadowTest, PipelinesAgreeOnTheShadowedDefaultScene) {
  const Scene scene = make_default_scene();
  constexpr image_metric::Tolerance kAgreement{5, 0.0025};
  OffscreenRenderer renderer(context(), kSize);
  GpuScene gpu(context(), scene, nullptr, shadowed());
  const auto quat = renderer.render(gpu, scene);
  const auto deferred =
      renderer.render(gpu, scene, nullptr, TangentPath::quat, LightingPath::deferred);
  const auto tbn = renderer.render(gpu, scene, nullptr, TangentPath::tbn);
  const auto tbn_deferred =
      renderer.render(gpu, scene, nullptr, TangentPath::tbn, LightingPath::deferred);
  EXPECT_EQ(gpu.shadows().plan().views.size(), 3u);  // the rig's three cascades
  ViewOptions off;
  off.shadows = false;
  const auto unshadowed =
      renderer.render(gpu, scene, nullptr, TangentPath::quat, LightingPath::forward, {}, off);
  const auto paths = image_metric::compare(quat, deferred, kAgreement);
  const auto frames = image_metric::compare(quat, tbn, kAgreement);
  const auto tbn_paths = image_metric::compare(tbn, tbn_deferred, kAgreement);
  const auto shown = image_metric::compare(unshadowed, quat, kAgreement);
  std::printf(
      "shadowed default scene: deferred vs forward %s\n quat vs tbn %s\n tbn deferred vs "
      "forward %s\n vs shadows off %s\n",
      paths.summary(kAgreement).c_str(), frames.summary(kAgreement).c_str(),
      tbn_paths.summary(kAgreement).c_str(), shown.summary(kAgreement).c_str());
  EXPECT_TRUE(paths.passed);
  EXPECT_TRUE(frames.passed);
  EXPECT_TRUE(tbn_paths.passed);
  EXPECT_FALSE(shown.passed) << "the shadows are not drawn";
}

}  // namespace
}  // namespace versor::render
