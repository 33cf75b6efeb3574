#include "versor/scene/framing.h"

#include <cassert>
#include <cmath>

#include "versor/error.h"
#include "versor/geometry/skinning.h"

namespace versor {

Bounds world_bounds(const Scene& scene) {
  if (scene.instances.empty() && scene.points_and_lines.empty())
    throw Error("scene '" + scene.name + "' draws nothing to frame");
  Bounds result{vec3(INFINITY), vec3(-INFINITY)};
  for (const PointsOrLines& drawn : scene.points_and_lines) {
    std::vector<vec3> placed(drawn.positions.size());
    for (size_t k = 0; k < drawn.copy_count(); ++k) {
      apply_points(drawn.copy_to_world(k), drawn.positions, placed);
      for (const vec3& p : placed) {
        result.min = glm::min(result.min, p);
        result.max = glm::max(result.max, p);
      }
    }
  }
  for (const Instance& instance : scene.instances) {
    if (instance.skin >= 0) {
      // A skinned mesh is where its joints put it, in world space: skin it on the CPU.
      const Mesh& mesh = scene.meshes[instance.mesh];
      const std::vector<Spatial> bones = bone_spatials(scene, scene.skins[size_t(instance.skin)]);
      for (const vec3& p : skin_dual_quaternion(mesh, bones).positions) {
        result.min = glm::min(result.min, p);
        result.max = glm::max(result.max, p);
      }
      continue;
    }
    const Bounds b = bounds(scene.meshes[instance.mesh]);
    for (size_t k = 0; k < instance.copy_count(); ++k) {
      const Spatial placed = instance.copy_to_world(k);
      for (int corner = 0; corner < 8; ++corner) {
        const vec3 p((corner & 1) ? b.max.x : b.min.x, (corner & 2) ? b.max.y : b.min.y,
                     (corner & 4) ? b.max.z : b.min.z);
        const vec3 w = placed.apply_point(p);
        result.min = glm::min(result.min, w);
        result.max = glm::max(result.max, w);
      }
    }
  }
  return result;
}

void fit_camera_to_scene(Scene& scene) {
  const Bounds b = world_bounds(scene);
  const vec3 centre = 0.5f * (b.min + b.max);
  const float radius = std::max(0.5f * glm::length(b.max - b.min), 1e-4f);
  const float distance = radius / std::sin(0.5f * scene.camera.fov_y) * 1.05f;
  const vec3 direction = glm::normalize(vec3(0.0f, 0.35f, 1.0f));
  scene.camera.camera_to_world = look_at(centre + direction * distance, centre);
  scene.camera.near_plane = std::max(distance - radius, distance * 1e-3f) * 0.5f;
}

void use_default_view(Scene& scene) {
  if (!scene.cameras.empty()) {
    use_scene_camera(scene, 0);
  } else {
    fit_camera_to_scene(scene);
  }
}

void use_scene_camera(Scene& scene, size_t index) {
  if (index >= scene.cameras.size()) {
    throw Error("scene '" + scene.name + "' has " + std::to_string(scene.cameras.size()) +
                " camera(s); there is no camera " + std::to_string(index));
  }
  scene.camera = scene.cameras[index].camera;
}

}  // namespace versor
