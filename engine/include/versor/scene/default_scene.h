// The built-in scene versor-view shows when given no file.
#pragma once

#include "versor/scene/scene.h"

namespace versor {

// A UV sphere whose -z half has mirrored UVs (handedness -1 there), a torus, and a ground
// plane, all with procedural tangent-space normal maps, lit by one directional light.
Scene make_default_scene();

}  // namespace versor
