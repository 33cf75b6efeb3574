#include "gltf_nodes.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "gltf_accessors.h"
#include "gltf_names.h"
#include "versor/error.h"

namespace versor::gltf {

namespace {

// ---- transforms ----

bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  return true;
}

glm::dmat4 local_matrix(const tinygltf::Node& node, const std::string& where) {
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) throw Error(where + ": matrix must have 16 numbers");
    glm::dmat4 m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = node.matrix[i];
    if (!finite(m)) throw Error(where + ": matrix is not finite");
    return m;
  }
  glm::dvec3 t(0.0), s(1.0);
  glm::dquat r(1.0, 0.0, 0.0, 0.0);
  if (!node.translation.empty()) {
    if (node.translation.size() != 3) throw Error(where + ": translation must have 3 numbers");
    t = glm::dvec3(node.translation[0], node.translation[1], node.translation[2]);
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4) throw Error(where + ": rotation must have 4 numbers");
    r = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const double length = glm::length(r);
    if (!std::isfinite(length) || length < 1e-6)
      throw Error(where + ": rotation is not a unit quaternion");
    r /= length;
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3) throw Error(where + ": scale must have 3 numbers");
    s = glm::dvec3(node.scale[0], node.scale[1], node.scale[2]);
  }
  const glm::dmat4 m =
      glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
  if (!finite(m)) throw Error(where + ": translation, rotation or scale is not finite");
  return m;
}

struct Decomposed {
  Spatial spatial;
  bool mirrored = false;
  float scale_deviation = 0.0f;
  float shear = 0.0f;
  bool singular = false;
};

// The nearest spatial to an affine matrix (see gltf_import.h), with the mirror split off in x.
Decomposed decompose(const glm::dmat4& m) {
  Decomposed d;
  glm::dmat3 a(m);
  const double det = glm::determinant(a);
  if (!(std::abs(det) > 1e-30)) {
    d.singular = true;
    return d;
  }
  if (det < 0.0) {
    d.mirrored = true;
    a[0] = -a[0];  // m * diag(-1, 1, 1): the reflection moves into the mesh
  }
  glm::dvec3 axis_scale(glm::length(a[0]), glm::length(a[1]), glm::length(a[2]));
  const double uniform = std::cbrt(axis_scale.x * axis_scale.y * axis_scale.z);
  for (int i = 0; i < 3; ++i)
    d.scale_deviation = std::max(d.scale_deviation, float(std::abs(axis_scale[i] / uniform - 1.0)));
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      d.shear =
          std::max(d.shear, float(std::abs(glm::dot(a[i] / axis_scale[i], a[j] / axis_scale[j]))));
    }
  }
  // Polar decomposition by Newton iteration: R <- (R + R^-T) / 2 converges to the rotation
  // nearest to a (in Frobenius norm), shear and all.
  glm::dmat3 r = a / uniform;
  for (int i = 0; i < 20; ++i) r = 0.5 * (r + glm::transpose(glm::inverse(r)));
  d.spatial.rotation = glm::normalize(quat(glm::quat_cast(r)));
  d.spatial.position = vec3(m[3]);
  d.spatial.scale = float(uniform);
  return d;
}

// A node's local transform as translation, rotation and per-axis scale, what animation channels
// replace: the node's own TRS, or its matrix decomposed (glTF does not animate matrix nodes).
NodeTransform rest_transform(const tinygltf::Node& node, const std::string& where) {
  NodeTransform rest;
  if (!node.matrix.empty()) {
    const glm::dmat4 m = local_matrix(node, where);
    const Decomposed d = decompose(m);
    rest.translation = vec3(m[3]);
    rest.rotation = d.spatial.rotation;
    rest.scale = vec3(float(glm::length(glm::dvec3(m[0]))), float(glm::length(glm::dvec3(m[1]))),
                      float(glm::length(glm::dvec3(m[2]))));
    if (d.mirrored) rest.scale.x = -rest.scale.x;  // decompose split the mirror off in x
    return rest;
  }
  if (node.translation.size() == 3)
    rest.translation =
        vec3(float(node.translation[0]), float(node.translation[1]), float(node.translation[2]));
  if (node.rotation.size() == 4)
    rest.rotation = glm::normalize(quat(float(node.rotation[3]), float(node.rotation[0]),
                                        float(node.rotation[1]), float(node.rotation[2])));
  if (node.scale.size() == 3)
    rest.scale = vec3(float(node.scale[0]), float(node.scale[1]), float(node.scale[2]));
  return rest;
}

