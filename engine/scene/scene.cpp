#include "versor/scene/scene.h"

#include <algorithm>
#include <cmath>

#include "versor/error.h"

namespace versor {

void validate(const Scene& scene) {
  for (const Mesh& mesh : scene.meshes) {
    try {
      validate(mesh);
    } catch (const Error& e) {
      throw Error("scene '" + scene.name + "': " + e.what());
    }
  }
  for (const Texture& texture : scene.textures) {
    if (texture.image >= scene.images.size() ||
        (texture.sampler >= 0 && size_t(texture.sampler) >= scene.samplers.size())) {
      throw Error("scene '" + scene.name + "': a texture refers to a missing image or sampler");
    }
  }
  for (const Material& material : scene.materials) {
    for (const TextureRef& ref : {material.base_color_texture, material.normal_texture}) {
      if (ref.texture >= 0 && size_t(ref.texture) >= scene.textures.size()) {
        throw Error("scene '" + scene.name + "', material '" + material.name + "': texture " +
                    std::to_string(ref.texture) + " does not exist");
      }
    }
  }
  for (const Instance& instance : scene.instances) {
    const std::string where = "scene '" + scene.name + "', instance '" + instance.name + "': ";
    if (instance.mesh >= scene.meshes.size()) {
      throw Error(where + "mesh " + std::to_string(instance.mesh) + " does not exist");
    }
    if (instance.material >= scene.materials.size()) {
      throw Error(where + "material " + std::to_string(instance.material) + " does not exist");
    }
    const Spatial& s = instance.node_to_world;
    if (!(s.scale > 0.0f) || !std::isfinite(s.scale)) {
      throw Error(where + "scale " + std::to_string(s.scale) + " is not positive and finite");
    }
    if (!(std::abs(glm::length(s.rotation) - 1.0f) < 1e-3f)) {
      throw Error(where + "rotation is not a unit quaternion");
    }
    if (instance.skin >= 0) {
      if (size_t(instance.skin) >= scene.skins.size())
        throw Error(where + "skin " + std::to_string(instance.skin) + " does not exist");
      const Mesh& mesh = scene.meshes[instance.mesh];
      if (!mesh.skinned()) throw Error(where + "has a skin but its mesh has no JOINTS_0/WEIGHTS_0");
      const size_t joints = scene.skins[size_t(instance.skin)].joints.size();
      for (const auto* set : {&mesh.joints, &mesh.joints1}) {
        for (size_t v = 0; v < set->size(); ++v) {
          const u16vec4 j = (*set)[v];
          if (std::max({j.x, j.y, j.z, j.w}) >= joints) {
            throw Error(where + "vertex " + std::to_string(v) + " names joint " +
                        std::to_string(std::max({j.x, j.y, j.z, j.w})) + " but skin '" +
                        scene.skins[size_t(instance.skin)].name + "' has " +
                        std::to_string(joints) + " joints");
          }
        }
      }
    }
  }
  for (const Skin& skin : scene.skins) {
    const std::string where = "scene '" + scene.name + "', skin '" + skin.name + "': ";
    if (skin.inverse_bind.size() != skin.joints.size())
      throw Error(where + "needs one inverse bind transform per joint");
    for (int32_t joint : skin.joints) {
      if (joint < 0 || size_t(joint) >= scene.nodes.size())
        throw Error(where + "joint node " + std::to_string(joint) + " does not exist");
    }
  }
  for (size_t i = 0; i < scene.animations.size(); ++i) {
    validate_animation(scene.animations[i], scene.nodes.size(),
                       "scene '" + scene.name + "', animation '" + scene.animations[i].name + "'");
  }
}

std::vector<Spatial> bone_spatials(const Scene& scene, const Skin& skin) {
  std::vector<Spatial> bones;
  bones.reserve(skin.joints.size());
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    bones.push_back(combine(scene.nodes[size_t(skin.joints[j])].world, skin.inverse_bind[j]));
  }
  return bones;
}

}  // namespace versor
