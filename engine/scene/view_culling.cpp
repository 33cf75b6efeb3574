#include "versor/scene/view_culling.h"

#include <cmath>

#include "versor/geometry/bounding_sphere.h"

namespace versor {

bool sphere_in_view(const Spatial& view_to_world, const vec4& projection, const Sphere& world) {
  const vec3 c = view_to_world.apply_inverse_point(world.centre);
  const float r = world.radius, d = -c.z;  // distance along the view
  const vec4& p = projection;
  if (p.w > 0.0f) {  // orthographic: |x| p.x <= 1, |y| p.y <= 1, d from near to far
    const float far = p.w / p.z, near = (p.w - 1.0f) / p.z;
    return std::abs(c.x) * p.x <= 1.0f + r * p.x && std::abs(c.y) * p.y <= 1.0f + r * p.y &&
           d >= near - r && d <= far + r;
  }
  // Perspective: |x| p.x <= d; the side plane's normal is (p.x, 0, 1) / sqrt(p.x^2 + 1).
  return std::abs(c.x) * p.x - d <= r * std::sqrt(p.x * p.x + 1.0f) &&
         std::abs(c.y) * p.y - d <= r * std::sqrt(p.y * p.y + 1.0f) && d >= p.z - r;
}

size_t count_in_view(const Scene& scene, float aspect) {
  const vec4 projection = scene.camera.projection_parameters(aspect);
  size_t seen = 0;
  for (const Instance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[instance.mesh];
    if (scene.materials[instance.material].alpha_mode == AlphaMode::blend) continue;
    if (instance.skin >= 0 || mesh.morphed()) {
      seen += instance.copy_count();
      continue;
    }
    const Sphere local = bounding_sphere(mesh);
    for (size_t k = 0; k < instance.copy_count(); ++k)
      seen += sphere_in_view(scene.camera.camera_to_world, projection,
                             moved(instance.copy_to_world(k), local));
  }
  return seen;
}

}  // namespace versor