// ---- EXT_mesh_gpu_instancing ----

// The node's copies as local matrices (TRANSLATION, ROTATION, SCALE), or none.
std::vector<glm::dmat4> instancing_copies(const tinygltf::Model& model, const tinygltf::Node& node,
                                          const std::string& where) {
  const auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
  if (ext == node.extensions.end()) return {};
  const std::string at = where + ": EXT_mesh_gpu_instancing";
  if (!ext->second.IsObject() || !ext->second.Has("attributes") ||
      !ext->second.Get("attributes").IsObject())
    throw Error(at + " has no attributes object");
  const tinygltf::Value& attributes = ext->second.Get("attributes");
  const auto accessor = [&](const char* name) {
    if (!attributes.Has(name)) return -1;
    if (!attributes.Get(name).IsInt()) throw Error(at + " " + name + " must be an accessor index");
    return attributes.Get(name).GetNumberAsInt();
  };
  std::vector<vec3> translations, scales;
  std::vector<vec4> rotations;
  if (int a = accessor("TRANSLATION"); a >= 0)
    translations = gltf::read_positions(model, a, at + " TRANSLATION");
  if (int a = accessor("ROTATION"); a >= 0)
    rotations = gltf::read_rotations(model, a, at + " ROTATION");
  if (int a = accessor("SCALE"); a >= 0) scales = gltf::read_positions(model, a, at + " SCALE");
  size_t count = std::max({translations.size(), rotations.size(), scales.size()});
  for (size_t n : {translations.size(), rotations.size(), scales.size()}) {
    if (n != 0 && n != count)
      throw Error(at + ": TRANSLATION, ROTATION and SCALE have different counts");
  }
  if (count == 0) throw Error(at + " has no TRANSLATION, ROTATION or SCALE");
  std::vector<glm::dmat4> copies(count);
  for (size_t k = 0; k < count; ++k) {
    glm::dquat r(1.0, 0.0, 0.0, 0.0);
    if (!rotations.empty()) {
      const vec4 q = rotations[k];
      r = glm::dquat(q.w, q.x, q.y, q.z);
      const double length = glm::length(r);
      if (!(length > 1e-6))
        throw Error(at + ": rotation " + std::to_string(k) + " is not a unit quaternion");
      r /= length;
    }
    const glm::dvec3 t = translations.empty() ? glm::dvec3(0.0) : glm::dvec3(translations[k]);
    const glm::dvec3 s = scales.empty() ? glm::dvec3(1.0) : glm::dvec3(scales[k]);
    copies[k] =
        glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
  }
  return copies;
}

// ---- the hierarchy ----

// Each node's parent (-1: a root). Throws unless the nodes form a forest.
std::vector<int> node_parents(const tinygltf::Model& model, const std::string& where_file) {
  const size_t node_count = model.nodes.size();
  std::vector<int> parent(node_count, -1);
  for (size_t n = 0; n < node_count; ++n) {
    for (int child : model.nodes[n].children) {
      if (child < 0 || size_t(child) >= node_count) {
        throw Error(where_file + ": node " + std::to_string(n) + " has child " +
                    std::to_string(child) + ", which does not exist");
      }
      if (parent[child] >= 0 || size_t(child) == n) {
        throw Error(where_file + ": node " + std::to_string(child) +
                    " has more than one parent (the hierarchy must be a tree)");
      }
      parent[child] = int(n);
    }
  }
  // A cycle (a node its own ancestor) shows as a parent chain that never ends.
  for (size_t n = 0; n < node_count; ++n) {
    size_t steps = 0;
    for (int at = parent[n]; at >= 0; at = parent[at]) {
      if (++steps > node_count || size_t(at) == n) {
        throw Error(where_file + ": node " + std::to_string(n) +
                    " is its own ancestor (the hierarchy has a cycle)");
      }
    }
  }
  return parent;
}

