#include "gltf_extensions.h"

#include <algorithm>

namespace versor::gltf {

const std::vector<std::string>& drawn_extensions() {
  static const std::vector<std::string> drawn{
      "EXT_mesh_gpu_instancing",
      "EXT_texture_webp",
      "EXT_meshopt_compression",
      "KHR_draco_mesh_compression",
      "KHR_lights_punctual",
      "KHR_materials_anisotropy",
      "KHR_materials_clearcoat",
      "KHR_materials_dispersion",
      "KHR_materials_emissive_strength",
      "KHR_materials_ior",
      "KHR_materials_iridescence",
      "KHR_materials_sheen",
      "KHR_materials_specular",
      "KHR_materials_transmission",
      "KHR_materials_unlit",
      "KHR_materials_variants",
      "KHR_materials_volume",
      "KHR_mesh_quantization",
      "KHR_meshopt_compression",
      "KHR_texture_transform"};
  return drawn;
}

bool drawn_extension(const std::string& name) {
  const auto& drawn = drawn_extensions();
  return std::find(drawn.begin(), drawn.end(), name) != drawn.end();
}

std::string undrawn_extensions_warning(const std::string& file,
                                       const std::vector<std::string>& used) {
  std::string names;
  for (const std::string& name : used) {
    if (!drawn_extension(name)) names += (names.empty() ? "" : ", ") + name;
  }
  if (names.empty()) return "";
  return file + ": uses " + names +
         ", which Versor does not draw; the file is drawn as if they were absent";
}

}  // namespace versor::gltf
