// `versor-bench table`: the chapter's Table 2.1 (homogeneous matrix against quaternion spatial)
// with Versor's measured numbers beside each row, as a markdown table.
#pragma once

#include <filesystem>

#include "versor/renderer.h"

namespace versor::bench {

// short_run: fewer frames and smaller targets (for CI); the numbers are then noisier.
int run_table(Renderer& renderer, bool short_run);

}  // namespace versor::bench