// The nodes to start from: the chosen scene's roots, or every root when the file has no scenes.
std::vector<int> scene_roots(const tinygltf::Model& model, const ImportOptions& options,
                             const std::vector<int>& parent, const std::string& where_file) {
  const size_t node_count = model.nodes.size();
  std::vector<int> roots;
  // The glTF validator calls this UNRESOLVED_REFERENCE: "scene" must name one of "scenes".
  if (model.defaultScene >= 0 && size_t(model.defaultScene) >= model.scenes.size())
    throw Error(where_file + ": \"scene\" is " + std::to_string(model.defaultScene) +
                ", but the file has " +
                (model.scenes.empty() ? std::string("no scenes")
                                      : std::to_string(model.scenes.size()) + " scene(s)"));
  if (options.gltf_scene > 0 &&
      size_t(options.gltf_scene) >= std::max<size_t>(model.scenes.size(), 1))
    throw Error(where_file + " has " + std::to_string(model.scenes.size()) +
                " scene(s); there is no scene " + std::to_string(options.gltf_scene));
  if (!model.scenes.empty()) {
    const int which = options.gltf_scene >= 0   ? options.gltf_scene
                      : model.defaultScene >= 0 ? model.defaultScene
                                                : 0;
    if (size_t(which) >= model.scenes.size())
      throw Error(where_file + ": default scene " + std::to_string(which) + " does not exist");
    for (int root : model.scenes[which].nodes) {
      if (root < 0 || size_t(root) >= node_count)
        throw Error(where_file + ": scene root " + std::to_string(root) + " does not exist");
      if (parent[root] >= 0)
        throw Error(where_file + ": scene root " + std::to_string(root) + " is also a child");
      roots.push_back(root);
    }
  } else {
    for (size_t n = 0; n < node_count; ++n) {
      if (parent[n] < 0) roots.push_back(int(n));
    }
  }
  return roots;
}

// One walk over the hierarchy, root to leaves: world matrices in double precision, then the
// nearest spatials, and what each node draws.
struct NodeImport {
  const tinygltf::Model& model;
  const ImportedMeshes& meshes;
  const ImportOptions& options;
  const std::string& where_file;
  Scene& scene;
  ImportReport& report;
  std::vector<int> parent;                     // per file node, -1 for a root
  std::vector<int> scene_node;                 // per file node: its index in scene.nodes, or -1
  std::vector<glm::dmat4> world;               // per file node: node to world
  std::vector<uint8_t> hidden_below;           // per file node: a zero scale here or above
  std::map<uint32_t, uint32_t> mirrored_mesh;  // mesh -> its mirrored copy

  // Appends file node n (its parent is already in scene.nodes) and what it draws.
  void import_node(int n);
  Node placed_node(int n, const tinygltf::Node& node, const std::string& where,
                   const Decomposed& d);
  void draw_mesh(int n, const tinygltf::Node& node, const std::string& where, int index, Node& out);
  void place_points(int n, const tinygltf::Node& node, const std::vector<glm::dmat4>& copies,
                    int index, const Node& out);
  void place_instances(int n, const tinygltf::Node& node, const std::vector<glm::dmat4>& copies,
                       bool skin_valid, const std::string& where, int index, const Node& out);
  uint32_t mirrored_copy_of(uint32_t plain);
  void add_camera(const tinygltf::Node& node, const std::string& where, int index, Node& out);
  void add_light(const tinygltf::Value& extension, const std::string& where, int index, Node& out);
};

