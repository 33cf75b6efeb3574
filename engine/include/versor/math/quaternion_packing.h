// A tangent frame in 32 bits, for the deferred G-buffer's single orientation target:
// "smallest three" with the handedness in a spare bit.
//
// Of a unit quaternion's four components the largest in magnitude is dropped (it is recovered as
// sqrt(1 - the others squared)); q and -q are the same orientation, so the quaternion is first
// negated if needed to make the dropped component positive. The other three lie in
// [-1/sqrt(2), 1/sqrt(2)] and are stored in 10, 10 and 9 bits. Layout, from bit 0:
//   bits 0-9    first kept component     bits 20-28  third kept component
//   bits 10-19  second kept component    bits 29-30  index of the dropped component (x y z w)
//   bit 31      handedness (1: -1)
// The same code in GLSL is pack_frame_32 / unpack_frame_32 in shaders/gbuffer_packing.glsl.
#pragma once

#include <cstdint>

#include "versor/math/tangent_frame.h"

namespace versor {

// Precondition: frame.rotation is a unit quaternion, handedness +1 or -1.
uint32_t pack_frame_32(const TangentFrame& frame);
TangentFrame unpack_frame_32(uint32_t bits);

}  // namespace versor
