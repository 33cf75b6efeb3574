// versor-bench fur: fur on the default scene's torus at several strand and segment counts: the
// cost of one simulation step, as strands x segments per millisecond, and of drawing and casting
// it over a shadowed frame, measured in one run; and a step of fur that follows a skin (its
// re-bake included) on CesiumMan walking.
#pragma once

#include <vulkan/vulkan.h>

#include <filesystem>

#include "versor/renderer.h"

namespace versor::bench {

// Prints the tables; returns 0.
int run_fur(Renderer& renderer, const std::filesystem::path& assets, VkExtent2D size, int frames,
            bool short_run);

}  // namespace versor::bench
