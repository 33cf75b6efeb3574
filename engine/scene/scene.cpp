#include "versor/scene/scene.h"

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
  }
}

}  // namespace versor
