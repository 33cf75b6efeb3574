// A unit direction in 32 bits: the octahedral map (the unit sphere folded onto the square
// [-1, 1]^2) with each coordinate as snorm16. What a compact .vsr stores the reference pipeline's
// NORMAL and TANGENT directions in: under 0.01 degrees off (math/octahedral_test.cpp), against
// 12 bytes of float.
#pragma once

#include <cstdint>

#include "versor/math/quaternion.h"

namespace versor {

// Encodes unit vector v: u in the low 16 bits, v in the high (two's complement snorm16). Of the
// four codes around the exact point it keeps the one whose decoded direction is nearest v; a
// direction that decode_octahedral made encodes back to itself.
// Precondition: v is finite and not zero (it need not be exactly unit length).
uint32_t encode_octahedral(const vec3& v);

// The unit direction `code` stands for.
vec3 decode_octahedral(uint32_t code);

}  // namespace versor
