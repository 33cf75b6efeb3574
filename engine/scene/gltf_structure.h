// A structural check of a glTF file's JSON against the parts of the glTF 2.0 schema that Versor
// reads (internal to the scene module). tinygltf skips members of the wrong type silently, which
// would turn a malformed file into a quietly wrong picture; this check refuses it instead, naming
// the member by its JSON pointer ("/meshes/0/primitives is an object, expected an array").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace versor::gltf {

// Throws versor::Error starting with the file's path. For .glb files the JSON chunk is checked,
// after the container header (magic, version, lengths). Returns the parsed JSON.
nlohmann::json check_structure(const std::filesystem::path& file);

// A .glb file's bytes with its JSON chunk replaced by `json` (padded as the container requires).
std::vector<unsigned char> glb_with_json(const std::filesystem::path& file,
                                         const std::string& json);

}  // namespace versor::gltf
