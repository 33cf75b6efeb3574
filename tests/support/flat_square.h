// A square facing the camera and filling the middle of the image, lit by nothing but a white
// ambient light under the Phong model (no specular): each pixel's linear colour is its base
// colour (times COLOR_0 where given) times the ambient, an analytic value the tests compare with.
#pragma once

#include <string>
#include <vector>

#include "versor/geometry/procedural_mesh.h"
#include "versor/scene/camera.h"
#include "versor/scene/scene.h"

namespace versor::test {

inline Scene flat_square(const std::vector<vec4>& colors, vec3 base_color = vec3(1.0f),
                         float ambient = 1.0f) {
  Scene scene;
  scene.name = "flat square";
  scene.shading = ShadingModel::phong;
  Mesh mesh = ground_plane(2.0f, 1.0f);
  mesh.colors = colors;
  scene.meshes.push_back(mesh);
  Material m;
  m.name = "flat";
  m.base_color = base_color;
  m.specular = 0.0f;
  scene.materials.push_back(m);
  Spatial s;
  s.rotation = glm::angleAxis(glm::radians(90.0f), vec3(1.0f, 0.0f, 0.0f));
  scene.instances.push_back(Instance{"square", 0, 0, s});
  scene.camera.fov_y = glm::radians(40.0f);
  scene.camera.camera_to_world = look_at(vec3(0.0f, 0.0f, 4.0f), vec3(0.0f));
  scene.light.color = vec3(0.0f);
  scene.ambient = vec3(ambient);
  return scene;
}

}  // namespace versor::test
