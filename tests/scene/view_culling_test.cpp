// Bounding spheres moved by spatials and the frustum test, against brute force: every vertex of a
// moved mesh lies in its moved sphere; a sphere the test calls out of view has none of a thousand
// of its points inside the view volume (project_view's clip volume, computed here), and spheres
// well inside or well outside are called so; the grid scenes hold the copies asked for, all seen
// from outside and a part from inside.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "versor/error.h"
#include "versor/geometry/bounding_sphere.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/grid_scene.h"
#include "versor/scene/view_culling.h"

namespace versor {
namespace {

// project_view (shaders/quat.glsl) and the clip volume, 0 <= z <= w (reverse-Z: near is 1).
bool point_in_view(const Spatial& view_to_world, const vec4& p, const vec3& world) {
  const vec3 v = view_to_world.apply_inverse_point(world);
  vec4 clip;
  if (p.w > 0.0f)
    clip = vec4(v.x * p.x, -v.y * p.y, v.z * p.z + p.w, 1.0f);
  else
    clip = vec4(v.x * p.x, -v.y * p.y, p.z, -v.z);
  return clip.w > 0.0f && std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w &&
         clip.z >= 0.0f && clip.z <= clip.w;
}

TEST(ViewCullingTest, AMovedSphereHoldsTheMovedMesh) {
  const Scene scene = make_default_scene();
  for (const Mesh& mesh : scene.meshes) {
    const Sphere local = bounding_sphere(mesh);
    Spatial s;
    s.rotation = glm::normalize(quat(0.3f, 0.5f, -0.2f, 0.8f));
    s.position = vec3(4.0f, -1.0f, 2.5f);
    s.scale = 2.5f;
    const Sphere world = moved(s, local);
    EXPECT_FLOAT_EQ(world.radius, local.radius * 2.5f);
    float worst = 0.0f;
    for (const vec3& p : mesh.positions)
      worst = std::max(worst, glm::length(s.apply_point(p) - world.centre) / world.radius);
    EXPECT_LE(worst, 1.0f) << mesh.name;
    EXPECT_GT(worst, 0.99f) << mesh.name << ": the sphere is loose";
  }
}

void check_against_points(const Spatial& view, const vec4& projection, const char* label) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int called_out = 0, wrongly_out = 0, called_in = 0;
  for (int k = 0; k < 2000; ++k) {
    const Sphere s{view.apply_point(vec3(12.0f * u(rng), 12.0f * u(rng), -12.0f * (u(rng) + 1.0f))),
                   0.2f + 1.5f * (u(rng) + 1.0f)};
    const bool in = sphere_in_view(view, projection, s);
    called_in += in;
    if (in) continue;
    ++called_out;
    for (int j = 0; j < 1000; ++j) {
      vec3 d(u(rng), u(rng), u(rng));
      if (glm::length(d) > 1.0f || glm::length(d) == 0.0f) continue;
      if (point_in_view(view, projection, s.centre + s.radius * d)) {
        ++wrongly_out;
        break;
      }
    }
  }
  std::printf("%s: %d of 2000 spheres out of view, %d of them with a point in view\n", label,
              called_out, wrongly_out);
  EXPECT_EQ(wrongly_out, 0);
  EXPECT_GT(called_out, 200);
  EXPECT_GT(called_in, 200);
}

TEST(ViewCullingTest, NoSphereWithAPointInViewIsCalledOut) {
  Camera camera;
  camera.camera_to_world = look_at(vec3(1.0f, 2.0f, 3.0f), vec3(0.0f, 0.5f, -4.0f));
  check_against_points(camera.camera_to_world, camera.projection_parameters(16.0f / 9.0f),
                       "perspective");
  camera.orthographic = true;
  camera.half_height = 5.0f;
  camera.far_plane = 18.0f;
  camera.near_plane = 1.0f;
  check_against_points(camera.camera_to_world, camera.projection_parameters(1.5f), "orthographic");
}

TEST(ViewCullingTest, SpheresPlainlyInsideOrOutsideAreCalledSo) {
  Camera camera;  // at the origin looking down -z
  const vec4 p = camera.projection_parameters(1.0f);
  const Spatial& v = camera.camera_to_world;
  EXPECT_TRUE(sphere_in_view(v, p, {vec3(0, 0, -10), 1.0f}));
  EXPECT_FALSE(sphere_in_view(v, p, {vec3(0, 0, 10), 1.0f}));     // behind
  EXPECT_FALSE(sphere_in_view(v, p, {vec3(100, 0, -10), 1.0f}));  // far to the right
  EXPECT_TRUE(sphere_in_view(v, p, {vec3(0, 0, 0.5f), 1.0f}));    // around the eye
}

TEST(ViewCullingTest, GridScenesHoldTheCopiesAndTheViewsSeeAllOrAPart) {
  const Scene model = make_default_scene();
  const Scene grid = make_grid_scene(model, 10);
  EXPECT_EQ(grid.instances.size(), 100 * model.instances.size());
  const size_t all = count_in_view(grid, 16.0f / 9.0f);
  Scene inside = grid;
  view_grid_from_inside(inside);
  const size_t part = count_in_view(inside, 16.0f / 9.0f);
  std::printf("10 x 10 grid of the default scene: %zu of %zu seen from outside, %zu from inside\n",
              all, grid.instances.size(), part);
  EXPECT_EQ(all, grid.instances.size());
  EXPECT_LT(part, grid.instances.size() / 2);
  EXPECT_GT(part, 0u);
  EXPECT_THROW(make_grid_scene(model, 0), Error);
}

}  // namespace
}  // namespace versor
