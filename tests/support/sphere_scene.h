// The analytic scene of the shading tests: a finely tessellated unit sphere at the origin (its
// TANGENT along the lines of latitude, towards increasing longitude) seen from (0, 0, 4) with a
// 40-degree field of view, and the rays through a picture's pixels, so that a pixel's surface
// point, normal and tangent are known exactly on the CPU.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "versor/geometry/procedural_mesh.h"
#include "versor/scene/camera.h"
#include "versor/scene/scene.h"

namespace versor::test {

// The scene with one material and no light of its own (the caller sets Scene::light).
inline Scene unit_sphere_scene(const Material& material, const std::string& name) {
  Scene scene;
  scene.name = name;
  scene.shading = ShadingModel::pbr;
  scene.meshes.push_back(uv_sphere(1.0f, 192, 96, false));
  scene.materials.push_back(material);
  scene.instances.push_back(Instance{"sphere", 0, 0, Spatial{}});
  scene.camera.fov_y = glm::radians(40.0f);
  scene.camera.camera_to_world = look_at(vec3(0.0f, 0.0f, 4.0f), vec3(0.0f));
  return scene;
}

// The world-space direction through the centre of pixel (x, y) of a width x height picture.
inline vec3 pixel_ray(const Scene& scene, uint32_t width, uint32_t height, uint32_t x, uint32_t y) {
  const vec4 p = scene.camera.perspective(float(width) / float(height)).shader_parameters();
  const float ndc_x = (float(x) + 0.5f) / float(width) * 2.0f - 1.0f;
  const float ndc_y = (float(y) + 0.5f) / float(height) * 2.0f - 1.0f;
  return glm::normalize(scene.camera.camera_to_world.rotation *
                        vec3(ndc_x / p.x, -ndc_y / p.y, -1.0f));
}

// Where that ray meets the unit sphere at the origin, if it does.
inline bool unit_sphere_point(const Scene& scene, uint32_t width, uint32_t height, uint32_t x,
                              uint32_t y, vec3& point) {
  const vec3 eye = scene.camera.camera_to_world.position;
  const vec3 ray = pixel_ray(scene, width, height, x, y);
  const float b = glm::dot(eye, ray), c = glm::dot(eye, eye) - 1.0f;
  const float disc = b * b - c;
  if (disc <= 0.0f) return false;
  point = eye + ray * (-b - std::sqrt(disc));
  return true;
}

// The sphere's TANGENT at a point p on it (away from the poles).
inline vec3 unit_sphere_tangent(vec3 p) {
  return glm::normalize(vec3(-p.z, 0.0f, p.x));
}

}  // namespace versor::test
