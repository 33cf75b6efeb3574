// What the renderer draws: meshes, materials and textures, instances placing meshes with
// spatials, the node hierarchy they came from, cameras and lights. Plain data; the render module
// uploads it.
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

// A node of the scene hierarchy (a glTF node). Its transform is a spatial; a mirrored node
// (negative determinant) keeps a proper spatial and draws mirrored copies of its meshes, whose
// frames have the opposite handedness and whose triangles are wound the other way.
struct Node {
  std::string name;
  int32_t parent = -1;
  Spatial local;          // relative to the parent
  Spatial world;          // node to world
  bool mirrored = false;  // the world transform reflects (mirror applied in mesh space, on x)
  int32_t camera = -1;    // index into Scene::cameras
  int32_t light = -1;     // index into Scene::lights
};

// One mesh drawn with one material at one place.
struct Instance {
  std::string name;
  uint32_t mesh = 0;      // index into Scene::meshes
  uint32_t material = 0;  // index into Scene::materials
  Spatial node_to_world;
  int32_t node = -1;  // the hierarchy node it belongs to, if any
};

// A camera defined by the scene file, attached to a node.
struct SceneCamera {
  std::string name;
  int32_t node = -1;
  Camera camera;              // its world placement and projection
  float aspect_ratio = 0.0f;  // 0: use the target's
  bool orthographic = false;  // not rendered as such: recorded so the viewer can say so
};

struct Scene {
  std::string name;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Sampler> samplers;
  std::vector<ImageData> images;
  std::vector<Node> nodes;
  std::vector<Instance> instances;
  std::vector<SceneCamera> cameras;
  std::vector<PunctualLight> lights;
  Camera camera;           // the view camera
  DirectionalLight light;  // the default rig, used when the scene has no lights of its own
  vec3 ambient{0.06f};
};

// Throws versor::Error naming the scene and the problem: an instance referring to a missing mesh
// or material, a spatial with non-positive or non-finite scale or a non-unit rotation, a texture
// referring to a missing image or sampler, or an invalid mesh (see validate(const Mesh&)).
void validate(const Scene& scene);

}  // namespace versor
