// versor-bench: measurements that compare Versor's quaternion pipeline with its own reference
// (TBN) pipeline in the same run, reported as ratios.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "command_line.h"
#include "versor/error.h"
#include "versor/gpu/context.h"
#include "versor/render/gbuffer.h"
#include "versor/render/gpu_scene.h"
#include "versor/render/offscreen_renderer.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/framing.h"
#include "versor/scene/scene_file.h"

namespace {

constexpr const char* kUsage = R"(usage: versor-bench frames|lights [options]

frames: renders each scene at the given size through the quaternion pipeline and through the
reference (NORMAL/TANGENT + matrices) pipeline, alternating frame by frame after warm-up frames,
and prints a markdown table of the median GPU frame time of each, their ratio, and the vertex
bytes each layout reads.

lights: renders the many-lights scene (the default scene with N point and spot lights with a
range) with 1, 64 and 256 lights through the forward pipeline, the deferred pipeline and the
deferred reference (TBN G-buffer) pipeline, alternating frame by frame, and prints the median GPU
frame times as ratios against forward with 1 light, and the G-buffer bytes per pixel.

options:
  --size WxH        frame size (default 1280x720)
  --frames N        measured frames per pipeline and scene (default 15)
  --lights LIST     light counts for `lights`, comma-separated (default 1,64,256)
  --assets DIR      where the glTF models are (default $VERSOR_ASSETS, else ../shared/assets/gltf
                    beside the source tree)
  --device NAME     as for versor-view
  --help            show this text
)";

