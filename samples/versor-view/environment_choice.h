// The environment versor-view's --environment names.
#pragma once

#include <memory>
#include <string>

#include "versor/render/environment.h"

// The built-in sky for "sky" (and for "none", which only turns its light off, see ViewOptions),
// otherwise the Radiance HDR file of that name. Throws versor::Error naming a file that fails.
inline std::shared_ptr<const versor::render::Environment> load_environment(
    versor::gpu::Context& context, const std::string& name) {
  if (name == "sky" || name == "none") return versor::render::Environment::sky(context);
  return std::make_shared<const versor::render::Environment>(context,
                                                             versor::load_hdr_environment(name));
}
