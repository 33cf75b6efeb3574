// Reading the glTF node hierarchy (internal to the scene module): nodes as spatials (the nearest
// one to each world matrix, mirrors split off in x), the instances, points and lines, cameras
// and lights they place, EXT_mesh_gpu_instancing copies, and skins.
#pragma once

#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "gltf_meshes.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/scene.h"

namespace versor::gltf {

// Appends the nodes of the file's chosen scene (ImportOptions::gltf_scene, else its default) to
// scene.nodes, depth first in file order, with what they draw: instances of `meshes` (mirrored
// nodes draw mirrored copies of their meshes, appended to scene.meshes), points and lines,
// cameras and lights. Returns the file's node indices mapped to scene.nodes (-1: not in the
// scene). Transforms a spatial cannot hold are approximated and reported, or refused, as
// options.unrepresentable says. Throws versor::Error starting with `where_file` for a hierarchy
// that is not a tree, a missing scene, or a node naming a mesh, skin, camera or light that does
// not exist.
std::vector<int> import_nodes(const tinygltf::Model& model, const ImportedMeshes& meshes,
                              const ImportOptions& options, const std::string& where_file,
                              Scene& scene, ImportReport& report);

// The skins: joints as scene nodes (scene_node from import_nodes), inverse bind matrices as
// spatials (what a spatial cannot hold is reported like a node's transform, or refused).
std::vector<Skin> import_skins(const tinygltf::Model& model, const std::vector<int>& scene_node,
                               const ImportOptions& options, ImportReport& report,
                               const std::string& where_file);

}  // namespace versor::gltf
