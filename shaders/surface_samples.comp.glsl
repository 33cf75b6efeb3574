#version 460
#extension GL_GOOGLE_include_directive : require

// Surface sampling: sample i of a seed is the texel its first random draw picks by area, with the
// position, handedness and quaternion baked there (the points emitters and fur start from).

#include "bindings.glsl"
#include "shared/surface_bake.h"

layout(local_size_x = VERSOR_SURFACE_SAMPLING_GROUP) in;

VERSOR_SURFACE_SAMPLES_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform SamplingBlock { GpuSurfaceSamplingConstants sampling; };

#include "surface_sampling.glsl"

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= sampling.counts.x) return;
  uint k = pick_surface_texel(random_bits(sampling.counts.z, i, 0u), sampling.counts.y);
  uint texel = surface_texels[k];
  ivec2 at = ivec2(texel % sampling.counts.w, texel / sampling.counts.w);
  samples[i].position = texelFetch(baked_position, at, 0);
  samples[i].orientation = texelFetch(baked_orientation, at, 0);
  samples[i].texel = uvec4(texel, k, 0u, 0u);
}
