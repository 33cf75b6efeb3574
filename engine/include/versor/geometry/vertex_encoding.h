// How tangent frames are stored per vertex, and what each encoding costs in precision.
//
//   float    the chapter's layout (section 2.7.2): position.xyz + handedness in w (float4, 16 B)
//            and the quaternion as float4 (16 B). Used by every pass: the forward pass
//            interpolates nothing of it, the deferred pass interpolates the quaternion.
//   snorm16  the quaternion as 4 x snorm16 (8 B), handedness still in position.w. Decoding is
//            v / 32767, normalized. The sign of the quaternion survives, so the hemisphere
//            preprocessing stays valid and the encoding can be interpolated.
//
// Not offered for interpolated frames: the QTangent trick of Filament and CryEngine (force
// w >= 0 and store the handedness in the sign of w). It spends exactly the sign freedom that the
// hemisphere rule needs, so a QTangent mesh cannot be made safe to interpolate; those engines
// decode per vertex and interpolate vectors instead.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/gtc/type_precision.hpp>

#include "versor/geometry/mesh.h"

namespace versor {

enum class FrameEncoding { float32, snorm16 };

// Bytes per vertex of position + handedness + frame (without UVs and skin data).
size_t frame_bytes_per_vertex(FrameEncoding encoding);

glm::i16vec4 encode_snorm16(const quat& q);
quat decode_snorm16(const glm::i16vec4& v);

struct EncodingError {
  float max_normal_degrees = 0.0f;   // decoded frame's normal vs the float frame's
  float max_tangent_degrees = 0.0f;  // decoded frame's tangent vs the float frame's
};

// The error of round-tripping every frame of `frames` through `encoding`.
EncodingError measure_encoding_error(const std::vector<TangentFrame>& frames,
                                     FrameEncoding encoding);

}  // namespace versor
