// Renders Versor's built-in scene headless into a PNG, using only the installed package.
#include <cstdio>
#include <memory>

#include "versor/error.h"
#include "versor/gpu/context.h"
#include "versor/gpu/image_file.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/default_scene.h"
#include "versor/version.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer OUT.png\n");
    return 1;
  }
  try {
    std::shared_ptr<versor::gpu::ValidationLog> log;  // read after everything is destroyed
    {
      versor::gpu::Context context;  // validation when VERSOR_VALIDATION asks for it
      log = context.shared_validation_log();
      const versor::Scene scene = versor::make_default_scene();
      versor::render::GpuScene gpu_scene(context, scene);
      versor::render::OffscreenRenderer renderer(context, {320, 240});
      versor::gpu::write_png(argv[1], renderer.render(gpu_scene, scene));
      std::printf("Versor %s rendered %s on %s\n", versor::version(), argv[1],
                  context.device_description().c_str());
    }
    if (log->count() > 0) {
      std::fprintf(stderr, "consumer: %zu validation message(s)\n", log->count());
      return 3;
    }
    return 0;
  } catch (const versor::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
}
