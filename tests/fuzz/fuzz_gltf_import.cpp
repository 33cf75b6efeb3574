// libFuzzer target for the glTF importer: the input is a .glb file, or a .gltf JSON text when it
// starts with '{' (its buffers must then be data URIs). Any outcome but a versor::Error or a
// scene is a bug; AddressSanitizer and UndefinedBehaviorSanitizer watch the rest.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "versor/error.h"
#include "versor/scene/gltf_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("versor-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const bool json = size > 0 && data[0] == '{';
  const std::filesystem::path file = dir / (json ? "input.gltf" : "input.glb");
  if (std::FILE* f = std::fopen(file.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  try {
    versor::ImportOptions options;
    options.decode_images = false;
    versor::import_gltf(file, options);
  } catch (const versor::Error&) {
  }
  return 0;
}
