// Reading glTF meshes (internal to the scene module): each triangle primitive becomes a scene
// mesh in the quaternion layout (vertex_streams.h builds its frames, hemisphere.h makes it
// consistent); POINTS and LINES primitives become points and lines.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "versor/scene/gltf_import.h"
#include "versor/scene/scene.h"

namespace versor::gltf {

// What each mesh of the file became, by the file's mesh index, for the nodes that draw it.
// A triangle primitive as the scene draws it: its mesh, its material, and its material under each
// KHR_materials_variants variant (empty: the file has none).
struct PrimitiveDraw {
  uint32_t mesh;
  uint32_t material;
  std::vector<uint32_t> variant_materials;
};

struct ImportedMeshes {
  std::vector<std::vector<PrimitiveDraw>> draws;
  std::vector<std::vector<PointsOrLines>> points_and_lines;       // not yet placed at a node
};

// Appends a mesh to scene.meshes per triangle primitive, in file order, and one PrimitiveReport
// each to report.primitives; a primitive of an unknown mode is left out with a warning. Needs the
// scene's materials (gltf_materials.h) and appends the default one when a primitive has none.
// Throws versor::Error starting with `where_file` and naming the mesh and primitive for bad data.
ImportedMeshes import_meshes(const tinygltf::Model& model, const ImportOptions& options,
                             const std::string& where_file, Scene& scene, ImportReport& report);

}  // namespace versor::gltf
