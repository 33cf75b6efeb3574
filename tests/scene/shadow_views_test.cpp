// Shadow views planned on the CPU: the point light's six faces are six rotations that cover every
// direction, the spot view holds its cone, each cascade holds its slice of the camera's view and
// every caster of the scene, cascades keep still as the camera moves (texel snapping), and lights
// past the atlas's budget are counted, not dropped silently.
#include "versor/scene/shadow_views.h"

#include <gtest/gtest.h>

#include <cmath>

#include "random_math.h"

namespace versor {
namespace {

// Normalized device coordinates and depth of a world point in a shadow view.
vec3 ndc_of(const ShadowView& view, const vec3& world) {
  const vec4 clip = project_view(view.projection, view.light_to_world.apply_inverse_point(world));
  return vec3(clip) / clip.w;
}

bool inside(const vec3& ndc, float margin = 1e-4f) {
  return std::abs(ndc.x) <= 1.0f + margin && std::abs(ndc.y) <= 1.0f + margin && ndc.z >= -margin &&
         ndc.z <= 1.0f + margin;
}

const Bounds kScene{vec3(-5.0f, 0.0f, -5.0f), vec3(5.0f, 3.0f, 5.0f)};

Camera test_camera() {
  Camera camera;
  camera.camera_to_world = look_at(vec3(0.0f, 4.0f, 12.0f), vec3(0.0f, 0.5f, 0.0f));
  camera.fov_y = 0.8f;
  camera.near_plane = 0.1f;
  return camera;
}

ShadowPlan plan_one(const PunctualLight& light, const Camera& camera = test_camera(),
                    ShadowSettings settings = {}) {
  const bool casts[] = {true};
  return plan_shadows(std::span<const PunctualLight>(&light, 1), casts, camera, 16.0f / 9.0f,
                      kScene, settings);
}

TEST(ShadowViews, CubeFacesAreSixDistinctRotationsCoveringEveryDirection) {
  const auto faces = shadow_cube_rotations();
  const vec3 axes[6] = {vec3(1, 0, 0),  vec3(-1, 0, 0), vec3(0, 1, 0),
                        vec3(0, -1, 0), vec3(0, 0, 1),  vec3(0, 0, -1)};
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(glm::length(faces[i]), 1.0f, 1e-6f);
    const vec3 forward = faces[i] * vec3(0.0f, 0.0f, -1.0f);
    EXPECT_LT(glm::length(forward - axes[i]), 1e-6f) << "face " << i;
    for (size_t j = 0; j < i; ++j)  // q and -q are one rotation: |dot| near 1 means the same view
      EXPECT_LT(std::abs(glm::dot(faces[i], faces[j])), 0.9f) << "faces " << i << ", " << j;
  }
  PunctualLight light;
  light.type = LightType::point;
  light.position = vec3(0.5f, 1.0f, -0.25f);
  const ShadowPlan plan = plan_one(light);
  ASSERT_EQ(plan.views.size(), 6u);
  test::RandomMath random(170);
  for (int k = 0; k < 20000; ++k) {
    const vec3 d = random.unit_vector();
    const uint32_t face = shadow_cube_face(d);
    const vec3 ndc = ndc_of(plan.views[face], light.position + 2.0f * d);
    ASSERT_TRUE(inside(ndc)) << "direction " << k << " in face " << face;
  }
}

TEST(ShadowViews, SpotViewHoldsItsCone) {
  PunctualLight light;
  light.type = LightType::spot;
  light.position = vec3(1.0f, 4.0f, 2.0f);
  light.direction = glm::normalize(vec3(-0.2f, -1.0f, -0.3f));
  light.outer_cone = 0.6f;
  const ShadowPlan plan = plan_one(light);
  ASSERT_EQ(plan.views.size(), 1u);
  EXPECT_EQ(plan.views[0].kind, ShadowViewKind::perspective);
  // Rim directions of the cone, at several distances.
  const vec3 any = std::abs(light.direction.y) < 0.9f ? vec3(0, 1, 0) : vec3(1, 0, 0);
  const vec3 u = glm::normalize(glm::cross(light.direction, any));
  const vec3 w = glm::cross(light.direction, u);
  for (int k = 0; k < 64; ++k) {
    const float a = 2.0f * glm::pi<float>() * float(k) / 64.0f;
    const vec3 rim = std::cos(light.outer_cone) * light.direction +
                     std::sin(light.outer_cone) * (std::cos(a) * u + std::sin(a) * w);
    for (const float distance : {0.5f, 3.0f, 10.0f})
      EXPECT_TRUE(inside(ndc_of(plan.views[0], light.position + distance * rim))) << k;
  }
  // Straight down its axis is the view's centre.
  const vec3 centre = ndc_of(plan.views[0], light.position + 2.0f * light.direction);
  EXPECT_NEAR(centre.x, 0.0f, 1e-5f);
  EXPECT_NEAR(centre.y, 0.0f, 1e-5f);
}

// Corners of the camera's view slice between distances a and b, in world space.
std::vector<vec3> slice_corners(const Camera& camera, float aspect, float a, float b) {
  std::vector<vec3> out;
  const float t = std::tan(0.5f * camera.fov_y);
  for (const float d : {a, b})
    for (const float sx : {-1.0f, 1.0f})
      for (const float sy : {-1.0f, 1.0f})
        out.push_back(
            camera.camera_to_world.apply_point(vec3(sx * d * t * aspect, sy * d * t, -d)));
  return out;
}

TEST(ShadowViews, CascadesHoldTheirSlicesAndEveryCaster) {
  PunctualLight light;
  light.type = LightType::directional;
  light.direction = glm::normalize(vec3(-0.5f, -1.0f, -0.3f));
  const Camera camera = test_camera();
  for (const uint32_t count : {1u, 2u, 3u, 4u}) {
    ShadowSettings settings;
    settings.cascades = count;
    const ShadowPlan plan = plan_one(light, camera, settings);
    ASSERT_EQ(plan.views.size(), count);
    float start = camera.near_plane;
    for (const ShadowView& view : plan.views) {
      EXPECT_EQ(view.kind, ShadowViewKind::cascade);
      EXPECT_GT(view.cascade_end, start);
      for (const vec3& c : slice_corners(camera, 16.0f / 9.0f, start, view.cascade_end))
        EXPECT_TRUE(inside(ndc_of(view, c))) << "cascade ending at " << view.cascade_end;
      // Every caster of the scene is in front of the view's near plane (depth at most 1).
      for (int i = 0; i < 8; ++i) {
        const vec3 corner(i & 1 ? kScene.max.x : kScene.min.x, i & 2 ? kScene.max.y : kScene.min.y,
                          i & 4 ? kScene.max.z : kScene.min.z);
        EXPECT_LE(ndc_of(view, corner).z, 1.0f);
      }
      start = view.cascade_end;
    }
    // The last cascade reaches the far side of the scene.
    EXPECT_GE(plan.views.back().cascade_end, 12.0f);
  }
}

// Moving the camera moves each cascade by whole texels in the light's view plane, and turning it
// leaves each cascade's size alone: the shadow's edges do not crawl or swim.
TEST(ShadowViews, CascadesMoveByWholeTexelsAndKeepTheirSize) {
  PunctualLight light;
  light.type = LightType::directional;
  light.direction = glm::normalize(vec3(-0.5f, -1.0f, -0.3f));
  Camera camera = test_camera();
  const ShadowPlan before = plan_one(light, camera);
  camera.camera_to_world.position += vec3(0.0137f, -0.021f, 0.0071f);
  const ShadowPlan moved = plan_one(light, camera);
  camera.camera_to_world.rotation =
      glm::normalize(glm::angleAxis(0.3f, vec3(0, 1, 0)) * camera.camera_to_world.rotation);
  const ShadowPlan turned = plan_one(light, camera);
  for (size_t c = 0; c < before.views.size(); ++c) {
    const ShadowView &a = before.views[c], &b = moved.views[c];
    EXPECT_EQ(a.projection, turned.views[c].projection) << "cascade " << c;
    ASSERT_EQ(a.texel_world, b.texel_world);
    const vec3 shift = a.light_to_world.apply_inverse_point(b.light_to_world.position);
    for (int axis = 0; axis < 2; ++axis) {
      const float texels = shift[axis] / a.texel_world;
      EXPECT_NEAR(texels, std::round(texels), 1e-2f) << "cascade " << c << " axis " << axis;
    }
  }
}

TEST(ShadowViews, LightsPastTheBudgetAreCountedAndLeftUnshadowed) {
  std::vector<PunctualLight> lights(4);
  for (PunctualLight& l : lights) l.type = LightType::point;
  lights[3].type = LightType::spot;
  const bool casts[] = {true, true, true, true};
  ShadowSettings settings;  // 2048 / 512: 16 tiles
  const ShadowPlan plan = plan_shadows(lights, casts, test_camera(), 1.0f, kScene, settings);
  EXPECT_EQ(plan.tiles, 16u);
  EXPECT_EQ(plan.view_count[0], 6u);
  EXPECT_EQ(plan.view_count[1], 6u);
  EXPECT_EQ(plan.view_count[2], 0u);  // 12 + 6 > 16
  EXPECT_EQ(plan.view_count[3], 1u);  // the spot still fits
  EXPECT_EQ(plan.lights_over_budget, 1u);
  EXPECT_EQ(plan.views.size(), 13u);
  settings.enabled = false;
  EXPECT_TRUE(plan_shadows(lights, casts, test_camera(), 1.0f, kScene, settings).views.empty());
}

}  // namespace
}  // namespace versor
