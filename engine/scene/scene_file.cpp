#include "versor/scene/scene_file.h"

#include <algorithm>

#include "versor/error.h"
#include "versor/scene/vsr_format.h"

namespace versor {

Scene load_scene_file(const std::filesystem::path& file, const ImportOptions& options,
                      ImportReport* report) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension == ".gltf" || extension == ".glb") return import_gltf(file, options, report);
  if (extension == ".vsr") {
    if (options.gltf_scene > 0)
      throw Error(file.string() +
                  ": a .vsr file holds one scene (the one it was converted from); "
                  "there is no scene " +
                  std::to_string(options.gltf_scene));
    return load_vsr(file);
  }
  throw Error(file.string() + ": unknown scene file type '" + extension +
              "' (Versor reads .gltf, .glb and .vsr)");
}

}  // namespace versor
