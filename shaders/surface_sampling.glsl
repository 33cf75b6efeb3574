// Picking a baked texel by area on the GPU: the twin of pick_texel (engine/geometry/
// area_distribution.h) over the same tables, so that the same random bits choose the same texel.
// The includer declares its pass's bindings, VERSOR_SURFACE_SAMPLING_INPUT_BINDINGS among them,
// before including this file.
#ifndef VERSOR_SURFACE_SAMPLING_GLSL
#define VERSOR_SURFACE_SAMPLING_GLSL

#include "shared/random.h"
#include "shared/surface_bake.h"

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
