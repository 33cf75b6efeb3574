// The depth pyramid the camera's occlusion culling tests against (shaders/depth_pyramid.comp.glsl,
// engine/render/depth_pyramid.h): level 0 is the frame's depth, each further level half as large
// (rounded up), each texel the farthest depth (reverse-Z: the smallest value) of the texels it
// covers one level down. A level of odd size folds its last column or row into the last texel of
// the next level, so that texel x of level L covers the pixels x * 2^L to (x + 1) * 2^L - 1 (the
// last texel up to the edge): a pixel's texel at level L is its index shifted right by L.
#ifndef VERSOR_SHARED_DEPTH_PYRAMID_H
#define VERSOR_SHARED_DEPTH_PYRAMID_H

#include "prelude.h"

#define VERSOR_PYRAMID_BINDING_SOURCE 0  // sampler2D: the level below (or the depth target)
#define VERSOR_PYRAMID_BINDING_LEVEL 1   // image2D r32f: the level written

// The binding list of descriptor set 0 (X(binding, type, stages, GLSL declaration), versor/gpu/binding_list.h and bindings.glsl).
#define VERSOR_PYRAMID_BINDINGS(X) \
  X(VERSOR_PYRAMID_BINDING_SOURCE, sampled_image, compute, , sampler2D, below) \
  X(VERSOR_PYRAMID_BINDING_LEVEL, storage_image, compute, writeonly, r32f, image2D level)
#define VERSOR_PYRAMID_GROUP 8
#define VERSOR_PYRAMID_MAX_LEVELS 16

VERSOR_SHARED_BEGIN

// The size of the level above one of `size` texels along an axis.
VERSOR_SHARED_FUNCTION uint pyramid_level_size(uint size) {
  return (size + 1u) / 2u;
}

// The texels a texel covers one level down: from 2 x to 2 x + 1, or 2 x + 2 for the last texel of a
// level above an odd one (the number of texels covered, 2 or 3).
VERSOR_SHARED_FUNCTION uint pyramid_span(uint x, uint size_below) {
  return (x == pyramid_level_size(size_below) - 1u && (size_below & 1u) == 1u && size_below > 1u)
             ? 3u
             : 2u;
}

struct GpuPyramidLevel {
  uvec4 sizes;  // x, y: the level below's size; z, w: this level's
};
VERSOR_CHECK_LAYOUT(GpuPyramidLevel, 16);

VERSOR_SHARED_END

#endif
