// validate(Scene): the one place that checks every index, count and number a later stage relies
// on, so that loaders, the embedding API and the GPU upload can index without looking.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "versor/error.h"
#include "versor/scene/scene.h"

namespace versor {

namespace {

bool finite(const vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finite(const vec2& v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

// Index `i` into a list of `size`, with -1 allowed where `optional`.
bool in_range(int64_t i, size_t size, bool optional = true) {
  return (optional && i == -1) || (i >= 0 && uint64_t(i) < size);
}

std::string quoted(const std::string& kind, const std::string& name, size_t index) {
  return kind + " '" + (name.empty() ? std::to_string(index) : name) + "'";
}

void check_spatial(const Spatial& s, const std::string& where) {
  if (!(s.scale > 0.0f) || !std::isfinite(s.scale))
    throw Error(where + "scale " + std::to_string(s.scale) + " is not positive and finite");
  if (!finite(s.position)) throw Error(where + "position is not finite");
  if (!(std::abs(glm::length(s.rotation) - 1.0f) < 1e-3f))
    throw Error(where + "rotation is not a unit quaternion");
}

void check_camera(const Camera& c, const std::string& where) {
  check_spatial(c.camera_to_world, where);
  if (c.orthographic) {
    if (!(c.half_height > 0.0f) || !std::isfinite(c.half_height))
      throw Error(where + "orthographic height " + std::to_string(c.half_height) +
                  " is not positive");
    if (!(c.near_plane >= 0.0f) || !(c.far_plane > c.near_plane) || !std::isfinite(c.far_plane))
      throw Error(where + "orthographic near and far planes " + std::to_string(c.near_plane) +
                  ", " + std::to_string(c.far_plane) + " are not 0 <= near < far");
    return;
  }
  if (!(c.fov_y > 0.0f && c.fov_y < std::numbers::pi_v<float>))
    throw Error(where + "field of view " + std::to_string(c.fov_y) + " is not in (0, pi)");
  if (!(c.near_plane > 0.0f) || !std::isfinite(c.near_plane))
    throw Error(where + "near plane " + std::to_string(c.near_plane) + " is not positive");
}

void check_nodes(const Scene& scene, const std::string& at) {
  for (size_t n = 0; n < scene.nodes.size(); ++n) {
    const Node& node = scene.nodes[n];
    const std::string where = at + quoted("node", node.name, n) + ": ";
    // Parents come before their children (update_world relies on it), which also rules out
    // cycles.
    if (!(node.parent >= -1 && node.parent < int64_t(n)))
      throw Error(where + "parent " + std::to_string(node.parent) +
                  " is not an earlier node (the hierarchy must be a tree in parent-first order)");
    if (!in_range(node.camera, scene.cameras.size()))
      throw Error(where + "camera " + std::to_string(node.camera) + " does not exist");
    if (!in_range(node.light, scene.lights.size()))
      throw Error(where + "light " + std::to_string(node.light) + " does not exist");
    check_spatial(node.local, where + "local ");
    check_spatial(node.world, where + "world ");
    for (const NodeTransform* t : {&node.rest, &node.pose}) {
      if (!finite(t->translation) || !finite(t->scale) ||
          !(glm::length(t->rotation) > 1e-6f && std::isfinite(glm::length(t->rotation))))
        throw Error(where + "its translation, rotation or scale is not finite");
    }
  }
}

void check_materials(const Scene& scene, const std::string& at) {
  for (size_t i = 0; i < scene.images.size(); ++i) {
    const ImageData& image = scene.images[i];
    const std::string where = at + quoted("image", image.name, i) + ": ";
    if (!image.rgba.empty() &&
        uint64_t(image.width) * image.height * 4 != uint64_t(image.rgba.size()))
      throw Error(where + std::to_string(image.rgba.size()) + " bytes of pixels for " +
                  std::to_string(image.width) + " x " + std::to_string(image.height));
    if (image.rgba.empty() && image.encoded.empty()) throw Error(where + "has no data");
  }
  for (size_t i = 0; i < scene.textures.size(); ++i) {
    const Texture& texture = scene.textures[i];
    if (texture.image >= scene.images.size())
      throw Error(at + "texture " + std::to_string(i) + ": image " + std::to_string(texture.image) +
                  " does not exist");
    if (!in_range(texture.sampler, scene.samplers.size()))
      throw Error(at + "texture " + std::to_string(i) + ": sampler " +
                  std::to_string(texture.sampler) + " does not exist");
  }
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    const std::string where = at + quoted("material", m.name, i) + ": ";
    for (const auto& [name, ref] : textures_of(m)) {
      if (!in_range(ref->texture, scene.textures.size()))
        throw Error(where + "the " + name + " texture " + std::to_string(ref->texture) +
                    " does not exist");
      if (ref->uv_set > kMaxUvSet)
        throw Error(where + "the " + name + " texture samples " + uv_set_name(ref->uv_set) +
                    "; Versor reads TEXCOORD_0 to " + uv_set_name(kMaxUvSet));
      const TextureTransform& t = ref->transform;
      if (!finite(t.offset) || !finite(t.scale) || !std::isfinite(t.rotation))
        throw Error(where + "the " + name + " texture's transform is not finite");
    }
    const float numbers[] = {m.opacity,
                             m.normal_scale,
                             m.specular,
                             m.shininess,
                             m.normal_strength,
                             m.pattern_cells,
                             m.checker_contrast,
                             m.metallic,
                             m.roughness,
                             m.occlusion_strength,
                             m.alpha_cutoff,
                             m.anisotropy_strength,
                             m.anisotropy_rotation,
                             m.dielectric.ior,
                             m.dielectric.factor,
                             m.clearcoat.factor,
                             m.clearcoat.roughness,
                             m.clearcoat.normal_scale,
                             m.sheen.roughness,
                             m.transmission.factor,
                             m.volume.thickness,
                             m.volume.attenuation_distance,
                             m.volume.dispersion,
                             m.iridescence.factor,
                             m.iridescence.ior,
                             m.iridescence.thickness_min,
                             m.iridescence.thickness_max};
    if (!finite(m.base_color) || !finite(m.emissive) || !finite(m.dielectric.color) ||
        !finite(m.sheen.color) || !finite(m.volume.attenuation_color) ||
        !std::all_of(std::begin(numbers), std::end(numbers),
                     [](float v) { return std::isfinite(v); }))
      throw Error(where + "a factor is not finite");
  }
}

// The TEXCOORD_n a material samples must exist on the meshes drawn with it (the Khronos
// validator's MESH_PRIMITIVE_TOO_FEW_TEXCOORDS); TEXCOORD_0 always exists (zeros when the source
// had none, see Mesh::uv_sets).
void check_uv_sets(const Scene& scene, const Instance& instance, const std::string& where) {
  const Mesh& mesh = scene.meshes[instance.mesh];
  // The material it has now and those its variants give it.
  std::vector<uint32_t> materials = instance.variant_materials;
  materials.push_back(instance.material);
  for (uint32_t material : materials) {
    const Material& m = scene.materials[material];
    for (const auto& [name, ref] : textures_of(m)) {
      if (ref->texture >= 0 && ref->uv_set <= kMaxUvSet && ref->uv_set > 0 &&
          mesh.uv_sets[ref->uv_set].empty())
        throw Error(where + "material '" + m.name + "' samples TEXCOORD_" +
                    std::to_string(ref->uv_set) + " (" + name + " texture), which mesh '" +
                    mesh.name + "' does not have");
    }
  }
}

// What an instance and a points-or-lines primitive share: a material, a node and where they
// stand in the world (their own spatial and their copies').
template <class Placed>
void check_placement(const Placed& p, const Scene& scene, const std::string& where) {
  if (p.material >= scene.materials.size())
    throw Error(where + "material " + std::to_string(p.material) + " does not exist");
  if (!in_range(p.node, scene.nodes.size()))
    throw Error(where + "node " + std::to_string(p.node) + " does not exist");
  check_spatial(p.node_to_world, where);
  for (size_t k = 0; k < p.copies.size(); ++k)
    check_spatial(p.copies[k], where + "copy " + std::to_string(k) + ": ");
}

void check_instances(const Scene& scene, const std::string& at) {
  for (size_t i = 0; i < scene.points_and_lines.size(); ++i) {
    const PointsOrLines& p = scene.points_and_lines[i];
    const std::string where = at + quoted("points or lines", p.name, i) + ": ";
    check_placement(p, scene, where);
    if (!p.colors.empty() && p.colors.size() != p.positions.size())
      throw Error(where + std::to_string(p.colors.size()) + " colours for " +
                  std::to_string(p.positions.size()) + " positions");
    if (p.indices.empty() || (p.kind == PrimitiveKind::lines && p.indices.size() % 2 != 0))
      throw Error(where + std::to_string(p.indices.size()) + " indices make no whole " +
                  (p.kind == PrimitiveKind::lines ? "segments" : "points"));
    for (uint32_t index : p.indices) {
      if (index >= p.positions.size())
        throw Error(where + "index " + std::to_string(index) + " is out of range for " +
                    std::to_string(p.positions.size()) + " positions");
    }
    for (const vec3& v : p.positions) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw Error(where + "a position is not finite");
    }
  }
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& instance = scene.instances[i];
    const std::string where = at + quoted("instance", instance.name, i) + ": ";
    if (instance.mesh >= scene.meshes.size())
      throw Error(where + "mesh " + std::to_string(instance.mesh) + " does not exist");
    check_placement(instance, scene, where);
    if (!instance.variant_materials.empty()) {
      if (instance.variant_materials.size() != scene.variants.size())
        throw Error(where + std::to_string(instance.variant_materials.size()) +
                    " variant materials for the scene's " + std::to_string(scene.variants.size()) +
                    " material variants");
      for (uint32_t m : instance.variant_materials)
        if (m >= scene.materials.size())
          throw Error(where + "variant material " + std::to_string(m) + " does not exist");
      if (instance.default_material >= scene.materials.size())
        throw Error(where + "default material " + std::to_string(instance.default_material) +
                    " does not exist");
    }
    if (scene.meshes[instance.mesh].morphed() && instance.node >= 0 &&
        scene.nodes[size_t(instance.node)].weights.size() !=
            scene.meshes[instance.mesh].targets.size())
      throw Error(where + "its node has " +
                  std::to_string(scene.nodes[size_t(instance.node)].weights.size()) +
                  " morph weights for the mesh's " +
                  std::to_string(scene.meshes[instance.mesh].targets.size()) + " targets");
    if (instance.skin >= 0 && !instance.copies.empty())
      throw Error(where + "is skinned and has GPU-instanced copies, which Versor does not draw");
    check_uv_sets(scene, instance, where);
    if (!in_range(instance.skin, scene.skins.size()))
      throw Error(where + "skin " + std::to_string(instance.skin) + " does not exist");
    if (instance.skin < 0) continue;
    const Mesh& mesh = scene.meshes[instance.mesh];
    if (!mesh.skinned()) throw Error(where + "has a skin but its mesh has no JOINTS_0/WEIGHTS_0");
    const Skin& skin = scene.skins[size_t(instance.skin)];
    for (const InfluenceSet& set : mesh.influences) {
      for (size_t v = 0; v < set.joints.size(); ++v) {
        const u16vec4 j = set.joints[v];
        const uint16_t largest = std::max({j.x, j.y, j.z, j.w});
        if (largest >= skin.joints.size()) {
          throw Error(where + "vertex " + std::to_string(v) + " names joint " +
                      std::to_string(largest) + " but skin '" + skin.name + "' has " +
                      std::to_string(skin.joints.size()) + " joints");
        }
      }
    }
  }
}

void check_skins(const Scene& scene, const std::string& at) {
  for (size_t k = 0; k < scene.skins.size(); ++k) {
    const Skin& skin = scene.skins[k];
    const std::string where = at + quoted("skin", skin.name, k) + ": ";
    if (skin.joints.empty()) throw Error(where + "has no joints (glTF requires at least one)");
    if (skin.inverse_bind.size() != skin.joints.size())
      throw Error(where + "needs one inverse bind transform per joint");
    for (size_t j = 0; j < skin.joints.size(); ++j) {
      if (!in_range(skin.joints[j], scene.nodes.size(), false))
        throw Error(where + "joint node " + std::to_string(skin.joints[j]) + " does not exist");
      check_spatial(skin.inverse_bind[j], where + "inverse bind " + std::to_string(j) + ": ");
    }
  }
}

void check_cameras_and_lights(const Scene& scene, const std::string& at) {
  for (size_t i = 0; i < scene.cameras.size(); ++i) {
    const SceneCamera& c = scene.cameras[i];
    const std::string where = at + quoted("camera", c.name, i) + ": ";
    if (!in_range(c.node, scene.nodes.size()))
      throw Error(where + "node " + std::to_string(c.node) + " does not exist");
    if (!(std::isfinite(c.aspect_ratio) && c.aspect_ratio >= 0.0f))
      throw Error(where + "aspect ratio " + std::to_string(c.aspect_ratio) + " is not valid");
    check_camera(c.camera, where);
  }
  check_camera(scene.camera, at + "the view camera: ");
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const PunctualLight& l = scene.lights[i];
    const std::string where = at + quoted("light", l.name, i) + ": ";
    if (!in_range(l.node, scene.nodes.size()))
      throw Error(where + "node " + std::to_string(l.node) + " does not exist");
    if (l.type != LightType::directional && l.type != LightType::point && l.type != LightType::spot)
      throw Error(where + "has an unknown type");
    const float numbers[] = {l.intensity, l.range, l.inner_cone, l.outer_cone};
    if (!finite(l.color) || !finite(l.position) || !finite(l.direction) ||
        !std::all_of(std::begin(numbers), std::end(numbers),
                     [](float v) { return std::isfinite(v); }))
      throw Error(where + "a colour, intensity, range, cone angle or placement is not finite");
    if (!(glm::length(l.direction) > 0.0f)) throw Error(where + "its direction is zero");
    if (l.range < 0.0f) throw Error(where + "range " + std::to_string(l.range) + " is negative");
  }
  if (!finite(scene.light.color) || !finite(scene.light.direction_to_light) ||
      !(glm::length(scene.light.direction_to_light) > 0.0f) || !finite(scene.ambient))
    throw Error(at + "the default light or the ambient colour is not finite");
}

