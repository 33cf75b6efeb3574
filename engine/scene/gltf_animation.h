// Reading glTF animations (internal to the scene module): channels of translation, rotation and
// scale with STEP, LINEAR and CUBICSPLINE samplers, retargeted to the scene's node indices.
#pragma once

#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "versor/scene/animation.h"

namespace versor::gltf {

// scene_node maps the file's node indices to Scene::nodes (-1: not in the scene). Channels that
// target nodes outside the scene, or morph-target weights, are left out with a warning. Throws
// versor::Error starting with `where_file` for malformed animations.
std::vector<Animation> import_animations(const tinygltf::Model& model,
                                         const std::vector<int>& scene_node,
                                         const std::string& where_file,
                                         std::vector<std::string>& warnings);

}  // namespace versor::gltf
