// A vertex tangent frame's quaternion in 32 bits plus one sign bit: the compact vertex stream's
// frame (shaders/shared/compact_frame.h has the bit layout; shaders/compact_frame.glsl decodes it
// on the GPU to the same bits as decode_compact_frame).
//
// Unlike the G-buffer's pack_frame_32 (quaternion_packing.h), which drops the quaternion's sign,
// this keeps it: decode(encode(q)) is close to q itself, not to -q, so meshes that the hemisphere
// preprocessing made safe to interpolate (Algorithm 2.2) stay safe. The handedness is not part of
// it (it lives in the compact position's fourth 16 bits, with the sign bit).
#pragma once

#include <cstdint>

#include "versor/math/quaternion.h"

namespace versor {

struct CompactFrame {
  uint32_t bits = 0;     // three 10-bit components and the dropped component's index
  bool negated = false;  // the stored quaternion is the negation of the encoded one
};

// Encodes unit quaternion q. Tries the codes on either side of each kept component (8
// candidates) and keeps the one whose decoded frame has the smallest larger-of-the-two angle
// error on the normal (+z) and the tangent (+x). A quaternion that decode_compact_frame made
// gets its own code back.
// Precondition: q is unit length (within float rounding).
CompactFrame encode_compact_frame(const quat& q);

// Rounds only (no search): what a plain smallest-three encoder does, for comparison.
CompactFrame encode_compact_frame_rounded(const quat& q);

// The quaternion that `frame` stands for, with the encoded quaternion's sign.
quat decode_compact_frame(CompactFrame frame);

// The angles, in degrees, between the normals (+z) and between the tangents (+x) of the frames
// that two quaternions stand for.
struct FrameAngleError {
  double normal_degrees = 0.0;
  double tangent_degrees = 0.0;
};
FrameAngleError frame_angle_error(const quat& a, const quat& b);

}  // namespace versor
