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
#include <optional>
#include <span>

#include "agreement.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "path_pictures.h"
#include "versor/geometry/hemisphere.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/geometry/skinning.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/animation.h"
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

// Pixel coordinates (x right, y down, texel centres at .5) of a world point in a picture of
// `size`.
vec2 pixel_of(const Scene& scene, const vec3& world, VkExtent2D size = kSize) {
  const vec4 clip =
      project_view(scene.camera.projection_parameters(float(size.width) / float(size.height)),
                   scene.camera.camera_to_world.apply_inverse_point(world));
  const vec2 ndc = vec2(clip) / clip.w;
  return (ndc * 0.5f + 0.5f) * vec2(size.width, size.height);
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
  const VkExtent2D size{image.width, image.height};
  const vec2 a = pixel_of(scene, lit, size), b = pixel_of(scene, shadowed, size);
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

// An edge of a shadow, approached from a lit point across it towards a shadowed one; `expected`
// is where the geometry puts it, on that line.
struct Edge {
  vec3 lit, shadowed, expected;
};

// The edge's distance from the lit point in pixels: measured, and as the geometry says.
struct EdgeMeasure {
  float measured, expected;
};

EdgeMeasure measure_edge(const gpu::RgbaImage& image, const Scene& scene, const Edge& e) {
  const VkExtent2D size{image.width, image.height};
  return {edge_pixels_from(image, scene, e.lit, e.shadowed),
          glm::length(pixel_of(scene, e.expected, size) - pixel_of(scene, e.lit, size))};
}

// Every edge within 2 pixels of where the geometry puts it.
void expect_edges(const gpu::RgbaImage& image, const Scene& scene, std::span<const Edge> edges,
                  const std::string& label) {
  for (const Edge& e : edges) {
    const EdgeMeasure m = measure_edge(image, scene, e);
    std::printf("%s: edge at %.2f px from the lit point, geometry says %.2f\n", label.c_str(),
                double(m.measured), double(m.expected));
    EXPECT_NEAR(m.measured, m.expected, 2.0f) << label;
  }
}

gpu::RgbaImage render(gpu::Context& context, const Scene& scene,
                      TangentPath tangents = TangentPath::quat,
                      LightingPath path = LightingPath::forward, bool shadows = true) {
  OffscreenRenderer renderer(context, kSize);
  GpuScene gpu(context, scene, nullptr, shadowed(true));
  ViewOptions view;
  view.shadows = shadows;
  return renderer.render(gpu, scene, nullptr, tangents, path, {}, view);
}

// A directional light shining along (2, -1, 0): the card at height 1 shadows x in [1.5, 2.5],
// z in [-0.5, 0.5] of the plane.
TEST_F(ShadowTest, DirectionalShadowEdgesAreWhereTheGeometryPutsThem) {
  Scene scene = card_scene(1.0f, 1.0f);
  scene.light.direction_to_light = glm::normalize(vec3(-2.0f, 1.0f, 0.0f));
  // Each edge approached from the lit side, 0.6 units out, along a line across it.
  const Edge edges[] = {{vec3(3.1f, 0, 0), vec3(2.0f, 0, 0), vec3(2.5f, 0, 0)},
                        {vec3(2.0f, 0, 1.1f), vec3(2.0f, 0, 0), vec3(2.0f, 0, 0.5f)},
                        {vec3(2.0f, 0, -1.1f), vec3(2.0f, 0, 0), vec3(2.0f, 0, -0.5f)}};
  for (const LightingPath path : {LightingPath::forward, LightingPath::deferred})
    expect_edges(render(context(), scene, TangentPath::quat, path), scene, edges, to_string(path));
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
  const Edge edges[] = {{vec3(2.3f, 0, 0), vec3(1.2f, 0, 0), vec3(1.75f, 0, 0)},
                        {vec3(1.2f, 0, 1.3f), vec3(1.2f, 0, 0), vec3(1.2f, 0, 0.75f)},
                        {vec3(1.2f, 0, -1.3f), vec3(1.2f, 0, 0), vec3(1.2f, 0, -0.75f)}};
  expect_edges(render(context(), scene), scene, edges, "spot");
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
  const float shift = 0.05f * std::tan(a);
  // The shadow's far edge, from the lit side beyond it.
  const EdgeMeasure m =
      measure_edge(render(context(), scene), scene,
                   {vec3(1.2f, 0, 0), vec3(0.5f + 0.5f * shift, 0, 0), vec3(0.5f + shift, 0, 0)});
  std::printf("thin gap: far edge %.2f px from the lit point, geometry says %.2f\n",
              double(m.measured), double(m.expected));
  EXPECT_NEAR(m.measured, m.expected, 2.0f);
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
  OffscreenRenderer renderer(context(), kSize);
  GpuScene gpu(context(), scene, nullptr, shadowed());
  const test::PathPictures drawn = test::draw_paths(renderer, gpu, scene);
  const auto tbn_deferred =
      renderer.render(gpu, scene, nullptr, TangentPath::tbn, LightingPath::deferred);
  EXPECT_EQ(gpu.shadows().plan().views.size(), 3u);  // the rig's three cascades
  ViewOptions off;
  off.shadows = false;
  const auto unshadowed =
      renderer.render(gpu, scene, nullptr, TangentPath::quat, LightingPath::forward, {}, off);
  const auto tbn_paths = image_metric::compare(drawn.tbn, tbn_deferred, test::kAgreement);
  const auto shown = image_metric::compare(unshadowed, drawn.quat, test::kAgreement);
  std::printf(
      "shadowed default scene: deferred vs forward %s\n quat vs tbn %s\n tbn deferred vs "
      "forward %s\n vs shadows off %s\n",
      drawn.lighting.summary(test::kAgreement).c_str(),
      drawn.tangents.summary(test::kAgreement).c_str(), tbn_paths.summary(test::kAgreement).c_str(),
      shown.summary(test::kAgreement).c_str());
  EXPECT_TRUE(drawn.lighting.passed);
  EXPECT_TRUE(drawn.tangents.passed);
  EXPECT_TRUE(tbn_paths.passed);
  EXPECT_FALSE(shown.passed) << "the shadows are not drawn";
}

// A row of 1 x 1 cards at height 1 along z from 8 to -40 (one long strip), under a light along
// (1, -1, 0): the strip's shadow runs across every cascade, its right edge at x = 1.5 all the way.
// A camera beside it looks down the strip. Along the strip the edge stays where the geometry
// puts it (within 1.5 pixels and the cascade's texel), lit and shadowed levels stay one level
// each, and at each cascade border the edge does not jump: no seam.
TEST_F(ShadowTest, CascadeBordersShowNoSeam) {
  constexpr VkExtent2D size{640, 480};
  Scene scene = card_scene(-1.0f, 0.0f);
  scene.meshes[0] = ground_plane(120.0f, 1.0f);
  make_hemisphere_consistent(scene.meshes[0]);
  for (int k = 0; k < 49; ++k)
    scene.instances.push_back(
        {"card", 1, 1, Spatial{quat(1, 0, 0, 0), vec3(0.0f, 1.0f, 7.5f - float(k)), 1}});
  scene.light.direction_to_light = glm::normalize(vec3(-1.0f, 1.0f, 0.0f));
  scene.camera = Camera{};
  scene.camera.camera_to_world = look_at(vec3(4.5f, 3.0f, 10.0f), vec3(0.5f, 0.0f, -6.0f));
  scene.camera.fov_y = 1.1f;
  scene.camera.near_plane = 0.1f;
  scene.camera.far_plane = 100.0f;
  GpuSceneOptions options;
  options.shadows.enabled = true;
  options.shadows.cascades = 3;
  options.shadows.max_distance = 40.0f;
  OffscreenRenderer renderer(context(), size);
  GpuScene gpu(context(), scene, nullptr, options);
  const gpu::RgbaImage image = renderer.render(gpu, scene);
  const ShadowPlan& plan = gpu.shadows().plan();
  ASSERT_EQ(plan.views.size(), 3u);
  const Spatial& eye = scene.camera.camera_to_world;
  const auto view_distance = [&](const vec3& p) { return -eye.apply_inverse_point(p).z; };
  // A shadow map places an edge to about one of its texels, and the normal offset moves it by up
  // to one more: at distance d, the largest texel of the cascades that shade there (two in a
  // blend band), in pixels across the edge.
  const auto texel_pixels = [&](float d, const vec3& edge) {
    float texel = 0.0f;
    for (const ShadowView& v : plan.views)
      if (d <= v.cascade_end) {
        texel = std::max(texel, v.texel_world);
        if (d <= v.cascade_end - v.cascade_blend) break;
      }
    const float px_per_unit =
        glm::length(pixel_of(scene, edge + vec3(0.1f, 0, 0), size) - pixel_of(scene, edge, size)) /
        0.1f;
    return texel * px_per_unit;
  };
  const auto in_picture = [&](const vec3& p) {
    const vec2 px = pixel_of(scene, p, size);
    return px.x >= 2.0f && px.y >= 2.0f && px.x < float(size.width) - 2.0f &&
           px.y < float(size.height) - 2.0f;
  };
  const auto level = [&](const vec3& p) {
    const vec2 px = pixel_of(scene, p, size);
    return luminance(image, int(px.x), int(px.y));
  };
  float lit_min = 255.0f, lit_max = 0.0f, dark_min = 255.0f, dark_max = 0.0f, worst = 0.0f;
  // Both long edges: x = 1.5 (from the lit plane beyond it) and x = 0.5 (from the lit strip
  // between the cards' picture and their shadow). Per edge, (view distance, error in pixels).
  const float edges[2][2] = {{1.5f, 2.3f}, {0.5f, -0.3f}};
  std::vector<std::pair<float, float>> along[2];
  for (int e = 0; e < 2; ++e) {
    const float edge_x = edges[e][0], lit_x = edges[e][1];
    for (float z = 6.0f; z > -30.0f; z -= 0.25f) {
      const vec3 edge(edge_x, 0.0f, z), lit(lit_x, 0.0f, z), dark(1.0f, 0.0f, z);
      const float d = view_distance(edge);
      if (d > options.shadows.max_distance - 1.0f) break;
      if (!in_picture(lit) || !in_picture(dark)) continue;
      const EdgeMeasure m = measure_edge(image, scene, {lit, dark, edge});
      const float allowed = 1.5f + 2.0f * texel_pixels(d, edge);
      EXPECT_NEAR(m.measured, m.expected, allowed) << "edge x = " << edge_x << ", z " << z;
      worst = std::max(worst, std::abs(m.measured - m.expected));
      along[e].push_back({d, m.measured - m.expected});
      const float lit_level = level(lit), dark_level = level(dark);
      lit_min = std::min(lit_min, lit_level), lit_max = std::max(lit_max, lit_level);
      dark_min = std::min(dark_min, dark_level), dark_max = std::max(dark_max, dark_level);
    }
  }
  std::printf(
      "cascades end at %.1f, %.1f, %.1f; edges worst %.2f px off over %zu + %zu lines; lit "
      "%.0f-%.0f, shadowed %.0f-%.0f\n",
      double(plan.views[0].cascade_end), double(plan.views[1].cascade_end),
      double(plan.views[2].cascade_end), double(worst), along[0].size(), along[1].size(),
      double(lit_min), double(lit_max), double(dark_min), double(dark_max));
  EXPECT_LE(lit_max - lit_min, 2.0f) << "the lit plane changes level along the strip";
  EXPECT_LE(dark_max - dark_min, 2.0f) << "the shadow changes level along the strip";
  EXPECT_GT(lit_min, dark_max + 40.0f);
  // At each of the two inner borders, on each edge: the error just before it and just after.
  for (int e = 0; e < 2; ++e) {
    ASSERT_FALSE(along[e].empty());
    std::printf("edge x = %.1f measured from %.1f to %.1f units from the camera\n",
                double(edges[e][0]), double(along[e].front().first), double(along[e].back().first));
    for (uint32_t c = 0; c + 1 < plan.views.size(); ++c) {
      const float border = plan.views[c].cascade_end;
      float before = 0.0f, after = 0.0f;
      bool seen_before = false, seen_after = false;
      for (const auto& [d, error] : along[e]) {
        if (d <= border && d > border - 0.6f) before = error, seen_before = true;
        if (d > border && !seen_after) after = error, seen_after = true;
      }
      ASSERT_TRUE(seen_before && seen_after)
          << "border " << c << " at " << border << " is not along edge " << e;
      std::printf("edge x = %.1f, border %u at %.1f: %.2f px off before, %.2f after\n",
                  double(edges[e][0]), c, double(border), double(before), double(after));
      EXPECT_LT(std::abs(after - before), 1.5f) << "the edge jumps at border " << c;
    }
  }
}

// A skinned tube 2 units above the plane, its far half swinging 0 -> 90 degrees about the
// vertical in one second of animation, under a light from above. The camera's near plane leaves
// the tube out of the picture: only its shadow is seen. The shadow moves with the animation (the
// pictures at 0 and 1 second differ) and is the one the same pose casts when the CPU skins it
// into a plain mesh (forward and deferred, quaternion and reference).
// cpu_posed_for: the tube posed on the CPU into a plain mesh as that frame tangents's skinning pass
// poses it (dual quaternions; linear blending for the reference), instead of skinned.
Scene swinging_tube(float time, std::optional<TangentPath> cpu_posed_for = {}) {
  Scene scene = card_scene(-1.0f, 0.0f);
  Mesh tube = skinned_tube(2.0f, 0.15f, 33, 12, 2);
  make_hemisphere_consistent(tube);
  scene.materials.push_back(plain("tube", vec3(0.8f, 0.5f, 0.2f)));
  Node root, tip;
  root.name = "root";
  root.rest.translation = vec3(-0.5f, 2.0f, 0.0f);
  root.local = Spatial{quat(1, 0, 0, 0), root.rest.translation, 1.0f};
  tip.name = "tip";
  tip.parent = 0;
  tip.rest.translation = vec3(1.0f, 0.0f, 0.0f);
  tip.local = Spatial{quat(1, 0, 0, 0), tip.rest.translation, 1.0f};
  scene.nodes = {root, tip};
  AnimationChannel swing;
  swing.node = 1;
  swing.path = AnimationPath::rotation;
  swing.times = {0.0f, 1.0f};
  const quat end = glm::angleAxis(glm::radians(90.0f), vec3(0, 1, 0));
  swing.values = {vec4(0, 0, 0, 1), vec4(end.x, end.y, end.z, end.w)};
  scene.animations.push_back(Animation{"swing", {swing}, 0.0f, 1.0f});
  scene.skins.push_back(Skin{"tube skin",
                             {0, 1},
                             {Spatial{quat(1, 0, 0, 0), vec3(-0.5f, 0, 0), 1.0f},
                              Spatial{quat(1, 0, 0, 0), vec3(-1.5f, 0, 0), 1.0f}}});
  pose_scene(scene, 0, time, false);
  if (cpu_posed_for) {
    const std::vector<Spatial> bones = bone_spatials(scene, scene.skins[0]);
    std::vector<glm::mat4> matrices;
    for (const Spatial& b : bones) matrices.push_back(to_mat4(b));
    const DualQuatSkinned dq = skin_dual_quaternion(tube, bones);
    const LinearSkinned lbs = skin_linear(tube, matrices);
    tube.tangent_frames = dq.tangent_frames;
    if (*cpu_posed_for == TangentPath::quat) {
      tube.positions = dq.positions;
    } else {
      tube.positions = lbs.positions;
      tube.reference_normals = lbs.normals;
      tube.reference_tangents = lbs.tangents;
    }
    tube.influences = {};
    scene.skins.clear();
    scene.animations.clear();
  }
  scene.meshes.push_back(std::move(tube));
  Instance instance{"tube", 2, 2, Spatial{}, -1};
  instance.skin = cpu_posed_for ? -1 : 0;
  scene.instances.push_back(instance);
  scene.light.direction_to_light = glm::normalize(vec3(0.2f, 1.0f, 0.1f));
  // Looking straight down from 10 units up; the near plane at 9 leaves out all above y = 1.
  scene.camera.near_plane = 9.0f;
  return scene;
}

TEST_F(ShadowTest, SkinnedCastersMoveTheirShadowsWithTheAnimation) {
  OffscreenRenderer renderer(context(), kSize);
  const auto picture = [&](const Scene& scene, TangentPath tangents, LightingPath path) {
    GpuScene gpu(context(), scene, nullptr, shadowed(true));
    return renderer.render(gpu, scene, nullptr, tangents, path);
  };
  const Scene rest = swinging_tube(0.0f), swung = swinging_tube(1.0f);
  const auto at_rest = picture(rest, TangentPath::quat, LightingPath::forward);
  const auto moved = picture(swung, TangentPath::quat, LightingPath::forward);
  const auto motion = image_metric::compare(at_rest, moved, test::kAgreement);
  std::printf("swinging tube's shadow, 0 s against 1 s: %s\n",
              motion.summary(test::kAgreement).c_str());
  EXPECT_FALSE(motion.passed) << "the shadow did not move with the animation";
  for (const TangentPath tangents : {TangentPath::quat, TangentPath::tbn}) {
    const Scene cpu = swinging_tube(1.0f, tangents);
    for (const LightingPath path : {LightingPath::forward, LightingPath::deferred}) {
      const auto gpu_skinned = picture(swung, tangents, path);
      const auto cpu_posed = picture(cpu, tangents, path);
      const auto c = image_metric::compare(cpu_posed, gpu_skinned, test::kAgreement);
      std::printf("%s %s: GPU-skinned caster against the CPU-posed mesh: %s\n",
                  to_string(tangents).c_str(), to_string(path).c_str(),
                  c.summary(test::kAgreement).c_str());
      EXPECT_TRUE(c.passed) << to_string(tangents) << " " << to_string(path);
    }
  }
}

}  // namespace
}  // namespace versor::render
