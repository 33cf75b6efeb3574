// The vertex tangent frame in 32 bits ("smallest three" at 10:10:10), shared by the C++ encoder
// and decoder (engine/math/compact_frame.cpp) and the GLSL decoder (shaders/compact_frame.glsl),
// so that both decode a code to the same bits.
//
// Of the unit quaternion's four components the largest in magnitude is dropped and recovered as
// sqrt(1 - the others squared). Smallest-three encoders make the dropped component positive by
// negating the quaternion, which would undo the sign that Algorithm 2.2 (hemisphere
// preprocessing) chose for the vertex; here that negation is recorded in a separate sign bit
// (VERSOR_POSITION_WORD_SIGN_BIT of the compact position), so decoding gives back the quaternion
// with its sign. Layout of the 32 bits, from bit 0:
//   bits 0-9    first kept component (in x y z w order, skipping the dropped one)
//   bits 10-19  second kept component
//   bits 20-29  third kept component
//   bits 30-31  index of the dropped component (0 x, 1 y, 2 z, 3 w)
// A kept component c lies in [-1/sqrt(2), 1/sqrt(2)] and decodes from its code k as
// k * STEP - RANGE (one multiply, one subtract), with the two constants below as float bits.
// The codes run from 0 to 1022 (1023 is not used) so that code 511 is exactly 0: frames of
// axis-aligned geometry, common in real models, have zero components, which would otherwise
// all sit half a step off.
#ifndef VERSOR_SHARED_COMPACT_FRAME_H
#define VERSOR_SHARED_COMPACT_FRAME_H

#define VERSOR_COMPACT_FRAME_COMPONENT_BITS 10
#define VERSOR_COMPACT_FRAME_INDEX_SHIFT 30
#define VERSOR_COMPACT_FRAME_RANGE_BITS 0x3f3504f3u  // 0.70710677f: 1 / sqrt(2)
#define VERSOR_COMPACT_FRAME_STEP_BITS 0x3ab55fa3u   // 0.0013837706f: 2 * RANGE / 1022
#define VERSOR_COMPACT_FRAME_MAX_CODE 1022

#endif
