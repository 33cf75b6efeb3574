// The compact vertex stream's tangent frame: 32 bits of smallest-three quaternion plus the sign
// bit that keeps Algorithm 2.2's choice (layout: shared/compact_frame.h). The same arithmetic, in
// the same order, as decode_compact_frame in engine/math/compact_frame.cpp; `precise` keeps the
// compiler from fusing the multiplies and adds, so that both give the same bits.
#ifndef VERSOR_COMPACT_FRAME_GLSL
#define VERSOR_COMPACT_FRAME_GLSL

#include "shared/compact_frame.h"

// The unit quaternion (x, y, z, w) that `bits` stands for, negated when `negated`.
vec4 decode_compact_frame(uint bits, bool negated) {
  const float range = uintBitsToFloat(VERSOR_COMPACT_FRAME_RANGE_BITS);
  const float step = uintBitsToFloat(VERSOR_COMPACT_FRAME_STEP_BITS);
  const uint mask = (1u << VERSOR_COMPACT_FRAME_COMPONENT_BITS) - 1u;
  precise vec3 kept = vec3(uvec3(bits, bits >> VERSOR_COMPACT_FRAME_COMPONENT_BITS,
                                 bits >> (2 * VERSOR_COMPACT_FRAME_COMPONENT_BITS)) & mask) * step - range;
  precise float sum = kept.x * kept.x + kept.y * kept.y + kept.z * kept.z;
  float largest = sqrt(max(0.0, 1.0 - sum));
  uint index = bits >> VERSOR_COMPACT_FRAME_INDEX_SHIFT;
  vec4 q = index == 0u ? vec4(largest, kept)
         : index == 1u ? vec4(kept.x, largest, kept.yz)
         : index == 2u ? vec4(kept.xy, largest, kept.z)
                       : vec4(kept, largest);
  return negated ? -q : q;
}

#endif
