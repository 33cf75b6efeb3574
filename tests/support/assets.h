// Where the third-party test models are: $VERSOR_ASSETS, else ../shared/assets/gltf beside the
// source tree. Tests that need them skip with a message only when neither exists.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace versor::test {

inline std::filesystem::path assets_dir() {
  if (const char* env = std::getenv("VERSOR_ASSETS")) return env;
  return VERSOR_DEFAULT_ASSETS;
}

// Every .gltf and .glb under the assets folder, sorted.
inline std::vector<std::filesystem::path> asset_models() {
  std::vector<std::filesystem::path> models;
  std::error_code error;
  if (!std::filesystem::is_directory(assets_dir(), error)) return models;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(assets_dir(), error)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".gltf" || ext == ".glb") models.push_back(entry.path());
  }
  std::sort(models.begin(), models.end());
  return models;
}

}  // namespace versor::test
