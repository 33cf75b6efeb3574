// The third-party test models: where they are ($VERSOR_ASSETS, else ../shared/assets/gltf beside
// the source tree), what a test does when one is missing, and how the picture tests load one.
//
// One rule for a missing model: where the assets folder exists (as in CI, ../shared/assets/gltf
// beside the repository), a missing model fails the test and names the file; only where there is
// no assets folder at all does the test skip, saying so. The shell tests and the tests CMake
// registers follow the same rule (tests/support/assets.sh, with_models.sh).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::test {

inline std::filesystem::path assets_dir() {
  if (const char* env = std::getenv("VERSOR_ASSETS")) return env;
  return VERSOR_DEFAULT_ASSETS;
}

// The shared model at `relative` in the assets folder, e.g. asset_model("Box/Box.glb").
inline std::filesystem::path asset_model(const std::string& relative) {
  return assets_dir() / relative;
}

// A material-extension model beside the assets folder, e.g.
// material_model("UnlitTest/UnlitTest.gltf") in ../shared/assets/gltf-materials (a folder of its
// own: some require their extension).
inline std::filesystem::path material_model(const std::string& relative) {
  return assets_dir().parent_path() / "gltf-materials" / relative;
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

// The material-extension models whose extensions Versor draws, which the suites over every
// model take too.
inline const std::vector<std::string>& drawn_material_models() {
  static const std::vector<std::string> models{
      "UnlitTest/UnlitTest.gltf", "ClearCoatTest/ClearCoatTest.gltf",
      "ClearCoatCarPaint/ClearCoatCarPaint.gltf", "SheenCloth/SheenCloth.gltf",
      "SpecularTest/SpecularTest.gltf", "MaterialsVariantsShoe/MaterialsVariantsShoe.gltf",
      "TransmissionTest/TransmissionTest.gltf",
      "TransmissionRoughnessTest/TransmissionRoughnessTest.gltf",
      "AttenuationTest/AttenuationTest.gltf", "IridescenceSuzanne/IridescenceSuzanne.gltf"};
  return models;
}

// Every shared model (Versor draws them all) and the drawn material-extension models.
inline std::vector<std::filesystem::path> drawable_asset_models() {
  std::vector<std::filesystem::path> models = asset_models();
  if (models.empty()) return models;  // no assets folder: the suites skip, as they say
  for (const std::string& m : drawn_material_models()) models.push_back(material_model(m));
  return models;
}

// What a test does about a model it cannot have: skip (no assets folder here) or fail.
struct MissingModel {
  bool skip = false;
  std::string message;
};

// Empty when there is nothing missing (`missing` is empty); otherwise the one rule above, with
// `missing` naming what is not there.
inline std::optional<MissingModel> missing_model_verdict(const std::string& missing) {
  if (missing.empty()) return std::nullopt;
  std::error_code error;
  const std::filesystem::path dir = assets_dir();
  if (std::filesystem::is_directory(dir, error))
    return MissingModel{false, "missing test model: " + missing + " (the assets folder " +
                                   dir.string() + " is there, so the model must be too)"};
  return MissingModel{true, "no shared assets folder at " + dir.string() +
                                " (set VERSOR_ASSETS to use one elsewhere); needs " + missing};
}

inline std::optional<MissingModel> missing_model(const std::filesystem::path& file) {
  std::error_code error;
  return missing_model_verdict(std::filesystem::exists(file, error) ? "" : file.string());
}

// For the tests over every shared model: the list must not be empty.
inline std::optional<MissingModel> missing_models(
    const std::vector<std::filesystem::path>& models) {
  return missing_model_verdict(models.empty() ? "the models under " + assets_dir().string() : "");
}

// Import options for a test that does not look at textures: the images stay encoded.
inline ImportOptions images_left_encoded() {
  ImportOptions options;
  options.decode_images = false;
  return options;
}

// `file` imported with `options` and seen from its default view (its first camera, else framed
// whole; use_default_view): a model as the picture tests draw it.
inline Scene load_framed(const std::filesystem::path& file, const ImportOptions& options = {},
                         ImportReport* report = nullptr) {
  Scene scene = import_gltf(file, options, report);
  use_default_view(scene);
  return scene;
}

}  // namespace versor::test

// In a test body: ends the test when the shared model `file` is missing, by the rule above.
#define VERSOR_REQUIRE_MODEL(file) VERSOR_END_TEST_IF_MISSING(::versor::test::missing_model(file))
// In a test body: ends the test when `models` (a list of shared models) is empty.
#define VERSOR_REQUIRE_MODELS(models) \
  VERSOR_END_TEST_IF_MISSING(::versor::test::missing_models(models))
#define VERSOR_END_TEST_IF_MISSING(verdict)                                \
  do {                                                                     \
    if (const auto versor_missing_ = (verdict)) {                          \
      if (versor_missing_->skip) GTEST_SKIP() << versor_missing_->message; \
      FAIL() << versor_missing_->message;                                  \
    }                                                                      \
  } while (false)
