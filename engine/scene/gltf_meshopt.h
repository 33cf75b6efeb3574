// EXT_meshopt_compression and KHR_meshopt_compression (internal to the scene module): buffer
// views compressed with meshoptimizer's vertex, index and index-sequence codecs and filters,
// decoded before anything reads them, so that accessors see plain glTF data.
#pragma once

#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <string>

namespace versor::gltf {

// Fallback buffers (a buffer marked `"fallback": true`, which holds no data where every view
// in it is compressed) have no URI, which tinygltf refuses. Gives each such buffer a 4-byte
// stand-in; returns whether the JSON changed. Runs on the JSON before tinygltf parses it.
bool stand_in_fallback_buffers(nlohmann::json& root);

// Decodes every compressed buffer view into a buffer of its own and points the view at it.
// A damaged stream, a mode, filter or stride the extension does not allow, or a claimed size
// the stream cannot hold throws versor::Error naming the file and the buffer view.
void decode_meshopt_buffer_views(tinygltf::Model& model, const std::string& file);

}  // namespace versor::gltf
