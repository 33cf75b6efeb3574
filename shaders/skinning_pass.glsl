// What both skinning passes share (skinning_dq.comp.glsl, skinning_lbs.comp.glsl): one layout,
// shared/skinning.h's, whose bones are the VERSOR_SKIN_BONE the includer defines first, and the
// reading of a vertex's influences.
#ifndef VERSOR_SKINNING_PASS_GLSL
#define VERSOR_SKINNING_PASS_GLSL

#include "bindings.glsl"
#include "shared/skinning.h"

layout(local_size_x = VERSOR_SKIN_WORKGROUP_SIZE) in;

VERSOR_SKIN_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform Constants { GpuSkinConstants constants; };

// Influence set `set` of vertex v, from whichever form the mesh has (the host names no compact
// inputs for linear blending: it reads the float ones).
struct InfluenceSet {
  uvec4 joints;
  vec4 weights;  // a joint with weight 0 (or below) does not move the vertex
};

InfluenceSet influences(uint v, uint set) {
  InfluenceSet s;
  if ((constants.compact_inputs & VERSOR_SKIN_COMPACT_INFLUENCES) == 0u) {
    s.joints = joints[2u * v + set];
    s.weights = weights[2u * v + set];
    return s;
  }
  uint at = v * constants.influence_sets + set;
  s.weights = unpackUnorm4x8(compact_weights[at]);
  if ((constants.compact_inputs & VERSOR_SKIN_WIDE_JOINTS) != 0u) {
    uint lo = compact_joints[2u * at], hi = compact_joints[2u * at + 1u];
    s.joints = uvec4(lo & 0xffffu, lo >> 16, hi & 0xffffu, hi >> 16);
  } else {
    uint packed = compact_joints[at];
    s.joints = uvec4(packed & 0xffu, (packed >> 8) & 0xffu, (packed >> 16) & 0xffu, packed >> 24);
  }
  return s;
}

#endif
