// Picking a baked texel by area on the GPU: the twin of pick_texel (engine/geometry/
// area_distribution.h) over the same tables, so that the same random bits choose the same texel.
// The includer declares nothing; the tables are at the VERSOR_SURFACE_SAMPLING_BINDING_* bindings.
#ifndef VERSOR_SURFACE_SAMPLING_GLSL
#define VERSOR_SURFACE_SAMPLING_GLSL

#include "shared/random.h"
#include "shared/surface_bake.h"

layout(std430, set = 0, binding = VERSOR_SURFACE_SAMPLING_BINDING_TEXELS) readonly buffer SurfaceTexels { uint surface_texels[]; };
layout(std430, set = 0, binding = VERSOR_SURFACE_SAMPLING_BINDING_CUMULATIVE) readonly buffer SurfaceCumulative { uint surface_cumulative[]; };

// The index among the `count` covered texels that `bits` choose: the first whose cumulative
// share is above the bits (the last when none is).
uint pick_surface_texel(uint bits, uint count) {
  uint lo = 0u, hi = count - 1u;
  while (lo < hi) {
    uint mid = (lo + hi) / 2u;
    if (surface_cumulative[mid] > bits) hi = mid;
    else lo = mid + 1u;
  }
  return lo;
}

#endif
