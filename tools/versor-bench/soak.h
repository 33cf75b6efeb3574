// versor-bench soak: thousands of frames through the embedding API while models, sizes,
// pipelines and frame kinds change, with failing loads and edits in between; checks that resident
// memory and Versor's live Vulkan allocations come back to their level after the first cycle.
#pragma once

#include <filesystem>

#include "versor/renderer.h"

namespace versor::bench {

// Runs `cycles` cycles of `frames` frames per (model, size, pipeline, frame kind) and prints, per
// cycle, the frames drawn, the loads refused, resident memory and live allocations. Returns 0
// when after every cycle past the first the live allocations equal the first cycle's and resident
// memory stays within 16 MiB of it, 1 otherwise.
int run_soak(Renderer& renderer, const std::filesystem::path& assets, int cycles, int frames);

}  // namespace versor::bench