[[noreturn]] void usage_error(const std::string& message) {
  versor::cli::usage_error("versor-bench", message, 1);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Forward vs deferred vs deferred-TBN over light counts, frames alternating between the three.
int run_lights(versor::gpu::Context& context, VkExtent2D size, int frames,
               const std::vector<uint32_t>& light_counts) {
  using versor::render::FrameKind;
  using versor::render::LightingPath;
  versor::render::OffscreenRenderer renderer(context, size);
  std::printf("many-lights scene at %ux%u on %s, median GPU time of %d frames each\n\n", size.width,
              size.height, context.device_description().c_str(), frames);
  std::printf(
      "| lights | forward (ms) | deferred (ms) | deferred TBN (ms) | deferred / forward | "
      "deferred / deferred TBN | forward / forward at 1 light | deferred / forward at 1 "
      "light |\n|---|---|---|---|---|---|---|---|\n");
  double baseline = 0.0;
  for (uint32_t count : light_counts) {
    versor::Scene scene = versor::make_light_grid_scene(count);
    versor::render::GpuScene gpu_scene(context, scene);
    struct Variant {
      FrameKind kind;
      LightingPath path;
      std::vector<double> ms;
    } variants[3] = {{FrameKind::quat, LightingPath::forward, {}},
                     {FrameKind::quat, LightingPath::deferred, {}},
                     {FrameKind::tbn, LightingPath::deferred, {}}};
    for (int f = -2; f < frames; ++f) {  // two warm-up frames each
      for (Variant& v : variants) {
        versor::render::FrameTiming t;
        renderer.render(gpu_scene, scene, &t, v.kind, v.path);
        if (f >= 0) v.ms.push_back(t.gpu_ms > 0 ? t.gpu_ms : t.cpu_ms);
      }
    }
    const double fwd = median(variants[0].ms), def = median(variants[1].ms),
                 tbn = median(variants[2].ms);
    if (baseline == 0.0) baseline = fwd;
    std::printf("| %u | %.2f | %.2f | %.2f | %.3f | %.3f | %.2f | %.2f |\n", count + 1, fwd, def,
                tbn, def / fwd, def / tbn, fwd / baseline, def / baseline);
  }
  std::printf("\n(each scene also has one dim directional light, counted above)\n");
  std::printf(
      "\nG-buffer bytes per pixel, depth included: quaternion %u (depth 4, orientation 4, "
      "material 4), TBN %u (depth 4, normal 4, tangent 4, material 4)\n",
      versor::render::GBuffer::bytes_per_pixel(FrameKind::quat),
      versor::render::GBuffer::bytes_per_pixel(FrameKind::tbn));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 1 : 0;
  }
  const std::string benchmark = argv[1];
  if (benchmark != "frames" && benchmark != "lights")
    usage_error("unknown benchmark '" + benchmark + "'");
  std::vector<uint32_t> light_counts{1, 64, 256};
  uint32_t width = 1280, height = 720;
  int frames = 15;
  std::string device;
  std::filesystem::path assets =
      std::getenv("VERSOR_ASSETS") ? std::getenv("VERSOR_ASSETS") : VERSOR_DEFAULT_ASSETS;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&] { return versor::cli::option_value(argc, argv, i, "versor-bench", 1); };
    if (arg == "--size") {
      const std::string size = value();
      if (std::sscanf(size.c_str(), "%ux%u", &width, &height) != 2 || !width || !height)
        usage_error("bad --size " + size);
    } else if (arg == "--frames") {
      frames = std::atoi(value().c_str());
      if (frames < 1) usage_error("--frames wants a positive number");
    } else if (arg == "--lights") {
      light_counts.clear();
      const std::string list = value();
      for (size_t at = 0; at <= list.size();) {
        const size_t comma = std::min(list.find(',', at), list.size());
        const int n = std::atoi(list.substr(at, comma - at).c_str());
        if (n < 1 || n > VERSOR_MAX_LIGHTS)
          usage_error("--lights wants counts from 1 to " + std::to_string(VERSOR_MAX_LIGHTS));
        light_counts.push_back(uint32_t(n));
        at = comma + 1;
      }
    } else if (arg == "--assets") {
      assets = value();
    } else if (arg == "--device") {
      device = value();
    } else {
      usage_error("unknown option '" + arg + "'");
    }
  }
  try {
    versor::gpu::ContextOptions context_options;
    context_options.device = device;
    versor::gpu::Context context(context_options);
    if (benchmark == "lights") return run_lights(context, {width, height}, frames, light_counts);
    struct Entry {
      std::string name;
      versor::Scene scene;
    };
    std::vector<Entry> entries;
    entries.push_back({"default (procedural), 1 light", versor::make_default_scene()});
    {
      // The same scene lit by four lights: the forward pass then interpolates four tangent-space
      // light vectors per fragment instead of one.
      versor::Scene lit = versor::make_default_scene();
      const versor::vec3 places[4] = {{-3, 4, 3}, {3, 4, 3}, {0, 3, -3}, {0, 6, 0}};
      for (const versor::vec3& p : places) {
        versor::PunctualLight light;
        light.type = versor::LightType::point;
        light.position = p;
        light.intensity = 12.0f;
        lit.lights.push_back(light);
      }
      entries.push_back({"default (procedural), 4 lights", std::move(lit)});
    }
    for (const char* model : {"FlightHelmet/FlightHelmet.gltf",
                              "NormalTangentMirrorTest/NormalTangentMirrorTest.glb"}) {
      versor::ImportOptions options;
      options.decode_images = false;
      versor::Scene scene = versor::load_scene_file(assets / model, options);
      versor::use_default_view(scene);
      entries.push_back({std::filesystem::path(model).stem().string(), std::move(scene)});
    }
    std::printf("frame time at %ux%u on %s, median of %d frames each, pipelines alternating\n\n",
                width, height, context.device_description().c_str(), frames);
    std::printf(
        "| scene | vertices | quaternion (ms) | reference TBN (ms) | quaternion / TBN "
        "|\n|---|---|---|---|---|\n");
    // FlightHelmet and the mirror test are lit by the default rig (1 light).
    versor::render::OffscreenRenderer renderer(context, {width, height});
    for (Entry& e : entries) {
      versor::render::GpuScene gpu_scene(context, e.scene);
      size_t vertices = 0;
      for (const versor::Instance& instance : e.scene.instances)
        vertices += e.scene.meshes[instance.mesh].vertex_count();
      std::vector<double> quat, tbn;
      for (int f = -2; f < frames; ++f) {  // two warm-up frames each
        versor::render::FrameTiming tq, tt;
        renderer.render(gpu_scene, e.scene, &tq, versor::render::FrameKind::quat);
        renderer.render(gpu_scene, e.scene, &tt, versor::render::FrameKind::tbn);
        if (f >= 0) {
          quat.push_back(tq.gpu_ms > 0 ? tq.gpu_ms : tq.cpu_ms);
          tbn.push_back(tt.gpu_ms > 0 ? tt.gpu_ms : tt.cpu_ms);
        }
      }
      const double q = median(quat), t = median(tbn);
      std::printf("| %s | %zu | %.2f | %.2f | %.3f |\n", e.name.c_str(), vertices, q, t, q / t);
    }
    std::printf(
        "\nvertex bytes read per vertex by the vertex stage (both also read UVs, 2 x 8 bytes):\n"
        "| layout | position | frame | total |\n|---|---|---|---|\n"
        "| quaternion | 16 (xyz + handedness) | 16 (quaternion) | 32 |\n"
        "| reference TBN | 16 (xyz, padded) | 32 (normal vec4 + tangent vec4) | 48 |\n"
        "| reference TBN, tightly packed | 12 | 28 (normal vec3 + tangent vec4) | 40 |\n");
    return 0;
  } catch (const versor::Error& e) {
    std::fprintf(stderr, "versor-bench: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    // Not an error Versor anticipated (those are versor::Error): still a message, not an abort.
    std::fprintf(stderr, "versor-bench: unexpected error: %s\n", e.what());
    return 2;
  }
}
