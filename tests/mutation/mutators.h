// Structure-aware mutators for the full-path mutation campaign (mutation_campaign.cpp): each takes
// a valid file's bytes and returns a damaged copy that still parses as far as its container goes,
// so that the damage reaches the checks behind the parser.
#pragma once

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace versor::mutation {

using Bytes = std::vector<uint8_t>;

// What a mutant changed, for the report of a finding.
struct Mutant {
  Bytes bytes;
  std::string description;
};

// A glTF file: .glb (JSON chunk re-written with its length, BIN chunk as it was or with bytes
// flipped) or .gltf JSON text. Mutates 1 to 3 things: indices, counts, offsets, byte lengths,
// component types, types, URIs, enum strings and numbers in the JSON; members removed; bytes in
// the BIN chunk or in a sidecar file of `sidecars` (buffers, images) that the caller writes beside
// the mutant.
Mutant mutate_gltf(const Bytes& file, bool binary, std::vector<Bytes>& sidecars, std::mt19937& random);

// A .vsr file: decoded, one to three fields of the scene changed (indices of meshes, materials,
// nodes, parents, cameras, lights, skins, joints, textures, samplers, animation targets; counts by
// resizing arrays; numbers made NaN, infinite, zero or negative), encoded again, so that the
// checksum is right and the mutant reaches the scene checks; or, one time in four, bytes of the
// payload changed and the checksum fixed up.
Mutant mutate_vsr(const Bytes& file, std::mt19937& random);

}  // namespace versor::mutation