void NodeImport::import_node(int n) {
  const tinygltf::Node& node = model.nodes[n];
  const std::string where =
      where_file + ": node '" + (node.name.empty() ? std::to_string(n) : node.name) + "'";
  world[n] = (parent[n] >= 0 ? world[parent[n]] : glm::dmat4(1.0)) * local_matrix(node, where);
  Node out = placed_node(n, node, where, decompose(world[n]));
  const int index = int(scene.nodes.size());
  scene_node[n] = index;
  if (node.mesh >= 0) draw_mesh(n, node, where, index, out);
  if (node.camera >= 0) add_camera(node, where, index, out);
  if (const auto ext = node.extensions.find("KHR_lights_punctual");
      ext != node.extensions.end() && ext->second.Has("light"))
    add_light(ext->second, where, index, out);
  scene.nodes.push_back(out);
}

// The node's spatials from its world matrix decomposed as `d`.
Node NodeImport::placed_node(int n, const tinygltf::Node& node, const std::string& where,
                             const Decomposed& d) {
  Node out;
  out.name = object_name(node.name, "node", size_t(n));
  out.parent = parent[n] >= 0 ? scene_node[parent[n]] : -1;
  out.rest = rest_transform(node, where);
  out.pose = out.rest;
  // A zero scale hides a node and everything below it (files do this on purpose, often to
  // show the node later by animating its scale): it is kept, with the smallest scale a spatial
  // holds, so that its meshes collapse to a point until an animation scales them up.
  const bool hidden = d.singular || (parent[n] >= 0 && hidden_below[size_t(parent[n])]);
  hidden_below[size_t(n)] = hidden;
  if (hidden) {
    if (d.singular && !(parent[n] >= 0 && hidden_below[size_t(parent[n])]))
      report.warnings.push_back(where + ": its transform has a scale of zero, so it and its " +
                                "children draw nothing until an animation scales them up");
    // Its mirroring is kept as for any node (animation may show it later): its own negative
    // axes split off in x, and the reflected local spatial under a mirrored parent.
    const bool parent_mirrored = out.parent >= 0 && scene.nodes[size_t(out.parent)].mirrored;
    const SignedSpatial local = spatial_from(out.rest);
    out.mirrored = parent_mirrored != local.mirrors;
    out.local = parent_mirrored ? reflected_x(local.spatial) : local.spatial;
    out.world =
        out.parent >= 0 ? combine(scene.nodes[size_t(out.parent)].world, out.local) : out.local;
    out.world.scale = std::max(out.world.scale, kSmallestScale);
  } else {
    out.world = d.spatial;
    out.mirrored = d.mirrored;
    out.local =
        out.parent >= 0 ? combine(inverse(scene.nodes[out.parent].world), out.world) : out.world;
  }
  report.mirrored_nodes += out.mirrored;
  if (!hidden && (d.scale_deviation > 1e-4f || d.shear > 1e-4f)) {
    if (options.unrepresentable == UnrepresentableTransform::refuse) {
      throw Error(where +
                  ": its transform has non-uniform scale or shear that a spatial cannot hold "
                  "(axis scales differ by " +
                  std::to_string(d.scale_deviation * 100.0f) + "%, shear cosine " +
                  std::to_string(d.shear) +
                  "); import with approximation to use the nearest spatial");
    }
    report.transforms.push_back(TransformIssue{out.name, d.scale_deviation, d.shear, true});
  }
  return out;
}

// The meshes, points and lines the node draws, at the node or at each of its GPU instancing
// copies, and its morph weights.
void NodeImport::draw_mesh(int n, const tinygltf::Node& node, const std::string& where, int index,
                           Node& out) {
  if (size_t(node.mesh) >= model.meshes.size())
    throw Error(where + " refers to mesh " + std::to_string(node.mesh) + ", which does not exist");
  // Morph weights: the node's own, else the mesh's (zeros where neither has them).
  const tinygltf::Mesh& gltf_mesh = model.meshes[size_t(node.mesh)];
  if (!gltf_mesh.primitives.empty() && !gltf_mesh.primitives[0].targets.empty()) {
    const size_t targets = gltf_mesh.primitives[0].targets.size();
    const std::vector<double>& given = node.weights.empty() ? gltf_mesh.weights : node.weights;
    if (!given.empty() && given.size() != targets)
      throw Error(where + " has " + std::to_string(given.size()) + " morph weights for " +
                  std::to_string(targets) + " morph targets");
    out.rest_weights.assign(targets, 0.0f);
    for (size_t k = 0; k < given.size(); ++k) out.rest_weights[k] = float(given[k]);
    out.weights = out.rest_weights;
  }
  const bool skin_valid = node.skin >= 0 && size_t(node.skin) < model.skins.size();
  if (node.skin >= 0 && !skin_valid)
    throw Error(where + " refers to skin " + std::to_string(node.skin) + ", which does not exist");
  const std::vector<glm::dmat4> copies = instancing_copies(model, node, where);
  place_points(n, node, copies, index, out);
  place_instances(n, node, copies, skin_valid, where, index, out);
}

