// Particles and fur through the embedding API: particles streaming off the built-in default
// scene's torus, or off a model's first skinned instance (else its first with TEXCOORD_0) while
// its first animation plays, as off CesiumMan walking; with --fur, fur grown on that surface too
// (--no-particles: the fur alone). Headless: one PNG at --time T, or --frames N of them 1/30 s
// apart into --out-dir. The simulations run in fixed steps from a fixed seed, so every run writes
// the same pictures.
//   versor-particles [MODEL.gltf|.glb] [--fur] [--no-particles]
//                    [--time T | --frames N --out-dir DIR] [--out F.png] [--validation]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>

#include "command_line.h"
#include "validation_status.h"
#include "versor/error.h"
#include "versor/renderer.h"

namespace {

constexpr VkExtent2D kSize{640, 360};
constexpr const char* kProgram = "versor-particles";
constexpr const char* kUsage =
    "usage: versor-particles [MODEL.gltf|.glb] [--fur] [--no-particles]\n"
    "                        [--time T | --frames N --out-dir DIR] [--out F.png] "
    "[--validation]\n\n"
    "Particles streaming off the default scene's torus (or off the model's first skinned\n"
    "instance, its first animation playing), through versor::Renderer::add_particles;\n"
    "--fur: fur grown on the same surface (Renderer::add_fur), following the skin;\n"
    "--no-particles: without the particles.\n"
    "--time T: one picture T seconds in (default 1.5) to --out (default particles.png);\n"
    "--frames N: N pictures 1/30 s apart into --out-dir as frame_0000.png, ...\n";

// The instance the particles come from.
uint32_t emitter_of(const versor::Scene& scene, bool built_in) {
  if (built_in) return 1;  // the default scene's torus
  for (uint32_t i = 0; i < scene.instances.size(); ++i)
    if (scene.instances[i].skin >= 0) return i;
  for (uint32_t i = 0; i < scene.instances.size(); ++i)
    if (!scene.meshes[scene.instances[i].mesh].uv_sets[0].empty()) return i;
  throw versor::Error("scene '" + scene.name + "' has no instance with TEXCOORD_0 to emit from");
}

}  // namespace

int main(int argc, char** argv) {
  std::string model, out = "particles.png", out_dir;
  float time = 1.5f;
  int frames = 0;
  bool fur = false, particles = true;
  versor::RendererOptions options;
  versor::cli::for_each_argument(
      argc, argv, kProgram, kUsage, 1, [&](const std::string& arg, auto value) {
        if (arg == "--out") {
          out = value();
        } else if (arg == "--out-dir") {
          out_dir = value();
        } else if (arg == "--time") {
          time = versor::cli::real_value(arg, value(), "seconds", 0.0f,
                                         std::numeric_limits<float>::max(), kProgram, 1);
        } else if (arg == "--frames") {
          frames = versor::cli::count_value(arg, value(), kProgram, 1, 100000, 1);
        } else if (arg == "--fur") {
          fur = true;
        } else if (arg == "--no-particles") {
          particles = false;
        } else if (arg == "--validation") {
          options.validation = true;
        } else if (arg == "--headless") {  // always headless; accepted as versor-view accepts it
        } else if (!arg.empty() && arg[0] != '-') {
          model = arg;
        } else {
          versor::cli::usage_error(kProgram, "unknown option '" + arg + "'", 1);
        }
      });
  if (frames > 0 && out_dir.empty())
    versor::cli::usage_error(kProgram, "--frames needs --out-dir", 1);
  return versor::cli::run_reporting_errors(kProgram, [&] {
    versor::Renderer renderer(options);
    if (!model.empty()) renderer.load_scene(model);
    const uint32_t emitter = emitter_of(renderer.scene(), model.empty());
    versor::ParticleSettings settings;
    settings.capacity = 32768;
    settings.rate = 8000.0f;
    settings.size = model.empty() ? 0.03f : 0.01f;
    if (particles) renderer.add_particles(emitter, settings);
    if (fur) {
      const versor::FurSettings coat = versor::fur_for_instance(renderer.scene(), emitter);
      versor::render::FurLook look;
      look.width = coat.length / 16.0f;
      renderer.add_fur(emitter, coat, look);
    }
    const bool animated = !renderer.scene().animations.empty();
    const auto picture_at = [&](float t) {
      if (animated) renderer.pose(0, t);
      renderer.advance_particles(t);
      renderer.advance_fur(t);
      return renderer.render_image(kSize);
    };
    const std::string what = std::string(particles ? "particles" : "") +
                             (particles && fur ? " and " : "") + (fur ? "fur" : "") + " on";
    if (frames > 0) {
      std::filesystem::create_directories(out_dir);
      for (int f = 0; f < frames; ++f) {
        char name[32];
        std::snprintf(name, sizeof(name), "frame_%04d.png", f);
        versor::gpu::write_png(std::filesystem::path(out_dir) / name, picture_at(float(f) / 30.0f));
      }
      std::printf("wrote %d frames to %s: %s instance %u\n", frames, out_dir.c_str(), what.c_str(),
                  emitter);
    } else {
      versor::gpu::write_png(out, picture_at(time));
      std::printf("wrote %s: %s instance %u, %.2f s in\n", out.c_str(), what.c_str(), emitter,
                  double(time));
    }
    return versor::cli::validation_exit_status(renderer.context());
  });
}
