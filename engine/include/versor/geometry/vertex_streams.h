// Turning the vertex attributes a file provides (positions, optional normals, tangents, UVs and
// skin influences) into a Mesh in the quaternion layout, choosing how each frame is made:
//   NORMAL + TANGENT        tangent_frame_from_normal_tangent (Algorithm 2.1, TANGENT.w = H);
//   NORMAL + UVs            tangents generated with MikkTSpace semantics (tangent_generation.h);
//   NORMAL only             tangent_frame_from_normal: any tangent, so Phong lighting still works
//                           (the case the chapter calls impossible);
//   no NORMAL               flat normals (one vertex per corner), then as above.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "versor/geometry/mesh.h"

namespace versor {

struct VertexStreams {
  std::string name;  // for messages: "file.gltf: mesh 'Helmet' primitive 2"
  std::vector<vec3> positions;
  std::vector<vec3> normals;                           // empty when absent
  std::vector<vec4> tangents;                          // empty when absent; w = handedness
  std::array<std::vector<vec2>, kUvSetCount> uv_sets;  // TEXCOORD_n by n, each empty when absent
  std::vector<vec4> colors;  // COLOR_0 as linear RGBA (vec3 files: alpha 1), empty when absent
  std::array<InfluenceSet, kInfluenceSetCount> influences;  // JOINTS_n / WEIGHTS_n by n
  std::vector<uint32_t> indices;                            // triangle list
  std::vector<MorphTarget> targets;   // morph target deltas (each stream empty or one per vertex)
  std::vector<float> target_weights;  // one per target
  int tangent_uv_set = 0;  // the UV set the normal map uses, which generated tangents follow
};

enum class TangentSource { supplied_tangents, generated_tangents, normal_only };

struct TangentFrameReport {
  TangentSource source = TangentSource::supplied_tangents;
  bool flat_normals = false;
  size_t degenerate_tangents = 0;      // supplied or generated tangents unusable: normal-only frame
  size_t handedness_splits = 0;        // vertices added because corners disagree on orientation
  float max_normal_error_degrees = 0;  // frame normal vs the NORMAL given
  float max_tangent_error_degrees = 0;  // frame tangent vs the TANGENT given (orthogonalization)
};

// Builds the mesh. Throws versor::Error naming streams.name and the problem for bad data: sizes
// that do not match the positions, indices out of range or not a multiple of 3, non-finite values,
// a NORMAL of zero length, a TANGENT.w that is not +-1.
Mesh build_mesh(const VertexStreams& streams, TangentFrameReport* report = nullptr);

const char* tangent_source_name(TangentSource source);

}  // namespace versor
