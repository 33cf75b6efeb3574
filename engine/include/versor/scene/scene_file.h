// Opening a scene file of any kind Versor reads.
#pragma once

#include <filesystem>

#include "versor/scene/gltf_import.h"
#include "versor/scene/scene.h"

namespace versor {

// .gltf / .glb through import_gltf (with `options`), .vsr through load_vsr. Throws
// versor::Error naming the file for a missing file, an unknown extension or bad content.
Scene load_scene_file(const std::filesystem::path& file, const ImportOptions& options = {},
                      ImportReport* report = nullptr);

}  // namespace versor