void NodeImport::place_points(int n, const tinygltf::Node& node,
                              const std::vector<glm::dmat4>& copies, int index, const Node& out) {
  // Points and lines: at the node, or at each copy; a mirror reflects their positions.
  for (const PointsOrLines& drawn : meshes.points_and_lines[size_t(node.mesh)]) {
    const auto placed = [&](bool mirrored) {
      PointsOrLines p = drawn;
      p.node = index;
      p.node_to_world = out.world;
      if (mirrored) {
        for (vec3& position : p.positions) position.x = -position.x;
      }
      return p;
    };
    if (copies.empty()) {
      scene.points_and_lines.push_back(placed(out.mirrored));
      continue;
    }
    PointsOrLines plain = placed(false), reflected = placed(true);
    const Spatial to_node = inverse(out.world);
    for (const glm::dmat4& copy : copies) {
      const Decomposed c = decompose(world[n] * copy);
      if (!c.singular)
        (c.mirrored ? reflected : plain).copies.push_back(combine(to_node, c.spatial));
    }
    for (PointsOrLines* p : {&plain, &reflected}) {
      if (!p->copies.empty()) scene.points_and_lines.push_back(std::move(*p));
    }
  }
}

void NodeImport::place_instances(int n, const tinygltf::Node& node,
                                 const std::vector<glm::dmat4>& copies, bool skin_valid,
                                 const std::string& where, int index, const Node& out) {
  bool copies_reported = false;
  for (const PrimitiveDraw& draw : meshes.draws[size_t(node.mesh)]) {
    const uint32_t mesh = draw.mesh, material = draw.material;
    // An instance of this primitive with its material variants.
    const auto instance = [&](std::string name, uint32_t drawn_mesh, const Spatial& placed) {
      Instance i{std::move(name), drawn_mesh, material, placed, index};
      i.variant_materials = draw.variant_materials;
      i.default_material = material;
      return i;
    };
    if (skin_valid && scene.meshes[mesh].skinned()) {
      if (!copies.empty())
        report.warnings.push_back(where + ": a skinned mesh is drawn once; its " +
                                  std::to_string(copies.size()) +
                                  " EXT_mesh_gpu_instancing copies are left out");
      // glTF: a skinned mesh is placed by its joints alone; the node's transform is ignored.
      Instance skinned = instance(out.name, mesh, Spatial{});
      skinned.skin = node.skin;
      scene.instances.push_back(skinned);
      continue;
    }
    if (skin_valid) {
      report.warnings.push_back(where + ": has a skin but mesh primitive '" +
                                scene.meshes[mesh].name +
                                "' has no JOINTS_0/WEIGHTS_0; drawn unskinned");
    }
    if (copies.empty()) {
      scene.instances.push_back(
          instance(out.name, out.mirrored ? mirrored_copy_of(mesh) : mesh, out.world));
      continue;
    }
    // GPU instancing: each copy's world transform as a spatial, relative to the node's so that
    // copies follow the node's animation; mirrored copies draw the mirrored mesh, so they go
    // in an instance of their own.
    Instance plain = instance(out.name, mesh, out.world);
    Instance mirrored = instance(out.name + " (mirrored copies)", mirrored_copy_of(mesh), out.world);
    const Spatial to_node = inverse(out.world);
    for (size_t k = 0; k < copies.size(); ++k) {
      const Decomposed c = decompose(world[n] * copies[k]);
      if (c.singular) continue;  // a copy scaled to nothing draws nothing
      if (c.scale_deviation > 1e-4f || c.shear > 1e-4f) {
        if (options.unrepresentable == UnrepresentableTransform::refuse)
          throw Error(where + ": GPU instance " + std::to_string(k) +
                      " has non-uniform scale or shear that a spatial cannot hold");
        if (!copies_reported)
          report.transforms.push_back(
              TransformIssue{out.name + " (GPU instances)", c.scale_deviation, c.shear, true});
        copies_reported = true;
      }
      (c.mirrored ? mirrored : plain).copies.push_back(combine(to_node, c.spatial));
    }
    for (Instance* i : {&plain, &mirrored}) {
      if (!i->copies.empty()) scene.instances.push_back(std::move(*i));
    }
  }
}

