// What a glTF object is called in the scene and in messages (internal to the scene module).
#pragma once

#include <cstddef>
#include <string>

namespace versor::gltf {

// The file's name for the object, or "<kind> <index>" where it has none (glTF names are optional).
inline std::string object_name(const std::string& name, const char* kind, size_t index) {
  return name.empty() ? std::string(kind) + " " + std::to_string(index) : name;
}

}  // namespace versor::gltf
