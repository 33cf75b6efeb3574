#include "versor/scene/gltf_import.h"

#include <tiny_gltf.h>

#include "gltf_animation.h"
#include "gltf_extensions.h"
#include "gltf_loader.h"
#include "gltf_materials.h"
#include "gltf_meshes.h"
#include "gltf_nodes.h"
#include "versor/error.h"

namespace versor {

namespace fs = std::filesystem;

// The file's parts in the order they refer to each other: materials (gltf_materials.cpp), meshes
// that name them (gltf_meshes.cpp), nodes that place the meshes (gltf_nodes.cpp), then the skins
// and animations that name the nodes.
Scene import_gltf(const fs::path& file, const ImportOptions& options, ImportReport* report_out) {
  ImportReport report;
  const std::string where_file = file.string();
  tinygltf::Model model = gltf::load_model(file, options.decode_images, report.warnings);
  if (std::string warning = gltf::undrawn_extensions_warning(where_file, model.extensionsUsed);
      !warning.empty())
    report.warnings.push_back(std::move(warning));

  Scene scene;
  scene.name = file.stem().string();
  gltf::import_materials(model, options, where_file, scene);
  scene.shading = ShadingModel::pbr;
  const gltf::ImportedMeshes meshes =
      gltf::import_meshes(model, options, where_file, scene, report);
  const std::vector<int> scene_node =
      gltf::import_nodes(model, meshes, options, where_file, scene, report);
  scene.skins = gltf::import_skins(model, scene_node, options, report, where_file);
  scene.animations = gltf::import_animations(model, scene_node, where_file, report.warnings);
  if (scene.instances.empty() && scene.points_and_lines.empty())
    report.warnings.push_back(where_file + ": the scene draws no meshes");
  try {
    validate(scene);
  } catch (const Error& e) {
    throw Error(where_file + ": " + e.what());  // e.g. a vertex naming a joint its skin lacks
  }
  if (report_out) *report_out = std::move(report);
  return scene;
}

}  // namespace versor
