// KHR_draco_mesh_compression (internal to the scene module): primitives whose indices and
// attributes are one Draco stream, decoded with the Draco library before anything reads them.
// The primitive's accessors are pointed at the decoded data, so that the rest of the importer
// sees plain glTF.
#pragma once

#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <string>

namespace versor::gltf {

// A compressed primitive's indices accessor has no buffer view, which tinygltf refuses: points it
// at the primitive's Draco view until decode_draco_primitives replaces it. Returns whether the
// JSON changed. Runs on the JSON before tinygltf parses it.
bool stand_in_draco_index_views(nlohmann::json& root);

// Decodes every compressed primitive. Attributes become FLOAT accessors (JOINTS_n UNSIGNED_SHORT,
// indices UNSIGNED_INT) holding the values Draco decodes. A damaged stream, an attribute the
// stream lacks, or counts that disagree with the accessors throw versor::Error naming the file,
// mesh and primitive.
void decode_draco_primitives(tinygltf::Model& model, const std::string& file);

}  // namespace versor::gltf
