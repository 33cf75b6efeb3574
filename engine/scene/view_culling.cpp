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

bool shadow_reaches_view(const Spatial& view_to_world, const vec4& projection,
                         const Spatial& camera_to_world, const vec4& camera_projection,
                         const Sphere& caster) {
  vec3 away;
  if (projection.w > 0.0f) {
    away = rotate(view_to_world.rotation, vec3(0.0f, 0.0f, -1.0f));
  } else {
    const vec3 a = caster.centre - view_to_world.position;
    const float l = glm::length(a);
    if (l <= caster.radius) return true;  // around the light: it shadows every way
    away = a / l;
  }
  const vec3 c = camera_to_world.apply_inverse_point(caster.centre);
  const vec3 dir = rotate(glm::conjugate(camera_to_world.rotation), away);
  const vec4& p = camera_projection;
  vec4 planes[6];  // inward unit normal, offset: signed distance dot(n, c) + offset
  int count = 0;
  if (p.w > 0.0f) {
    planes[0] = vec4(-1.0f, 0.0f, 0.0f, 1.0f / p.x);
    planes[1] = vec4(1.0f, 0.0f, 0.0f, 1.0f / p.x);
    planes[2] = vec4(0.0f, -1.0f, 0.0f, 1.0f / p.y);
    planes[3] = vec4(0.0f, 1.0f, 0.0f, 1.0f / p.y);
    planes[4] = vec4(0.0f, 0.0f, -1.0f, -(p.w - 1.0f) / p.z);
    planes[5] = vec4(0.0f, 0.0f, 1.0f, p.w / p.z);
    count = 6;
  } else {
    const float kx = 1.0f / std::sqrt(p.x * p.x + 1.0f), ky = 1.0f / std::sqrt(p.y * p.y + 1.0f);
    planes[0] = vec4(-p.x * kx, 0.0f, -kx, 0.0f);
    planes[1] = vec4(p.x * kx, 0.0f, -kx, 0.0f);
    planes[2] = vec4(0.0f, -p.y * ky, -ky, 0.0f);
    planes[3] = vec4(0.0f, p.y * ky, -ky, 0.0f);
    planes[4] = vec4(0.0f, 0.0f, -1.0f, -p.z);
    count = 5;
  }
  for (int k = 0; k < count; ++k) {
    const vec3 n(planes[k]);
    if (glm::dot(n, c) + planes[k].w < -caster.radius && glm::dot(n, dir) <= 0.0f) return false;
  }
  return true;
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