uint32_t NodeImport::mirrored_copy_of(uint32_t plain) {
  auto [it, inserted] = mirrored_mesh.try_emplace(plain, 0u);
  if (inserted) {
    scene.meshes.push_back(mirrored_x(scene.meshes[plain]));
    it->second = uint32_t(scene.meshes.size() - 1);
  }
  return it->second;
}

void NodeImport::add_camera(const tinygltf::Node& node, const std::string& where, int index,
                            Node& out) {
  if (size_t(node.camera) >= model.cameras.size())
    throw Error(where + " refers to camera " + std::to_string(node.camera) +
                ", which does not exist");
  const tinygltf::Camera& c = model.cameras[node.camera];
  SceneCamera camera;
  camera.name = object_name(c.name, "camera", size_t(node.camera));
  camera.node = index;
  camera.camera.camera_to_world = Spatial{out.world.rotation, out.world.position, 1.0f};
  if (c.type == "perspective") {
    camera.camera.fov_y = glm::clamp(float(c.perspective.yfov), 0.01f, 3.1f);
    camera.camera.near_plane = std::max(float(c.perspective.znear), 1e-4f);
    camera.aspect_ratio = float(c.perspective.aspectRatio);
  } else {
    // glTF: ymag is half the view's height; the width follows from the image's aspect,
    // as a perspective camera's does (xmag / ymag is kept as the camera's aspect ratio).
    camera.camera.orthographic = true;
    camera.camera.half_height = std::abs(float(c.orthographic.ymag));
    camera.camera.near_plane = std::max(float(c.orthographic.znear), 0.0f);
    camera.camera.far_plane = float(c.orthographic.zfar);
    if (c.orthographic.ymag != 0.0)
      camera.aspect_ratio = std::abs(float(c.orthographic.xmag / c.orthographic.ymag));
    if (!(camera.camera.far_plane > camera.camera.near_plane) ||
        !(camera.camera.half_height > 0.0f))
      throw Error(where + ": orthographic camera '" + camera.name +
                  "' needs ymag != 0 and zfar > znear");
  }
  out.camera = int32_t(scene.cameras.size());
  scene.cameras.push_back(camera);
}

// KHR_lights_punctual: the light the node's extension names, at the node.
void NodeImport::add_light(const tinygltf::Value& extension, const std::string& where, int index,
                           Node& out) {
  const tinygltf::Value& light_value = extension.Get("light");
  if (!light_value.IsInt()) throw Error(where + ": KHR_lights_punctual.light must be an integer");
  const int light = light_value.GetNumberAsInt();
  if (light < 0 || size_t(light) >= model.lights.size())
    throw Error(where + " refers to light " + std::to_string(light) + ", which does not exist");
  const tinygltf::Light& l = model.lights[light];
  PunctualLight out_light;
  out_light.name = object_name(l.name, "light", size_t(light));
  const std::optional<LightType> type = light_type_from_name(l.type);
  if (!type)
    throw Error(where + ": light type '" + l.type + "' is not one of directional, point, spot");
  out_light.type = *type;
  if (l.color.size() == 3)
    out_light.color = vec3(float(l.color[0]), float(l.color[1]), float(l.color[2]));
  out_light.intensity = float(l.intensity);
  out_light.range = float(l.range);
  out_light.inner_cone = float(l.spot.innerConeAngle);
  out_light.outer_cone = float(l.spot.outerConeAngle);
  out_light.node = index;
  out_light.position = out.world.position;
  out_light.direction = out.world.apply_direction(vec3(0, 0, -1));
  out.light = int32_t(scene.lights.size());
  scene.lights.push_back(out_light);
}

}  // namespace

