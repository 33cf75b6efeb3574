// versor-bench shadows: what shadows cost, measured in one run with the variants alternating:
// frame time with shadows against without for each light type (directional cascades, a spot
// light, a point light's cube), forward and deferred; the atlas's memory; and the cost per
// shadowed light in the many-lights scene.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/renderer.h"

namespace versor::bench {

// Prints the tables; returns 0.
int run_shadows(Renderer& renderer, VkExtent2D size, int frames);

}  // namespace versor::bench
