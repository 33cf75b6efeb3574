// Loading a glTF file with tinygltf (internal to the scene module): the structural check first
// (gltf_structure.h), every file access confined to the asset's folder, images decoded to RGBA8
// or kept as their encoded bytes.
#pragma once

#include <tiny_gltf.h>

#include <filesystem>
#include <string>
#include <vector>

namespace versor::gltf {

// Throws versor::Error starting with the file's path. Warnings from the parser are appended.
// With decode_images false, each tinygltf::Image holds the file's encoded bytes and width 0.
tinygltf::Model load_model(const std::filesystem::path& file, bool decode_images,
                           std::vector<std::string>& warnings);

}  // namespace versor::gltf
