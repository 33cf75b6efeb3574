#version 460
#extension GL_GOOGLE_include_directive : require

// One level of the depth pyramid (shared/depth_pyramid.h): each texel the farthest depth
// (reverse-Z: the smallest value) of the 2 x 2 texels below it, 3 along an axis where the level
// below has an odd size and this is its last texel. Level 0 is written from the depth target
// with the same rule at a span of 1.

#include "bindings.glsl"
#include "shared/depth_pyramid.h"

layout(local_size_x = VERSOR_PYRAMID_GROUP, local_size_y = VERSOR_PYRAMID_GROUP) in;

VERSOR_PYRAMID_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform LevelBlock { GpuPyramidLevel sizes; };

void main() {
  uvec2 at = gl_GlobalInvocationID.xy;
  if (at.x >= sizes.sizes.z || at.y >= sizes.sizes.w) return;
  bool copy = sizes.sizes.x == sizes.sizes.z && sizes.sizes.y == sizes.sizes.w;  // level 0
  uint span_x = copy ? 1u : pyramid_span(at.x, sizes.sizes.x);
  uint span_y = copy ? 1u : pyramid_span(at.y, sizes.sizes.y);
  uvec2 from = copy ? at : 2u * at;
  float farthest = 1.0;
  for (uint y = 0u; y < span_y; ++y)
    for (uint x = 0u; x < span_x; ++x)
      farthest = min(farthest, texelFetch(below, ivec2(from + uvec2(x, y)), 0).r);
  imageStore(level, ivec2(at), vec4(farthest));
}
