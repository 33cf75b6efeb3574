// Reading glTF images, samplers, textures and materials (internal to the scene module):
// metallic-roughness materials with KHR_texture_transform, KHR_materials_emissive_strength and
// KHR_materials_anisotropy, plus the chapter's Phong terms for the same surface.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <string>

#include "versor/scene/gltf_import.h"
#include "versor/scene/scene.h"

namespace versor::gltf {

// Appends the file's images, samplers, textures and materials to `scene`, in file order (so that
// the file's indices are the scene's). Throws versor::Error starting with `where_file` for an
// image without data, a texture without a usable image or with a missing sampler, and a material
// texture sampling a TEXCOORD_n past kMaxUvSet.
void import_materials(const tinygltf::Model& model, const ImportOptions& options,
                      const std::string& where_file, Scene& scene);

// The index of glTF's default material (white, metallic 1, roughness 1) in `scene`, appended the
// first time a primitive without a material asks for it.
uint32_t default_material(Scene& scene);

}  // namespace versor::gltf
