// What the renderer draws: meshes, materials and textures, instances placing meshes with
// spatials, the node hierarchy they came from, cameras and lights. Plain data; the render module
// uploads it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "versor/geometry/mesh.h"
#include "versor/math/spatial.h"
#include "versor/scene/animation.h"
#include "versor/scene/camera.h"
#include "versor/scene/light.h"
#include "versor/scene/material.h"

namespace versor {

// A node's local transform as glTF gives it, translation, rotation and per-axis scale: what
// animation channels replace component by component.
struct NodeTransform {
  vec3 translation{0.0f};
  quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  vec3 scale{1.0f};
};

// True when the transform reflects (an odd number of negative scale axes).
bool mirrors(const NodeTransform& transform);

// A transform whose scale may be negative, as a spatial: an odd number of negative axes is a
// mirror, split off in x as the importer does (the spatial is T R diag(s) F, F = diag(-1, 1, 1)),
// an even number a half turn about the remaining positive axis. A non-uniform scale becomes its
// geometric mean (a spatial holds one), a vanishing one kSmallestScale.
struct SignedSpatial {
  Spatial spatial;
  bool mirrors = false;
};
SignedSpatial spatial_from(const NodeTransform& transform);

// The smallest scale Versor keeps in a spatial: a zero scale (a hidden node) becomes this, so
// that spatials stay invertible in float and their meshes collapse to a point.
inline constexpr float kSmallestScale = 1e-12f;

// F S F for the reflection F = diag(-1, 1, 1) that mirrored nodes move into their meshes: the
// local spatial of a node under a mirrored parent. Rotation (w, x, -y, -z), position (-x, y, z).
Spatial reflected_x(const Spatial& spatial);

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
  NodeTransform rest;     // the file's local transform (animations start from it)
  NodeTransform pose;     // the last pose_scene's local transform, for animated nodes
  // Morph target weights of the node's mesh: the file's (node.weights, else mesh.weights) and the
  // current ones, which animations set. Empty when its mesh has no morph targets.
  std::vector<float> rest_weights;
  std::vector<float> weights;
};

// A glTF skin: the joints (nodes) whose world spatials, each combined with its inverse bind
// spatial, move the vertices that name them (JOINTS_n / WEIGHTS_n).
struct Skin {
  std::string name;
  std::vector<int32_t> joints;        // indices into Scene::nodes
  std::vector<Spatial> inverse_bind;  // one per joint: bind-pose world to joint space
};

// One mesh drawn with one material at one place, or at several (GPU instancing).
struct Instance {
  std::string name;
  uint32_t mesh = 0;      // index into Scene::meshes
  uint32_t material = 0;  // index into Scene::materials
  Spatial node_to_world;  // identity for skinned instances: their joints place them (glTF)
  int32_t node = -1;      // the hierarchy node it belongs to, if any
  int32_t skin = -1;      // index into Scene::skins when the mesh is skinned and drawn skinned
  // KHR_materials_variants: the material under each of Scene::variants (the file's own material
  // where it maps none), and the one with no variant selected. Empty: the same under every
  // variant.
  std::vector<uint32_t> variant_materials;
  uint32_t default_material = 0;  // meaningful with variant_materials
  // EXT_mesh_gpu_instancing: the copies drawn (in one instanced draw), each placed by its own
  // spatial and then node_to_world, so that they follow the node. Empty: one copy at
  // node_to_world. Not for skinned instances.
  std::vector<Spatial> copies;

  size_t copy_count() const { return copies.empty() ? 1 : copies.size(); }
  Spatial copy_to_world(size_t k) const {
    return copies.empty() ? node_to_world : combine(node_to_world, copies[k]);
  }
};

// Points and lines (glTF modes POINTS, LINES, LINE_LOOP and LINE_STRIP, loops and strips turned
// into line lists): no surface, so no tangent frame; drawn unlit in their material's base colour
// times COLOR_0, points kPointSize pixels across, at their node (GPU-instanced copies included).
enum class PrimitiveKind { points, lines };
inline constexpr float kPointSize = 4.0f;

