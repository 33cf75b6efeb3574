// .vsr: Versor's native scene file. Everything the renderer needs, already processed (quaternion
// frames, hemisphere-consistent meshes, mirrored copies, spatials), so loading is reading.
//
// Layout, little-endian:
//   bytes 0-7    magic "VERSOR\r\n" (the line break catches text-mode transfer damage)
//   bytes 8-11   format version (kVsrVersion)
//   bytes 12-15  reserved, 0
//   bytes 16-23  payload size in bytes
//   bytes 24-31  FNV-1a 64-bit hash of the payload
//   bytes 32-    payload: the scene, field by field (see vsr_format.cpp): strings and arrays are
//                a 64-bit count followed by the elements. Each mesh's vertices are stored as the
//                GPU reads them, in the mesh's vertex format: the compact stream (the default:
//                its ranges, 16-byte vertices, a 4-byte stream per further UV set, 8-bit joints
//                and weights, geometry/compact_vertices.h), or float (position.xyz + handedness
//                and quaternion x, y, z, w as float4s). A compact mesh is read back as the GPU
//                decodes it; uploading it again encodes it to the same codes. The reference
//                pipeline's NORMAL/TANGENT are float in a float file; in a compact one they are
//                octahedral directions (4 bytes each, math/octahedral.h) where they are unit
//                vectors whose handedness is the frame's, float otherwise. Indices are 16-bit
//                where the vertex count allows.
// Images are kept as their encoded PNG/JPEG bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "versor/geometry/compact_vertices.h"
#include "versor/scene/scene.h"

namespace versor {

// 2: reference NORMAL/TANGENT; 3: skins, animations; 4: metallic-roughness materials, alpha,
// texture transforms, sampler mip modes, the shading model; 5: anisotropy; 10: compact vertices;
// 11: octahedral reference frames, 16-bit indices; 12: levels of detail; 13: unlit;
// 14: ior, specular, clearcoat, sheen, transmission, volume, dispersion, iridescence, material
// variants
inline constexpr uint32_t kVsrVersion = 14;

std::vector<uint8_t> encode_vsr(const Scene& scene, VertexFormat format = VertexFormat::compact);
// Throws versor::Error when the bytes are not a valid .vsr of this version: wrong magic, other
// version, checksum mismatch, truncation, counts that do not fit, or a scene that fails
// validate(). `name` prefixes the messages (normally the file's path).
Scene decode_vsr(std::span<const uint8_t> bytes, const std::string& name);

// File forms of the above; errors name the file.
void save_vsr(const std::filesystem::path& file, const Scene& scene,
              VertexFormat format = VertexFormat::compact);
Scene load_vsr(const std::filesystem::path& file);

}  // namespace versor
