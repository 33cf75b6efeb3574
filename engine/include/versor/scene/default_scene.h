// The built-in scenes: the one versor-view shows when given no file, and a many-lights variant.
#pragma once

#include "versor/scene/scene.h"

namespace versor {

// A UV sphere whose -z half has mirrored UVs (handedness -1 there), a torus, and a ground
// plane, all with procedural tangent-space normal maps, lit by one directional light.
Scene make_default_scene();

// The default scene lit by `light_count` coloured point lights with a range (1 unit), spread
// on a jittered grid over the ground and every fourth one a spot light, plus a dim directional
// light: the many-lights scene of the deferred pipeline's tests and benchmark.
Scene make_light_grid_scene(uint32_t light_count);

}  // namespace versor