// A node's meshes are mirrored once, at load (mirrored_x): an animation may not change whether
// its local transform reflects.
void check_animated_mirrors(const Scene& scene, const Animation& a, const std::string& where) {
  for (const AnimationChannel& c : a.channels) {
    if (c.path != AnimationPath::scale) continue;
    const Node& node = scene.nodes[size_t(c.node)];
    const bool parent_mirrored = node.parent >= 0 && scene.nodes[size_t(node.parent)].mirrored;
    const bool local_mirrors = node.mirrored != parent_mirrored;
    const size_t step = c.interpolation == Interpolation::cubic_spline ? 3 : 1;
    for (size_t k = step / 2; k < c.values.size(); k += step) {
      const float determinant_sign = c.values[k].x * c.values[k].y * c.values[k].z;
      if (determinant_sign != 0.0f && (determinant_sign < 0.0f) != local_mirrors)
        throw Error(where + ": scale key " + std::to_string(k / step) + " of node '" + node.name +
                    "' " + (local_mirrors ? "undoes" : "adds") +
                    " a mirror, which Versor cannot draw (mirrored meshes are made at load)");
    }
  }
}

void check_levels_of_detail(const Scene& scene, const std::string& at) {
  if (scene.levels_of_detail.size() > scene.meshes.size())
    throw Error(at + std::to_string(scene.levels_of_detail.size()) +
                " lists of levels of detail for " + std::to_string(scene.meshes.size()) +
                " meshes");
  for (size_t m = 0; m < scene.levels_of_detail.size(); ++m) {
    const std::string where = at + quoted("mesh", scene.meshes[m].name, m) + ": level of detail ";
    float before = 0.0f;
    for (size_t k = 0; k < scene.levels_of_detail[m].size(); ++k) {
      const MeshLevel& level = scene.levels_of_detail[m][k];
      const std::string which = where + std::to_string(k + 1);
      if (level.mesh >= scene.meshes.size() || level.mesh == m)
        throw Error(which + " names mesh " + std::to_string(level.mesh) + ", which is " +
                    (level.mesh == m ? "the mesh itself" : "out of range"));
      const Mesh& mesh = scene.meshes[level.mesh];
      if (mesh.skinned() || mesh.morphed() || scene.meshes[m].skinned() ||
          scene.meshes[m].morphed())
        throw Error(which + ": skinned and morphed meshes have no levels of detail");
      if (!std::isfinite(level.error) || level.error < before)
        throw Error(which + ": error " + std::to_string(level.error) +
                    " is not finite or smaller than the level before's");
      before = level.error;
    }
  }
}

}  // namespace

void validate(const Scene& scene) {
  const std::string at = "scene '" + scene.name + "', ";
  for (const Mesh& mesh : scene.meshes) {
    try {
      validate(mesh);
    } catch (const Error& e) {
      throw Error(at + e.what());
    }
  }
  check_levels_of_detail(scene, at);
  check_nodes(scene, at);
  check_materials(scene, at);
  check_skins(scene, at);
  check_instances(scene, at);
  check_cameras_and_lights(scene, at);
  for (size_t i = 0; i < scene.animations.size(); ++i) {
    const std::string where = at + quoted("animation", scene.animations[i].name, i);
    validate_animation(scene.animations[i], scene.nodes.size(), where);
    check_animated_mirrors(scene, scene.animations[i], where);
  }
}

}  // namespace versor
