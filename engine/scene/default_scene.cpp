#include "versor/scene/default_scene.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "versor/geometry/hemisphere.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/scene/animation.h"

namespace versor {

Scene make_default_scene() {
  Scene scene;
  scene.name = "default";
  scene.meshes.push_back(uv_sphere(1.0f, 96, 48, /*mirrored_uv=*/true));
  scene.meshes.push_back(torus(0.9f, 0.32f, 96, 48));
  scene.meshes.push_back(ground_plane(8.0f, 4.0f));
  // Like every imported mesh: a frame quaternion's sign is free (q and -q are one frame), and the
  // passes that interpolate quaternions need each triangle's three in one 4D hemisphere.
  for (Mesh& mesh : scene.meshes) make_hemisphere_consistent(mesh);

  const auto bumpy = [](const char* name, vec3 color, float specular, float shininess,
                        float strength, float cells, float checker) {
    Material m;
    m.name = name;
    m.base_color = color;
    m.specular = specular;
    m.shininess = shininess;
    m.normal_strength = strength;
    m.pattern = NormalPattern::bumps;
    m.pattern_cells = cells;
    m.checker_contrast = checker;
    return m;
  };
  const Material sphere =
      bumpy("sphere bumps", vec3(0.75f, 0.32f, 0.18f), 0.6f, 48.0f, 1.0f, 6.0f, 0.0f);
  const Material ring =
      bumpy("torus bumps", vec3(0.20f, 0.45f, 0.80f), 0.7f, 64.0f, 1.0f, 4.0f, 0.0f);
  const Material ground =
      bumpy("ground", vec3(0.55f, 0.55f, 0.50f), 0.15f, 16.0f, 0.6f, 4.0f, 0.35f);
  scene.materials = {sphere, ring, ground};

  // The sphere is turned so that the seam where its UVs mirror faces the camera: the left half
  // seen is right-handed, the right half left-handed.
  const Spatial sphere_at{glm::angleAxis(glm::radians(-90.0f), vec3(0, 1, 0)),
                          vec3(-1.15f, 1.0f, 0.0f), 1.0f};
  const Spatial torus_at{glm::angleAxis(glm::radians(60.0f), vec3(1, 0, 0)) *
                             glm::angleAxis(glm::radians(20.0f), vec3(0, 1, 0)),
                         vec3(1.35f, 1.05f, 0.2f), 1.0f};
  scene.instances = {
      {"sphere", 0, 0, sphere_at}, {"torus", 1, 1, torus_at}, {"ground", 2, 2, Spatial{}}};

  scene.camera.camera_to_world = look_at(vec3(0.0f, 2.6f, 5.2f), vec3(0.0f, 0.8f, 0.0f));
  scene.camera.fov_y = glm::radians(45.0f);
  scene.camera.near_plane = 0.05f;
  scene.light.direction_to_light = glm::normalize(vec3(-0.6f, 0.9f, 0.7f));
  scene.light.color = vec3(1.0f, 0.97f, 0.92f);
  scene.ambient = vec3(0.07f, 0.08f, 0.10f);
  return scene;
}

Scene make_light_grid_scene(uint32_t light_count) {
  Scene scene = make_default_scene();
  scene.name = "lights" + std::to_string(light_count);
  PunctualLight sun;
  sun.type = LightType::directional;
  sun.direction = -scene.light.direction_to_light;
  sun.intensity = 0.25f;
  scene.lights.push_back(sun);
  const uint32_t side = uint32_t(std::ceil(std::sqrt(float(std::max(light_count, 1u)))));
  for (uint32_t i = 0; i < light_count; ++i) {
    const float u = (float(i % side) + 0.5f) / float(side),
                v = (float(i / side) + 0.5f) / float(side);
    // A fixed hash jitters the grid and picks the hue, so that the scene is the same every run.
    const uint32_t h = (i + 1u) * 2654435761u;
    const float jitter = float(h >> 24) / 255.0f - 0.5f;
    PunctualLight light;
    light.name = "light " + std::to_string(i);
    light.type = i % 4 == 3 ? LightType::spot : LightType::point;
    light.position = vec3((u - 0.5f) * 7.6f + 0.6f * jitter / float(side) * 4.0f,
                          0.25f + 0.8f * float((h >> 8) & 255u) / 255.0f,
                          (v - 0.5f) * 7.6f - 0.6f * jitter / float(side) * 4.0f);
    light.direction = glm::normalize(vec3(0.3f * jitter, -1.0f, 0.2f));
    light.outer_cone = 0.7f;
    light.inner_cone = 0.45f;
    const float hue = float((h >> 16) & 255u) / 255.0f * 6.2831853f;
    light.color =
        vec3(0.55f) + 0.45f * vec3(std::cos(hue), std::cos(hue - 2.0944f), std::cos(hue + 2.0944f));
    light.intensity = 0.3f;
    light.range = 1.0f;
    scene.lights.push_back(light);
  }
  return scene;
}

Scene make_skinned_tube_scene(uint32_t rings, uint32_t sides, uint32_t bones) {
  Scene scene;
  scene.name = "tube";
  constexpr float length = 2.0f, radius = 0.25f;
  Mesh tube = skinned_tube(length, radius, rings, sides, bones);
  make_hemisphere_consistent(tube);
  scene.meshes.push_back(std::move(tube));
  Material m;
  m.name = "tube";
  m.base_color = vec3(0.85f, 0.55f, 0.25f);
  m.pattern = NormalPattern::bumps;
  m.pattern_cells = 8.0f;
  m.checker_contrast = 0.4f;
  m.specular = 0.4f;
  m.shininess = 32.0f;
  scene.materials.push_back(m);
  const float spacing = length / float(bones);
  Skin skin;
  skin.name = "chain";
  Animation twist;
  twist.name = "twist";
  twist.end = 4.0f;
  for (uint32_t b = 0; b < bones; ++b) {
    Node joint;
    joint.name = "joint " + std::to_string(b);
    joint.parent = int32_t(b) - 1;
    joint.rest.translation = vec3(b == 0 ? 0.5f * spacing : spacing, 0.0f, 0.0f);
    joint.local = Spatial{quat(1, 0, 0, 0), joint.rest.translation, 1.0f};
    scene.nodes.push_back(joint);
    skin.joints.push_back(int32_t(b));
    skin.inverse_bind.push_back(
        Spatial{quat(1, 0, 0, 0), vec3(-spacing * (float(b) + 0.5f), 0, 0), 1.0f});
    if (b == 0) continue;
    // Each joint adds its share of the twist (about x) and a slight bend (about z).
    AnimationChannel c;
    c.node = int32_t(b);
    c.path = AnimationPath::rotation;
    c.interpolation = Interpolation::linear;
    for (int k = 0; k <= 8; ++k) {
      const float t = 0.5f * float(k), phase = std::sin(3.14159265f * t / 4.0f);
      const float twist_angle = glm::radians(150.0f) * phase / float(bones - 1);
      const float bend = glm::radians(25.0f) * phase / float(bones - 1);
      c.times.push_back(t);
      c.values.push_back(to_vec4(glm::angleAxis(bend, vec3(0, 0, 1)) *
                                 glm::angleAxis(twist_angle, vec3(1, 0, 0))));
    }
    twist.channels.push_back(std::move(c));
  }
  scene.skins.push_back(std::move(skin));
  scene.animations.push_back(std::move(twist));
  Instance instance{"tube", 0, 0, Spatial{}, 0};
  instance.skin = 0;
  scene.instances.push_back(instance);
  update_world(scene);
  scene.camera.camera_to_world = look_at(vec3(1.0f, 0.9f, 3.2f), vec3(1.0f, 0.0f, 0.0f));
  scene.camera.fov_y = glm::radians(40.0f);
  scene.camera.near_plane = 0.05f;
  scene.light.direction_to_light = glm::normalize(vec3(-0.4f, 0.8f, 0.6f));
  scene.light.color = vec3(1.0f);
  scene.ambient = vec3(0.08f);
  return scene;
}

}  // namespace versor
