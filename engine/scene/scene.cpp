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
  for (const Node& node : scene.nodes) {
    const std::string where = "scene '" + scene.name + "', node '" + node.name + "': ";
    if (node.mesh >= scene.meshes.size()) {
      throw Error(where + "mesh " + std::to_string(node.mesh) + " does not exist");
    }
    if (node.material >= scene.materials.size()) {
      throw Error(where + "material " + std::to_string(node.material) + " does not exist");
    }
    const Spatial& s = node.node_to_world;
    if (!(s.scale > 0.0f) || !std::isfinite(s.scale)) {
      throw Error(where + "scale " + std::to_string(s.scale) + " is not positive and finite");
    }
    if (!(std::abs(glm::length(s.rotation) - 1.0f) < 1e-3f)) {
      throw Error(where + "rotation is not a unit quaternion");
    }
  }
}

}  // namespace versor
