// versor-bench materials: what glTF's metallic-roughness shading costs against the chapter's
// Phong model on real models, forward and deferred, measured in one run; what prefiltering an
// environment costs when it is loaded; and the G-buffer's bytes per pixel.
#pragma once

#include <vulkan/vulkan.h>

#include <filesystem>

#include "versor/renderer.h"

namespace versor::bench {

// Prints the tables; returns 0, or throws versor::Error when a model is missing.
int run_materials(Renderer& renderer, const std::filesystem::path& assets, VkExtent2D size,
                  int frames);

}  // namespace versor::bench
