// Where the third-party test models are: $VERSOR_ASSETS, else ../shared/assets/gltf beside the
// source tree. Where that folder exists (CI), a missing model fails the test that needs it;
// only on a machine without it do such tests skip, with a message.
#pragma once

#include <gtest/gtest.h>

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

// True where the models must be there: VERSOR_ASSETS is set, or the default folder exists.
inline bool assets_required() {
  std::error_code error;
  return std::getenv("VERSOR_ASSETS") != nullptr ||
         std::filesystem::is_directory(VERSOR_DEFAULT_ASSETS, error);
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

// Every shared model: Versor draws them all (the name stays for the tests that say so).
inline std::vector<std::filesystem::path> drawable_asset_models() {
  return asset_models();
}

}  // namespace versor::test

// Fails the test where the models are required (see assets_required) and skips it elsewhere.
#define VERSOR_REQUIRE_MODEL(file)                                                      \
  do {                                                                                  \
    if (!std::filesystem::exists(file)) {                                               \
      if (::versor::test::assets_required()) FAIL() << "missing test model " << (file); \
      GTEST_SKIP() << "no " << (file) << " (set VERSOR_ASSETS)";                        \
    }                                                                                   \
  } while (false)
#define VERSOR_REQUIRE_MODELS(models)                                      \
  do {                                                                     \
    if ((models).empty()) {                                                \
      if (::versor::test::assets_required())                               \
        FAIL() << "no test models under " << ::versor::test::assets_dir(); \
      GTEST_SKIP() << "no models under " << ::versor::test::assets_dir()   \
                   << " (set VERSOR_ASSETS)";                              \
    }                                                                      \
  } while (false)
