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

// A skinned tube (skinned_tube: 2 units long) on a chain of `bones` joints, with one looping
// 4-second animation, "twist": the joints twist about the tube's axis, together 0 -> 150 -> 0
// degrees (beyond 180 degrees between two bones that share vertices, dual-quaternion blending
// flips to the other way round), while the chain bends a little. Through the quaternion pipeline
// (dual quaternions) the tube keeps its girth; through the reference pipeline (linear blending) it
// pinches where the twist is steep: the candy-wrapper effect. Lit by the default rig from the
// front.
Scene make_skinned_tube_scene(uint32_t rings, uint32_t sides, uint32_t bones);

}  // namespace versor
