#include "versor/gpu/driver_compiles.h"

#include <dlfcn.h>

namespace versor::gpu {

std::optional<uint64_t> driver_shader_compiles() {
  using Count = unsigned long long (*)();
  // Looked up each time: cheap, and the counter may be loaded after the first call.
  const auto count = reinterpret_cast<Count>(dlsym(RTLD_DEFAULT, "versor_driver_shader_compiles"));
  if (count == nullptr) return std::nullopt;
  return uint64_t(count());
}

}  // namespace versor::gpu
