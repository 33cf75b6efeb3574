// versor-bench particles: GPU particles on the default scene's torus at capacities up to 2^20:
// the cost of one simulation step (emission and motion) and of drawing them over a frame, as
// particles per millisecond, measured in one run; and what re-baking a skinned emitter every
// frame costs on top of its skinning.
#pragma once

#include <vulkan/vulkan.h>

#include <filesystem>

#include "versor/renderer.h"

namespace versor::bench {

// Prints the table; returns 0.
int run_particles(Renderer& renderer, const std::filesystem::path& assets, VkExtent2D size,
                  int frames, bool short_run);

}  // namespace versor::bench