struct PointsOrLines {
  std::string name;
  PrimitiveKind kind = PrimitiveKind::points;
  std::vector<vec3> positions;
  std::vector<vec4> colors;       // COLOR_0, linear RGBA; empty: white
  std::vector<uint32_t> indices;  // points: one per point; lines: two per segment
  uint32_t material = 0;          // index into Scene::materials
  int32_t node = -1;              // placed by the node's world spatial (update_world)
  Spatial node_to_world;
  std::vector<Spatial> copies;  // as Instance::copies

  size_t copy_count() const { return copies.empty() ? 1 : copies.size(); }
  Spatial copy_to_world(size_t k) const {
    return copies.empty() ? node_to_world : combine(node_to_world, copies[k]);
  }
};

// A camera defined by the scene file, attached to a node.
struct SceneCamera {
  std::string name;
  int32_t node = -1;
  Camera camera;              // its world placement and projection
  float aspect_ratio = 0.0f;  // 0: use the target's
};

// A coarser level of detail of a mesh (engine/scene/levels_of_detail.h): another mesh of the
// scene, simplified from it, and how far its surface may lie from the mesh's, in the mesh's units.
struct MeshLevel {
  uint32_t mesh = 0;
  float error = 0.0f;
};

struct Scene {
  std::string name;
  std::vector<Mesh> meshes;
  // Per mesh, its coarser levels of detail, finest first (errors increasing); empty, or shorter
  // than meshes: none. The culling pass chooses a level per copy by its projected error.
  std::vector<std::vector<MeshLevel>> levels_of_detail;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Sampler> samplers;
  std::vector<ImageData> images;
  std::vector<Node> nodes;
  std::vector<Instance> instances;
  std::vector<PointsOrLines> points_and_lines;
  std::vector<SceneCamera> cameras;
  std::vector<PunctualLight> lights;
  std::vector<Skin> skins;
  std::vector<Animation> animations;
  // KHR_materials_variants: the names of the file's material variants (material_variants.h
  // selects one).
  std::vector<std::string> variants;
  Camera camera;           // the view camera
  DirectionalLight light;  // the default rig, used when the scene has no lights of its own
  vec3 ambient{0.06f};
  ShadingModel shading = ShadingModel::phong;  // the model the scene is made for (glTF: pbr)
};

// The bone spatials of `skin` in the scene's current pose: joint world combined with inverse bind,
// bind-pose world to posed world. Precondition: a validated scene.
std::vector<Spatial> bone_spatials(const Scene& scene, const Skin& skin);

// The morph target weights `instance` is drawn with now: its node's (which animations set), or
// its mesh's own when it has no node. Precondition: a validated scene.
const std::vector<float>& morph_weights(const Scene& scene, const Instance& instance);

// The one check of a scene (loaders, set_scene and the GPU upload call it before using the data).
// Throws versor::Error naming the scene, the object and the problem when any index is out of
// range (a node's parent, camera or light; an instance's mesh, material, node or skin; a skin's
// joints; a camera's or light's node; an animation channel's node; a material's textures; a
// texture's image or sampler), when parents do not come before their children (so no cycles),
// when a skin has no joints or not one inverse bind spatial per joint, when a skinned vertex names
// a joint its skin lacks, when a material samples a TEXCOORD_n its mesh does not have, when a
// spatial has a non-positive or non-finite scale, a non-finite position or a non-unit rotation,
// when a camera, light, material or image holds a number that is not finite or out of range, when
// an animation does not validate (validate_animation) or a mesh does not (validate(const Mesh&)),
// or when a level of detail names a mesh out of range, itself, a skinned or morphed mesh, or has
// an error that is not finite or smaller than the level before.
void validate(const Scene& scene);

}  // namespace versor
