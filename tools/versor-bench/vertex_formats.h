// versor-bench vertices: the compact vertex stream against the float one, in one run: frame time
// (forward and deferred, quaternion pipeline), the vertex and index bytes on the device, the
// upload time and the .vsr size, on FlightHelmet and on a scene of over a million vertices; the
// .vsr sizes against the glTF file and gltfpack's output.
#pragma once

#include <filesystem>

#include "versor/renderer.h"

namespace versor::bench {

// Prints the tables; returns 0. Throws versor::Error when a model or gltfpack is missing.
// `short_run`: one upload each and a 256 x 256 torus instead of the million-vertex one (for CI).
int run_vertex_formats(Renderer& renderer, const std::filesystem::path& assets, int frames,
                       VkExtent2D size, bool short_run = false);

}  // namespace versor::bench
