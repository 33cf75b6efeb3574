#include "versor/scene/scene.h"

#include "versor/error.h"

namespace versor {

std::vector<Spatial> bone_spatials(const Scene& scene, const Skin& skin) {
  std::vector<Spatial> bones;
  bones.reserve(skin.joints.size());
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    bones.push_back(combine(scene.nodes[size_t(skin.joints[j])].world, skin.inverse_bind[j]));
  }
  return bones;
}

}  // namespace versor
