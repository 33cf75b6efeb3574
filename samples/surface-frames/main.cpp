// versor-surface-frames: the surface-baking sample. Bakes one instance of a scene into UV-space
// textures of world position (with handedness) and orientation quaternion, then renders the scene
// with the tangent frame of every few texels drawn on the surface from those two textures alone.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>

#include "command_line.h"
#include "validation_status.h"
#include "versor/error.h"
#include "versor/gpu/image_file.h"
#include "versor/renderer.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/framing.h"
#include "versor/scene/scene_file.h"

namespace {

constexpr const char* kUsage =
    R"(usage: versor-surface-frames [SCENE.gltf|SCENE.glb|SCENE.vsr] [options]

Bakes one instance of the scene (default: the built-in scene's torus) into two float textures
covering its UV range: world position with the handedness, and the world-to-tangent quaternion. Then renders the scene headless with, at every few texels, the
tangent frame drawn from those textures alone: tangent red, bitangent green, normal blue.
Where UVs overlap (mirrored or repeated islands, as on the built-in sphere's two halves) the
textures hold the triangle drawn last, so frames appear on one of the overlapping parts only.

options:
  --instance N     instance to bake (default: 1, the torus, for the built-in scene; else 0)
  --bake-size N    bake textures of N x N texels (default: 256)
  --step N         a frame every N texels (default: 16)
  --length L       length of each stick in world units (default: 0.12; for a file: 4% of its size)
  --out FILE.png   where to write the image (default: surface-frames.png)
  --size WxH       image size (default: 1280x720)
  --pipeline NAME  forward (default) or deferred
  --device NAME    as for versor-view
  --validation     enable the Khronos validation layer; any message makes the exit status 3
  --headless       accepted for symmetry with versor-view (this sample always renders headless)
  --help           show this text

exit status: 0 ok, 1 bad arguments, 2 failed, 3 validation reported problems
)";

[[noreturn]] void usage_error(const std::string& message) {
  versor::cli::usage_error("versor-surface-frames", message, 1);
}

uint32_t positive(const std::string& text, const char* option) {
  char* end = nullptr;
  const long n = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || n < 1 || n > 16384)
    usage_error(std::string(option) + " wants a number from 1 to 16384, got '" + text + "'");
  return uint32_t(n);
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path file, out = "surface-frames.png";
  uint32_t instance = UINT32_MAX, bake_size = 256, step = 16, width = 1280, height = 720;
  float length = 0.0f;
  std::string device;
  bool validation = false;
  versor::render::LightingPath path = versor::render::LightingPath::forward;
  versor::cli::for_each_argument(
      argc, argv, "versor-surface-frames", kUsage, 1, [&](const std::string& arg, auto value) {
        if (arg == "--instance") {
          const std::string text = value();
          instance = text == "0" ? 0 : positive(text, "--instance");
        } else if (arg == "--bake-size") {
          bake_size = positive(value(), "--bake-size");
        } else if (arg == "--step") {
          step = positive(value(), "--step");
        } else if (arg == "--length") {
          length = std::strtof(value().c_str(), nullptr);
          if (!(length > 0.0f)) usage_error("--length wants a positive number");
        } else if (arg == "--out") {
          out = value();
        } else if (arg == "--size") {
          const std::string size = value();
          if (std::sscanf(size.c_str(), "%ux%u", &width, &height) != 2 || width == 0 ||
              height == 0 || width > 16384 || height > 16384)
            usage_error("--size wants WxH with both between 1 and 16384, got '" + size + "'");
        } else if (arg == "--pipeline") {
          path = versor::cli::choice_value<versor::render::LightingPath>(
              arg, value(),
              {{"forward", versor::render::LightingPath::forward},
               {"deferred", versor::render::LightingPath::deferred}},
              "versor-surface-frames", 1);
        } else if (arg == "--device") {
          device = value();
        } else if (arg == "--validation") {
          validation = true;
        } else if (arg == "--headless") {
          // Always headless; accepted so that scripts can call it as they call versor-view.
        } else if (!arg.empty() && arg[0] != '-' && file.empty()) {
          file = arg;
        } else {
          usage_error("unknown argument '" + arg + "'");
        }
      });
  return versor::cli::run_reporting_errors("versor-surface-frames", [&]() -> int {
    versor::Scene scene;
    if (file.empty()) {
      scene = versor::make_default_scene();
      if (length == 0.0f) length = 0.12f;
      if (instance == UINT32_MAX) instance = 1;
    } else {
      versor::ImportOptions options;
      options.decode_images = false;
      scene = versor::load_scene_file(file, options);
      versor::use_default_view(scene);
      if (length == 0.0f) {
        const versor::Bounds bounds = versor::world_bounds(scene);
        length = 0.04f * glm::length(bounds.max - bounds.min);
      }
    }
    if (instance == UINT32_MAX) instance = 0;
    versor::RendererOptions options;
    options.device = device;
    options.validation = validation;
    options.lighting = path;
    // Read after everything is destroyed, so that what destruction reports counts too.
    versor::cli::ValidationReport validation_report;
    {
      versor::Renderer renderer(options, std::move(scene));
      validation_report.watch(renderer.context());
      const auto start = std::chrono::steady_clock::now();
      renderer.add_surface_frames(instance, versor::SurfaceFramesLook{bake_size, step, length});
      const double bake_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      const versor::gpu::RgbaImage image = renderer.render_image({width, height});
      versor::gpu::write_png(out, image);
      std::printf("baked instance %u of %s into %ux%u texels in %.0f ms (with set-up)\n", instance,
                  renderer.scene().name.c_str(), bake_size, bake_size, bake_ms);
      std::printf("wrote %s: a frame every %u texels, %.3g units long\n",
                  std::filesystem::absolute(out).string().c_str(), step, double(length));
    }
    return validation_report.exit_status();
  });
}
