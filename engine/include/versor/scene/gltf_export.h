// Writing the processed meshes back as standard glTF 2.0, for other tools to use or check.
//
// The input file's structure is kept (nodes, materials, textures, skins, animations, cameras,
// extensions); each primitive, in the same order, gets new accessors for the processed mesh:
// POSITION; NORMAL, TANGENT (w = handedness) and the custom attribute _QTANGENT (VEC4 FLOAT, the
// unit frame quaternion x, y, z, w) all regenerated from the quaternion; TEXCOORD_0/1 and
// JOINTS_0/WEIGHTS_0 (and _1) where the input had them; 32-bit indices. Morph targets are dropped
// (the vertices changed). Buffers and images are written beside the output as separate files.
#pragma once

#include <cstddef>
#include <filesystem>

#include "versor/scene/scene.h"

namespace versor {

// `scene` is the import of `input`; its first `primitive_count` meshes are the processed
// primitives in file order (ImportReport::primitives.size()). Throws versor::Error naming the
// file on failure.
void export_processed_gltf(const std::filesystem::path& input, const Scene& scene,
                           size_t primitive_count, const std::filesystem::path& output);

}  // namespace versor
