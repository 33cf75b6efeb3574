// versor-bench culling: grids of a model from 100 to 100,000 instances, seen from inside (a small
// part in view) and from outside (all in view), with culling on the GPU on and off, in one run:
// GPU frame time, CPU recording time, and the inside frame against a frame that draws only the
// instances in view.
#pragma once

#include <vulkan/vulkan.h>

#include <filesystem>

#include "versor/renderer.h"

namespace versor::bench {

// Prints the table; returns 0.
int run_culling(Renderer& renderer, const std::filesystem::path& assets, VkExtent2D size,
                int frames, bool short_run);

}  // namespace versor::bench
