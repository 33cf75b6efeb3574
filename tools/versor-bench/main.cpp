// versor-bench: measurements that compare Versor's quaternion pipeline with its own reference
// (TBN) pipeline in the same run, reported as ratios. Its frames are drawn through
// versor::Renderer, as an application draws them; only the compute kernels' benchmarks
// (skinning, morphing, the transform chains) record their dispatches themselves.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "command_line.h"
#include "cpu_math.h"
#include "culling.h"
#include "fur.h"
#include "gltf_files.h"
#include "materials.h"
#include "measurements.h"
#include "particles.h"
#include "plot.h"
#include "shadows.h"
#include "soak.h"
#include "table.h"
#include "validation_status.h"
#include "versor/error.h"
#include "versor/geometry/skinning.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/context.h"
#include "versor/gpu/vk_check.h"
#include "versor/render/resources/gbuffer.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/render/passes/skinning_pass.h"
#include "versor/renderer.h"
#include "versor/scene/animation.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/framing.h"
#include "versor/scene/scene_file.h"
#include "vertex_formats.h"

namespace {

constexpr const char* kUsage =
    R"(usage: versor-bench frames|lights|skinning|table|math|soak|materials|shadows|particles|
                    fur|culling|gltf-files|vertices [options]

frames: renders each scene (the default scene, FlightHelmet, NormalTangentMirrorTest, each lit by
1, 4 and 16 lights) at the given size through the quaternion pipeline and through the
reference (NORMAL/TANGENT + matrices) pipeline, alternating frame by frame after warm-up frames,
and prints a markdown table of the median GPU frame time of each, their ratio, and the vertex
bytes each layout reads.

lights: renders the many-lights scene (the default scene with N point and spot lights with a
range) with 1, 64 and 256 lights through the forward pipeline, the deferred pipeline and the
deferred reference (TBN G-buffer) pipeline, alternating frame by frame, and prints the median GPU
frame times as ratios against forward with 1 light, and the G-buffer bytes per pixel.

math: the CPU rows of `table` alone (no Vulkan): spatial, tangent-frame and dual-quaternion
operations against the GLM matrix operations doing the same job, as chains of dependent operations
and as batches, by Google Benchmark on one thread; prints the machine's hardware threads.

gltf-files: the load time and file size of the largest shared models as they are, as gltfpack
writes them (quantized) and with -cc (meshopt-compressed), and of a Draco file against its
original (ratios against the plain form); the GPU morph pass's cost per vertex against dual-
quaternion skinning's. Needs gltfpack on the PATH.

vertices: the compact vertex stream against the float one on FlightHelmet and a scene of over a
million vertices: frame time (forward and deferred), vertex and index bytes on the device, upload
time, .vsr size, and the .vsr against the glTF file and gltfpack's output. Needs gltfpack.

materials: the metallic-roughness shading against the chapter's Phong model on WaterBottle,
FlightHelmet and MetalRoughSpheresNoTextures, forward and deferred, in one run (median GPU frame
times and their ratios); the time to upload and prefilter an environment; the G-buffer's bytes
per pixel.

shadows: frame time with shadows against without for a directional light (cascades), a spot
light and a point light (cube) on the default scene, forward and deferred, in one run; the shadow
atlas's memory; the cost per shadowed light in the many-lights scene (64 lights) as more of its
lights cast.

particles: GPU particles streaming off the default scene's torus at 65,536, 262,144 and
1,048,576 live particles: one simulation step and drawing them over a frame, as particles per
millisecond (--short: 4,096); what re-baking a skinned emitter every frame costs (the built-in
tube and CesiumMan).

fur: fur on the default scene's torus at 10,000 to 160,000 strands of 6 and 12 segments: one
simulation step as strands x segments per millisecond, and drawing it over a shadowed frame with
and without casting into the shadow maps (--short: 1,000 x 4); a frame of fur following
CesiumMan's skin (re-bake and steps) against the skinning alone.

culling: grids of Avocado (else the default scene's sphere and torus) of 100, 1,024, 10,000
and 100,489 instances, seen from inside (a part in view) and from outside (all in view), with
culling on the GPU on (frustum and occlusion), frustum only and off: GPU frame time, the copies
drawn, CPU recording time, and the inside frame against one that draws only the instances in view;
then the first frame of a 100 x 100 grid from inside against that of its copies in view alone,
shadows off and on (--short: 16 instances).

soak: renders thousands of frames through the embedding API (versor::Renderer) while cycling
models, sizes, pipelines and frame kinds, with failing loads and edits between models, and prints
resident memory and Versor's live Vulkan allocations after each cycle; exit status 1 when they do
not come back to their level after the first cycle.

options:
  --cycles N        `soak`: cycles (default 10)
  --size WxH        frame size (default 1280x720)
  --frames N        measured frames per pipeline and scene (default 15; `soak`: per model, size,
                    pipeline and frame kind, default 4)
  --lights LIST     light counts for `lights`, comma-separated (default 1,64,256)
  --svg FILE        `lights`: also plot frame time against light count as an SVG
  --short           `table`, `math`, `vertices`, `particles`, `fur`, `culling`: small targets and few repetitions (for CI)
  --assets DIR      where the glTF models are (default $VERSOR_ASSETS, else ../shared/assets/gltf
                    beside the source tree)
  --device NAME     as for versor-view
  --help            show this text
)";

// The scene lit by `count` point lights instead of its rig light: on a ring above the centre of its
// bounds, their intensities sharing one total that grows with the scene's size squared, each
// reaching across the whole scene.
versor::Scene lit_by_ring(versor::Scene scene, uint32_t count) {
  const versor::Bounds b = versor::world_bounds(scene);
  const versor::vec3 centre = 0.5f * (b.min + b.max);
  const float size = std::max(glm::length(b.max - b.min), 1e-3f);
  for (uint32_t i = 0; i < count; ++i) {
    const float angle = 6.2831853f * float(i) / float(count);
    versor::PunctualLight light;
    light.name = "ring " + std::to_string(i);
    light.type = versor::LightType::point;
    light.position = centre + 0.6f * size * versor::vec3(std::cos(angle), 0.5f, std::sin(angle));
    light.intensity = 1.5f * size * size / float(count);
    light.range = 2.0f * size;
    scene.lights.push_back(light);
  }
  return scene;
}

[[noreturn]] void usage_error(const std::string& message) {
  versor::cli::usage_error("versor-bench", message, 1);
}

// Forward vs deferred vs deferred-TBN over light counts, frames alternating between the three.
int run_lights(versor::Renderer& renderer, VkExtent2D size, int frames,
               const std::vector<uint32_t>& light_counts, const std::filesystem::path& svg) {
  using versor::render::TangentPath;
  const versor::gpu::Context& context = renderer.context();
  std::printf("many-lights scene at %ux%u on %s, median GPU time of %d frames each\n\n", size.width,
              size.height, context.device_description().c_str(), frames);
  std::printf(
      "| lights | forward (ms) | deferred (ms) | deferred TBN (ms) | deferred / forward | "
      "deferred / deferred TBN | forward / forward at 1 light | deferred / forward at 1 "
      "light |\n|---|---|---|---|---|---|---|---|\n");
  double baseline = 0.0;
  std::vector<double> xs;
  std::vector<versor::bench::PlotSeries> series{
      {"forward", "#d95f02", {}}, {"deferred", "#1b9e77", {}}, {"deferred TBN", "#7570b3", {}}};
  for (uint32_t count : light_counts) {
    const versor::bench::LightTimes t =
        versor::bench::measure_lights(renderer, size, count, frames);
    if (baseline == 0.0) baseline = t.forward;
    std::printf("| %u | %.2f | %.2f | %.2f | %.3f | %.3f | %.2f | %.2f |\n", count + 1, t.forward,
                t.deferred, t.deferred_tbn, t.deferred / t.forward, t.deferred / t.deferred_tbn,
                t.forward / baseline, t.deferred / baseline);
    xs.push_back(double(count + 1));
    series[0].values.push_back(t.forward);
    series[1].values.push_back(t.deferred);
    series[2].values.push_back(t.deferred_tbn);
  }
  if (!svg.empty()) {
    versor::bench::write_svg_plot(svg,
                                  "frame time against light count, " + std::to_string(size.width) +
                                      "x" + std::to_string(size.height) + ", " +
                                      context.device_name(),
                                  "lights", "ms per frame", xs, series);
    std::printf("\nplot: %s\n", svg.string().c_str());
  }
  std::printf("\n(each scene also has one dim directional light, counted above)\n");
  using versor::render::GBuffer;
  std::printf(
      "\nG-buffer bytes per pixel, depth included: quaternion %u (%s), TBN %u (%s)\n",
      GBuffer::bytes_per_pixel(TangentPath::quat), GBuffer::describe(TangentPath::quat).c_str(),
      GBuffer::bytes_per_pixel(TangentPath::tbn), GBuffer::describe(TangentPath::tbn).c_str());
  return 0;
}

// Dual-quaternion vs linear-blend compute skinning vs the CPU reference, in one run.
int run_skinning(versor::gpu::Context& context, int frames, const std::filesystem::path& assets) {
  using versor::render::TangentPath;
  struct Entry {
    std::string name;
    versor::Scene scene;
  };
  std::vector<Entry> entries;
  {
    versor::Scene tube = versor::make_skinned_tube_scene(1023, 64, 32);
    versor::pose_scene(tube, 0, 1.5f);
    entries.push_back({"tube, 32 bones", std::move(tube)});
  }
  {
    versor::ImportOptions options;
    options.decode_images = false;
    versor::Scene man = versor::load_scene_file(assets / "CesiumMan/CesiumMan.glb", options);
    versor::pose_scene(man, 0, 0.5f);
    entries.push_back({"CesiumMan, 19 bones", std::move(man)});
  }
  std::printf("skinning on %s, median of %d runs each, alternating\n\n",
              context.device_description().c_str(), frames);
  std::printf(
      "| mesh | vertices | GPU dual quaternion (ms) | GPU linear blend (ms) | CPU dual "
      "quaternion (ms) | CPU linear blend (ms) | GPU DQ / GPU LBS | GPU DQ vs CPU DQ "
      "(speed-up) | GPU DQ vertices/s |\n|---|---|---|---|---|---|---|---|---|\n");
  versor::bench::GpuTimer timer(context);
  for (Entry& e : entries) {
    const versor::bench::SkinTimes t =
        versor::bench::measure_skinning(context, timer, e.scene, frames);
    std::printf("| %s | %zu | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f | %.3g |\n", e.name.c_str(),
                t.vertices, t.gpu_dq, t.gpu_lbs, t.cpu_dq, t.cpu_lbs, t.gpu_dq / t.gpu_lbs,
                t.cpu_dq / t.gpu_dq, double(t.vertices) / (t.gpu_dq * 1e-3));
  }
  const size_t spatial = sizeof(versor::shader::GpuSpatial),
               dual_quat = sizeof(versor::shader::GpuDualQuat) + 4, affine = 12 * sizeof(float),
               matrix = 16 * sizeof(float);
  std::printf(
      "\nbytes per bone, and bones in 64 KiB of uniform storage:\n"
      "| representation | bytes | bones in 64 KiB | against a 3x4 matrix |\n|---|---|---|---|\n");
  const auto row = [&](const char* name, size_t bytes) {
    std::printf("| %s | %zu | %zu | %+.0f%% |\n", name, bytes, size_t(65536) / bytes,
                (double(65536 / bytes) / double(65536 / affine) - 1.0) * 100.0);
  };
  row("spatial (quaternion + position + scale, what Versor uploads)", spatial);
  row("dual quaternion + scale", dual_quat);
  row("3x4 affine matrix", affine);
  row("4x4 matrix (what the reference pipeline uploads)", matrix);
  return 0;
}

// Each scene through the quaternion and the reference forward pipelines, frames alternating.
int run_frames(versor::Renderer& renderer, const std::filesystem::path& assets, VkExtent2D size,
               int frames) {
  struct Entry {
    std::string name;
    versor::Scene scene;
  };
  std::vector<Entry> entries;
  std::vector<Entry> bases;
  bases.push_back({"default (procedural)", versor::make_default_scene()});
  for (const char* model :
       {"FlightHelmet/FlightHelmet.gltf", "NormalTangentMirrorTest/NormalTangentMirrorTest.glb"}) {
    versor::ImportOptions options;
    options.decode_images = false;
    versor::Scene scene = versor::load_scene_file(assets / model, options);
    versor::use_default_view(scene);
    bases.push_back({std::filesystem::path(model).stem().string(), std::move(scene)});
  }
  // Each scene by its one rig light, by 4 lights (the forward pass's tangent-space light slots,
  // all used) and by 16 (its many-lights variant).
  for (Entry& base : bases) {
    for (uint32_t count : {1u, 4u, 16u}) {
      entries.push_back(
          {base.name + ", " + std::to_string(count) + (count == 1 ? " light" : " lights"),
           count == 1 ? base.scene : lit_by_ring(base.scene, count)});
    }
  }
  std::printf(
      "frame time at %ux%u on %s, median of %d frames each, pipelines alternating; wall: "
      "submit to finish\n\n",
      size.width, size.height, renderer.context().device_description().c_str(), frames);
  std::printf(
      "| scene | vertices | quaternion GPU (ms) | reference TBN GPU (ms) | quaternion / TBN "
      "(median of frame pairs) "
      "| quaternion wall (ms) | TBN wall (ms) | wall / GPU |\n"
      "|---|---|---|---|---|---|---|---|\n");
  for (Entry& e : entries) {
    size_t vertices = 0;
    for (const versor::Instance& instance : e.scene.instances)
      vertices += e.scene.meshes[instance.mesh].vertex_count();
    const versor::bench::FrameTimes t =
        versor::bench::measure_frames(renderer, size, std::move(e.scene), frames);
    std::printf("| %s | %zu | %.2f | %.2f | %.3f | %.2f | %.2f | %.2f |\n", e.name.c_str(),
                vertices, t.quat, t.tbn, t.ratio, t.quat_wall, t.tbn_wall,
                (t.quat_wall + t.tbn_wall) / (t.quat + t.tbn));
  }
  std::printf(
      "\nvertex bytes read per vertex by the vertex stage (with TEXCOORD_0):\n"
      "| layout | position | frame | UV | total |\n|---|---|---|---|---|\n"
      "| quaternion, compact (the default) | 8 (unorm16 xyz + handedness and sign bits) | 4 "
      "(smallest three, 10:10:10 + index) | 4 (unorm16) | 16 |\n"
      "| quaternion, float | 16 (xyz + handedness) | 16 (quaternion) | 8 | 40 |\n"
      "| reference TBN | 16 (xyz, padded) | 32 (normal vec4 + tangent vec4) | 8 | 56 |\n"
      "| reference TBN, tightly packed | 12 | 28 (normal vec3 + tangent vec4) | 8 | 48 |\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 1 : 0;
  }
  const std::string benchmark = argv[1];
  if (benchmark != "frames" && benchmark != "lights" && benchmark != "skinning" &&
      benchmark != "table" && benchmark != "soak" && benchmark != "materials" &&
      benchmark != "shadows" && benchmark != "particles" && benchmark != "fur" &&
      benchmark != "culling" && benchmark != "gltf-files" && benchmark != "math" &&
      benchmark != "vertices")
    usage_error("unknown benchmark '" + benchmark + "'");
  std::vector<uint32_t> light_counts{1, 64, 256};
  std::filesystem::path svg;
  bool short_run = false;
  uint32_t width = 1280, height = 720;
  int frames = 15, cycles = 10;
  bool frames_given = false;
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
      frames_given = true;
      if (frames < 1) usage_error("--frames wants a positive number");
    } else if (arg == "--cycles") {
      cycles = std::atoi(value().c_str());
      if (cycles < 2) usage_error("--cycles wants 2 or more (the first sets the level)");
    } else if (arg == "--svg") {
      svg = value();
    } else if (arg == "--short") {
      short_run = true;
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
  if (benchmark == "math") return versor::bench::run_cpu_math(short_run);
  return versor::cli::run_reporting_errors("versor-bench", [&]() -> int {
    // One Renderer draws every frame of the run; each benchmark sets its scenes and options.
    versor::RendererOptions options;
    options.device = device;
    versor::Renderer renderer(options, versor::make_default_scene());
    versor::gpu::Context& context = renderer.context();
    // A benchmark's status, or the validation layer's when it reported anything.
    const auto finish = [&](int status) {
      versor::bench::print_wall_against_gpu();
      const int validation = versor::cli::validation_exit_status(context);
      return status != 0 ? status : validation;
    };
    const VkExtent2D size{width, height};
    if (benchmark == "lights") return finish(run_lights(renderer, size, frames, light_counts, svg));
    if (benchmark == "table") return finish(versor::bench::run_table(renderer, short_run));
    if (benchmark == "skinning") return finish(run_skinning(context, frames, assets));
    if (benchmark == "vertices")
      return finish(versor::bench::run_vertex_formats(renderer, assets, frames, size, short_run));
    if (benchmark == "gltf-files")
      return finish(versor::bench::run_gltf_files(context, assets, frames));
    if (benchmark == "materials")
      return finish(versor::bench::run_materials(renderer, assets, size, frames));
    if (benchmark == "particles")
      return finish(versor::bench::run_particles(renderer, assets, size, frames, short_run));
    if (benchmark == "culling")
      return finish(versor::bench::run_culling(renderer, assets, size, frames, short_run));
    if (benchmark == "fur")
      return finish(versor::bench::run_fur(renderer, assets, size, frames, short_run));
    if (benchmark == "shadows") return finish(versor::bench::run_shadows(renderer, size, frames));
    if (benchmark == "soak")
      return finish(versor::bench::run_soak(renderer, assets, cycles, frames_given ? frames : 4));
    return finish(run_frames(renderer, assets, size, frames));
  });
}
