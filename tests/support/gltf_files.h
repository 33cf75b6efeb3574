// What the glTF tests share: an import's error message, and gltfpack (the Debian package, found
// at configure time) writing a quantized or compressed copy of a model.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include "refusal.h"
#include "versor/scene/gltf_import.h"

namespace versor::test {

// The message import_gltf throws for `file` (images left encoded), or "accepted".
inline std::string import_error(const std::filesystem::path& file) {
  ImportOptions options;
  options.decode_images = false;
  return error_message([&] { import_gltf(file, options); });
}

// Runs gltfpack with `options` (e.g. "" or "-cc") from `in` to `out`; returns its exit status.
inline int gltfpack(const std::filesystem::path& in, const std::filesystem::path& out,
                    const char* options) {
  const std::string command = std::string(VERSOR_GLTFPACK) + " " + options + " -i '" + in.string() +
                              "' -o '" + out.string() + "' > /dev/null 2>&1";
  return std::system(command.c_str());
}

}  // namespace versor::test
