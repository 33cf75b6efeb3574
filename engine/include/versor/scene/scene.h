// What the renderer draws: meshes, materials, nodes placing them with spatials, one camera and the
// lighting. Plain data; the render module uploads it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "versor/geometry/mesh.h"
#include "versor/math/spatial.h"
#include "versor/scene/camera.h"
#include "versor/scene/light.h"
#include "versor/scene/material.h"

namespace versor {

struct Node {
  std::string name;
  uint32_t mesh = 0;      // index into Scene::meshes
  uint32_t material = 0;  // index into Scene::materials
  Spatial node_to_world;
};

struct Scene {
  std::string name;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Node> nodes;
  Camera camera;
  DirectionalLight light;
  vec3 ambient{0.06f};
};

// Throws versor::Error naming the scene and the problem: a node referring to a missing mesh or
// material, a node spatial with non-positive or non-finite scale or a non-unit rotation, or an
// invalid mesh (see validate(const Mesh&)).
void validate(const Scene& scene);

}  // namespace versor