std::vector<int> import_nodes(const tinygltf::Model& model, const ImportedMeshes& meshes,
                              const ImportOptions& options, const std::string& where_file,
                              Scene& scene, ImportReport& report) {
  NodeImport walk{
      model, meshes, options, where_file, scene, report, node_parents(model, where_file)};
  const std::vector<int> roots = scene_roots(model, options, walk.parent, where_file);
  const size_t node_count = model.nodes.size();
  walk.scene_node.assign(node_count, -1);
  walk.world.resize(node_count);
  walk.hidden_below.assign(node_count, 0);
  std::vector<int> stack;
  std::vector<uint8_t> visited(node_count, 0);
  // Depth first in file order: roots and children are pushed in reverse.
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back(*it);
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (visited[n]++)
      throw Error(where_file + ": node " + std::to_string(n) + " is reached twice (a cycle)");
    walk.import_node(n);
    const std::vector<int>& children = model.nodes[n].children;
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
  }
  return walk.scene_node;
}

std::vector<Skin> import_skins(const tinygltf::Model& model, const std::vector<int>& scene_node,
                               const ImportOptions& options, ImportReport& report,
                               const std::string& where_file) {
  std::vector<Skin> skins;
  for (size_t i = 0; i < model.skins.size(); ++i) {
    const tinygltf::Skin& s = model.skins[i];
    Skin skin;
    skin.name = object_name(s.name, "skin", i);
    const std::string where = where_file + ": skin '" + skin.name + "'";
    if (s.joints.empty()) throw Error(where + " has no joints");
    for (int joint : s.joints) {
      if (joint < 0 || size_t(joint) >= scene_node.size())
        throw Error(where + ": joint " + std::to_string(joint) + " is not a node of the file");
      if (scene_node[size_t(joint)] < 0)
        throw Error(where + ": joint node " + std::to_string(joint) + " is not in the scene");
      skin.joints.push_back(scene_node[size_t(joint)]);
    }
    std::vector<glm::mat4> inverse_bind(s.joints.size(), glm::mat4(1.0f));
    if (s.inverseBindMatrices >= 0) {
      inverse_bind =
          gltf::read_mat4(model, s.inverseBindMatrices, where + " inverse bind matrices");
      if (inverse_bind.size() < s.joints.size()) {
        throw Error(where + ": " + std::to_string(inverse_bind.size()) +
                    " inverse bind matrices for " + std::to_string(s.joints.size()) + " joints");
      }
    }
    for (size_t j = 0; j < s.joints.size(); ++j) {
      const Decomposed d = decompose(glm::dmat4(inverse_bind[j]));
      const std::string joint_where = where + ", joint " + std::to_string(j);
      if (d.singular) throw Error(joint_where + ": the inverse bind matrix is singular");
      if (d.mirrored || d.scale_deviation > 1e-4f || d.shear > 1e-4f) {
        if (options.unrepresentable == UnrepresentableTransform::refuse) {
          throw Error(joint_where + ": the inverse bind matrix mirrors or has non-uniform scale " +
                      "or shear, which a spatial cannot hold");
        }
        report.transforms.push_back(TransformIssue{skin.name + " joint " + std::to_string(j),
                                                   d.scale_deviation, d.shear, true});
      }
      skin.inverse_bind.push_back(d.spatial);
    }
    skins.push_back(std::move(skin));
  }
  return skins;
}

}  // namespace versor::gltf
