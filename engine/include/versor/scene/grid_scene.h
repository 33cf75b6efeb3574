// Scenes of many instances made from any model, to measure what drawing costs against what is
// seen: n x n copies of the model's rigid instances on the xz plane, each turned about y by its
// own angle, and camera views from inside the grid (a small part of it seen) and from outside
// (all of it seen).
#pragma once

#include <cstdint>

#include "versor/scene/scene.h"

namespace versor {

// n x n copies of every rigid instance of `model` (skinned instances and points and lines are
// left out), one Instance each, spaced 1.5 times the model's larger horizontal extent apart,
// centred on the origin; copy (i, j) turned about +y by an angle drawn from (i, j). The model's
// meshes, materials, textures and lights are kept; the camera looks from outside. Throws
// versor::Error when n is 0 or the model has no rigid instance.
Scene make_grid_scene(const Scene& model, uint32_t n);

// The camera inside the grid: at its centre, a little above the copies, looking along +x turned
// by `turn` radians about +y, so that the copies behind and beside it are out of view.
void view_grid_from_inside(Scene& grid, float turn = 0.0f);
// The camera outside: above and in front of the grid, every copy in view.
void view_grid_from_outside(Scene& grid);

}  // namespace versor
