// versor-bench gltf-files: what the files optimizers write cost and save. The load time (parse,
// decode, frames, hemisphere preprocessing; images left encoded) of the largest shared models as
// they are, as gltfpack writes them by default (KHR_mesh_quantization) and with -cc
// (EXT_meshopt_compression), and of a Draco-compressed file against its uncompressed original,
// with the file sizes; and the GPU morph pass's cost per vertex against the skinning pass's on the
// same run.
#pragma once

#include <cstdint>
#include <filesystem>

#include "versor/gpu/context.h"

namespace versor::bench {

// The bytes of a glTF file without its images (which the optimizers' forms do not change): the
// file, its external buffers, less the buffer views that hold embedded images.
uintmax_t file_bytes(const std::filesystem::path& file);

// Runs gltfpack with `options` on `model`, writing dir/STEM.FORM.glb; returns that path. Throws
// versor::Error when gltfpack fails or is missing.
std::filesystem::path pack(const std::filesystem::path& model, const std::filesystem::path& dir,
                           const char* form, const char* options);

// Prints the tables; returns 0. Throws versor::Error when a model or gltfpack is missing.
int run_gltf_files(gpu::Context& context, const std::filesystem::path& assets, int repetitions);

}  // namespace versor::bench
