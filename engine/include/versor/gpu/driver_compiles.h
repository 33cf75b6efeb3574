// How many shaders the Vulkan driver has compiled, where that can be known.
//
// Lavapipe compiles a shader again whenever a draw changes a uniform value that the shader
// branches on (docs/robustness.md, "Shader compiles per draw"); Versor's shaders are written so
// that steady frames compile nothing. The count comes from the compile counter
// (build/lib/libversor_compile_counter.so), preloaded with LD_PRELOAD under lavapipe; the tests
// use it to check that frames after the first few compile nothing, and the viewer's --frames
// report prints it.
#pragma once

#include <cstdint>
#include <optional>

namespace versor::gpu {

// The shaders lavapipe's JIT has compiled in this process so far, or empty when the compile
// counter is not loaded (another driver, or no LD_PRELOAD).
std::optional<uint64_t> driver_shader_compiles();

}  // namespace versor::gpu
