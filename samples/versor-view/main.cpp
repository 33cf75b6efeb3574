// versor-view: renders a scene through the quaternion pipeline, in a window (window_viewer.h) or
// headless: one frame offscreen, written to a PNG.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "command_line.h"
#include "environment_choice.h"
#include "surface_effects.h"
#include "validation_status.h"
#include "versor/error.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/context.h"
#include "versor/gpu/image_file.h"
#include "versor/render/gpu_scene.h"
#include "versor/render/offscreen_renderer.h"
#include "versor/render/particle_pass.h"
#include "versor/scene/animation.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/framing.h"
#include "versor/scene/grid_scene.h"
#include "versor/scene/levels_of_detail.h"
#include "versor/scene/scene_file.h"
#include "viewed_file.h"
#include "window_viewer.h"

namespace {

constexpr const char* kUsage =
    R"(usage: versor-view [SCENE.gltf|SCENE.glb|SCENE.vsr|--scene NAME] [options]

Renders a scene with Versor's quaternion pipeline (no matrices: spatials for transforms, one
quaternion plus a handedness bit per vertex for the tangent frame) in a window, or headless to a
PNG. A glTF file is converted on the fly (as versor-convert does); a .vsr file is read as it is.
Without a display, or with --headless or --out, it renders headless.

In the window: left drag orbits, right or middle drag pans, the wheel zooms, T switches between
the quaternion and the reference (TBN) frames, D between the forward and the deferred pipeline,
M between the metallic-roughness and the Phong shading model, S turns shadows on and off,
Space pauses the animation, Left/Right step it, N plays the next one, R resets the view, Esc or Q
quits; the title bar shows the pipeline, the frame time and the animation.

options:
  --scene NAME     built-in scene to render instead of a file: default (the default), or
                   lightsN, the default scene with N small coloured lights (N up to 511), or
                   tube, a skinned tube that twists (T: dual quaternions vs linear blending)
  --gltf-scene N   draw the glTF file's scene N (default: the file's default scene, else its
                   first)
  --camera N       view through the file's camera N (default: its first camera, if it has one;
                   otherwise the camera frames the whole scene)
  --headless       render one frame offscreen to --out (default without a display)
  --window         open a window (fails without a display)
  --frames-in-flight N  frames the window lets the GPU work on at once (1 to 4, default 2): the
                   CPU records the next frame while the GPU draws the previous one
  --frames N       in the window: quit after N frames and print the frames per second and the
                   resident memory after frame N/6 and frame N (with the driver's shader
                   compiles when tools/compile-counter is preloaded, docs/robustness.md)
  --panel          in the window: show the panel from the start (F1 switches it)
  --script FILE    in the window: run a test script, each line SECONDS ACTION [ARGUMENT] with
                   the actions key NAME, panel on|off, open PATH, screenshot PATH (the window
                   as shown, once what was opened has loaded), quit
  --out FILE.png   where to write the image (default: versor.png)
  --size WxH       image size in pixels (default: 1280x720)
  --frame KIND     quat: the quaternion pipeline (default); tbn: the reference pipeline with
                   NORMAL/TANGENT attributes and matrices, for comparison
  --vertex-format F  compact (default): the quaternion pipeline reads 16 bytes per vertex (unorm16
                   position, 32-bit frame quaternion with its sign, unorm16 UVs); float: the
                   chapter's float layout (48 bytes), for comparison
  --culling C      on (the default): opaque instances outside the view are culled on the GPU
                   and the rest drawn indirectly (docs/culling.md); off: every one drawn
  --occlusion O    on: the camera also culls what is hidden behind what it saw the frame
                   before (two phases against a depth pyramid); off; by default on for scenes
                   of at least 256 opaque copies
  --lods           make levels of detail of the scene's rigid meshes at load (as versor-convert
                   --lods stores them); with culling, each copy is drawn at the coarsest level
                   whose error covers at most --lod-error pixels
  --lod-error P    that limit in pixels (default 1; 0: always the finest level)
  --grid N         N x N copies of the scene's rigid instances on the ground, each turned its
                   own way (docs/culling.md), to see what many instances cost
  --grid-view V    outside (default): every copy in view; inside: from the grid's centre,
                   a part of it in view
  --shadows S      on (the default, unless VERSOR_SHADOWS=off): lights cast shadows (shadow
                   maps: cascades for directional lights, a cube for point lights, one view for
                   spot lights); off
  --pipeline NAME  forward (default): lights shaded while drawing;
                   deferred: a G-buffer (one 32-bit orientation target) and tiled lighting
                   (both take up to 512 lights)
  --shading MODEL  pbr: glTF's metallic-roughness BRDF (the default for glTF files);
                   phong: the chapter's Phong model (the default for the built-in scenes)
  --environment E  the light metallic-roughness materials reflect: sky (the built-in procedural
                   sky, the default), none (the flat ambient colour), or FILE.hdr (an
                   equirectangular Radiance HDR image)
  --background B   environment (the environment behind the scene), flat (the default: a flat
                   blue-grey) or R,G,B (linear, 0 to 1)
  --animation N    the animation to show (default: 0, the first, when the file has any); in the
                   window it plays, looping (Space pauses, Left/Right step, N the next one)
  --time T         seconds into the animation for a headless frame, and where the window's
                   playback starts (default: 0)
  --no-animation   the rest pose, no animation
  --particles      particles streaming off a surface (docs/particles-and-fur.md): emitted from
                   --emitter's baked surface, uniformly by area, and simulated in fixed steps
                   from a fixed seed up to --time, so that the picture is the same every run
  --fur            fur on the same surface: strands grown uniformly by area along its baked
                   frames, simulated in fixed steps up to --time (gravity, stiffness, damping),
                   shaded by a strand model and casting shadows; it follows a skinned mesh
  --fur-strands N  how many strands the fur has (default 40000; implies --fur)
  --emitter N      the instance they grow from (default: the default scene's torus, else the
                   first instance whose mesh has TEXCOORD_0); alone it means --particles
  --no-hemisphere  skip the hemisphere preprocessing of a glTF file's meshes, to see what it is
                   for: interpolated quaternions (deferred, and forward with more than 4
                   lights) then go wrong across triangles whose frames are in opposite 4D
                   hemispheres
  --device NAME    lavapipe | gpu | an index | part of a device name
                   (default: $VERSOR_DEVICE, else the best device)
  --validation     enable the Khronos validation layer; any message makes the exit status 3
  --help           show this text

exit status: 0 ok, 1 bad arguments, 2 rendering failed, 3 validation reported problems
)";

struct Options {
  std::string scene = "default";
  versor::render::VertexFormat vertex_format = versor::render::VertexFormat::compact;
  versor::ShadowSettings shadows;  // enabled empty: VERSOR_SHADOWS decides
  std::filesystem::path file;
  int camera = -1;
  int gltf_scene = -1;
  versor::render::TangentPath tangents = versor::render::TangentPath::quat;
  versor::render::LightingPath path = versor::render::LightingPath::forward;
  std::optional<versor::ShadingModel> shading;  // empty: the scene's own
  std::string environment = "sky";              // sky, none or an .hdr file
  versor::render::ViewOptions view;
  std::filesystem::path out = "versor.png";
  uint32_t width = 1280, height = 720;
  std::string device;
  bool validation = false;
  bool headless = false;
  bool window = false;
  bool out_given = false;
  bool exercise = false;   // window test script (resize, minimise, quit)
  bool hemisphere = true;  // run the hemisphere preprocessing on a glTF file's meshes
  int animation = 0;       // the animation to pose or play; -1: none (the rest pose)
  float time = 0.0f;       // seconds into it
  bool particles = false;  // particles streaming off --emitter's surface
  bool fur = false;        // fur grown on --emitter's surface
  uint32_t fur_strands = 40000;
  int emitter = -1;   // -1: the default scene's torus, else the first instance with UVs
  uint32_t grid = 0;  // N x N copies of the scene (--grid); 0: the scene as it is
  bool grid_inside = false;
  bool lods = false;  // levels of detail made at load
  bool panel = false;
  std::filesystem::path script;
  ModelFacts facts;
  uint32_t frames_in_flight = 2;
  uint64_t frames = 0;  // in the window: quit after this many; 0: when closed
};

[[noreturn]] void usage_error(const std::string& message) {
  versor::cli::usage_error("versor-view", message, 1);
}

// The instance particles come from: `requested` when given (checked by SurfaceParticles), else
// the built-in default scene's torus, else the first instance whose mesh has TEXCOORD_0.
uint32_t emitter_instance(const versor::Scene& scene, int requested, bool built_in) {
  if (requested >= 0) return uint32_t(requested);
  if (built_in && scene.instances.size() > 1 && scene.instances[1].name == "torus") return 1;
  for (uint32_t i = 0; i < scene.instances.size(); ++i)
    if (!scene.meshes[scene.instances[i].mesh].uv_sets[0].empty()) return i;
  throw versor::Error("scene '" + scene.name +
                      "': no instance has TEXCOORD_0, so there is no surface to emit from");
}

// N for the built-in scene name "lightsN" (1 to VERSOR_MAX_LIGHTS - 1), else 0.
uint32_t light_grid_count(const std::string& name) {
  if (name.rfind("lights", 0) != 0 || name.size() == 6 || name.size() > 9) return 0;
  for (size_t i = 6; i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return 0;
  const unsigned long n = std::stoul(name.substr(6));
  return n >= 1 && n < VERSOR_MAX_LIGHTS ? uint32_t(n) : 0;
}

bool parse_size(const std::string& text, uint32_t& width, uint32_t& height) {
  unsigned w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%u%c%u%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    return false;
  if (w == 0 || h == 0 || w > 16384 || h > 16384) return false;
  width = w;
  height = h;
  return true;
}

Options parse(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&] { return versor::cli::option_value(argc, argv, i, "versor-view", 1); };
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (arg == "--scene") {
      options.scene = value();
    } else if (arg == "--frame") {
      const std::string kind = value();
      if (kind == "quat") {
        options.tangents = versor::render::TangentPath::quat;
      } else if (kind == "tbn") {
        options.tangents = versor::render::TangentPath::tbn;
      } else {
        usage_error("--frame wants quat or tbn, got '" + kind + "'");
      }
    } else if (arg == "--shading") {
      const std::string model = value();
      if (model == "pbr") {
        options.shading = versor::ShadingModel::pbr;
      } else if (model == "phong") {
        options.shading = versor::ShadingModel::phong;
      } else {
        usage_error("--shading wants pbr or phong, got '" + model + "'");
      }
    } else if (arg == "--environment") {
      options.environment = value();
      options.view.environment_light = options.environment != "none";
    } else if (arg == "--background") {
      const std::string background = value();
      float r = 0, g = 0, b = 0;
      char end = 0;
      if (background == "environment") {
        options.view.environment_background = true;
      } else if (background == "flat") {
        options.view.environment_background = false;
      } else if (std::sscanf(background.c_str(), "%f,%f,%f%c", &r, &g, &b, &end) == 3 &&
                 std::isfinite(r) && std::isfinite(g) && std::isfinite(b)) {
        options.view.background = versor::vec3(r, g, b);
      } else {
        usage_error("--background wants environment, flat or R,G,B, got '" + background + "'");
      }
    } else if (arg == "--culling") {
      const std::string culling = value();
      if (culling == "on" || culling == "off")
        options.view.culling = culling == "on";
      else
        usage_error("--culling wants on or off, got '" + culling + "'");
    } else if (arg == "--occlusion") {
      const std::string occlusion = value();
      if (occlusion == "on" || occlusion == "off") {
        options.view.occlusion = occlusion == "on";
        options.view.occlusion_min_copies = 0;  // asked for: whatever the number of copies
      } else
        usage_error("--occlusion wants on or off, got '" + occlusion + "'");
    } else if (arg == "--lods") {
      options.lods = true;
    } else if (arg == "--lod-error") {
      const std::string text = value();
      char* end = nullptr;
      const float pixels = std::strtof(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !(pixels >= 0.0f) || pixels > 1000.0f)
        usage_error("--lod-error wants pixels from 0 to 1000, got '" + text + "'");
      options.view.lod_error_pixels = pixels;
    } else if (arg == "--grid") {
      const std::string text = value();
      char* end = nullptr;
      const unsigned long n = std::strtoul(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || n < 1 || n > 1000)
        usage_error("--grid wants a count of 1 to 1000 per side, got '" + text + "'");
      options.grid = uint32_t(n);
    } else if (arg == "--grid-view") {
      const std::string view = value();
      if (view != "inside" && view != "outside")
        usage_error("--grid-view wants inside or outside, got '" + view + "'");
      options.grid_inside = view == "inside";
    } else if (arg == "--shadows") {
      const std::string shadows = value();
      if (shadows == "on" || shadows == "off")
        options.shadows.enabled = shadows == "on";
      else
        usage_error("--shadows wants on or off, got '" + shadows + "'");
    } else if (arg == "--vertex-format") {
      const std::string format = value();
      if (format == "compact")
        options.vertex_format = versor::render::VertexFormat::compact;
      else if (format == "float")
        options.vertex_format = versor::render::VertexFormat::float32;
      else
        usage_error("--vertex-format wants compact or float, got '" + format + "'");
    } else if (arg == "--pipeline") {
      const std::string pipeline = value();
      if (pipeline == "forward") {
        options.path = versor::render::LightingPath::forward;
      } else if (pipeline == "deferred") {
        options.path = versor::render::LightingPath::deferred;
      } else {
        usage_error("--pipeline wants forward or deferred, got '" + pipeline + "'");
      }
    } else if (arg == "--animation") {
      const std::string text = value();
      char* end = nullptr;
      const long n = std::strtol(text.c_str(), &end, 10);
      if (end == text.c_str() || *end != '\0' || n < 0 || n > 100000)
        usage_error("--animation wants an animation number, got '" + text + "'");
      options.animation = int(n);
    } else if (arg == "--particles") {
      options.particles = true;
    } else if (arg == "--fur") {
      options.fur = true;
    } else if (arg == "--fur-strands") {
      const std::string text = value();
      char* end = nullptr;
      const long n = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || n < 1 || n > 1000000)
        usage_error("--fur-strands wants a count of 1 to 1000000, got '" + text + "'");
      options.fur_strands = uint32_t(n);
      options.fur = true;
    } else if (arg == "--emitter") {
      const std::string text = value();
      char* end = nullptr;
      const long n = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || n < 0 || n > 100000000)
        usage_error("--emitter wants an instance number, got '" + text + "'");
      options.emitter = int(n);
      if (!options.fur) options.particles = true;
    } else if (arg == "--no-animation") {
      options.animation = -1;
    } else if (arg == "--time") {
      const std::string text = value();
      char* end = nullptr;
      const float t = std::strtof(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !std::isfinite(t))
        usage_error("--time wants seconds, got '" + text + "'");
      options.time = t;
    } else if (arg == "--no-hemisphere") {
      options.hemisphere = false;
    } else if (arg == "--gltf-scene") {
      const std::string text = value();
      char* end = nullptr;
      const long n = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || n < 0 || n > 1000000)
        usage_error("--gltf-scene wants a scene number, got '" + text + "'");
      options.gltf_scene = int(n);
    } else if (arg == "--camera") {
      const std::string text = value();
      char* end = nullptr;
      const long n = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || n < 0 || n > 1000000)
        usage_error("--camera wants a camera number, got '" + text + "'");
      options.camera = int(n);
    } else if (arg == "--headless") {
      options.headless = true;
    } else if (arg == "--window") {
      options.window = true;
    } else if (arg == "--frames-in-flight") {
      options.frames_in_flight = uint32_t(versor::cli::count_value(
          arg, value(), "versor-view", 1, versor::render::kMaxFramesInFlight, 1));
    } else if (arg == "--panel") {
      options.panel = true;
    } else if (arg == "--script") {
      options.script = value();
      options.window = true;
    } else if (arg == "--frames") {
      options.frames =
          uint64_t(versor::cli::count_value(arg, value(), "versor-view", 1, 1000000, 1));
    } else if (arg == "--exercise-window") {
      options.window = options.exercise = true;
    } else if (arg == "--out") {
      options.out = value();
      options.out_given = true;
    } else if (arg == "--size") {
      const std::string size = value();
      if (!parse_size(size, options.width, options.height)) {
        usage_error("--size wants WxH with both between 1 and 16384, got '" + size + "'");
      }
    } else if (arg == "--device") {
      options.device = value();
    } else if (arg == "--validation") {
      options.validation = true;
    } else if (!arg.empty() && arg[0] != '-' && options.file.empty()) {
      options.file = arg;
    } else {
      usage_error("unknown argument '" + arg + "'");
    }
  }
  if (options.scene != "default" && options.scene != "tube" && light_grid_count(options.scene) == 0)
    usage_error("unknown scene '" + options.scene + "' (built-in scenes: default, lightsN, tube)");
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  Options options = parse(argc, argv);
  return versor::cli::run_reporting_errors("versor-view", [&]() -> int {
    const auto start = std::chrono::steady_clock::now();
    // A script is checked whole before anything opens.
    const std::vector<ScriptStep> script =
        options.script.empty() ? std::vector<ScriptStep>{} : read_script(options.script);
    versor::Scene scene;
    int animation = -1;
    if (options.file.empty()) {
      const uint32_t lights = light_grid_count(options.scene);
      scene = lights > 0                ? versor::make_light_grid_scene(lights)
              : options.scene == "tube" ? versor::make_skinned_tube_scene(64, 32, 3)
                                        : versor::make_default_scene();
    } else {
      ViewingChoices choices;
      choices.hemisphere = options.hemisphere;
      choices.gltf_scene = options.gltf_scene;
      choices.camera = options.camera;
      choices.animation = options.animation;
      choices.time = options.time;
      ViewedFile viewed = open_for_viewing(options.file, choices);
      for (const std::string& warning : viewed.warnings)
        std::fprintf(stderr, "warning: %s\n", warning.c_str());
      scene = std::move(viewed.scene);
      animation = viewed.animation;
      options.facts = viewed.facts;
    }
    if (options.file.empty()) {
      if (options.animation >= 0 && !scene.animations.empty()) {
        if (size_t(options.animation) >= scene.animations.size())
          throw versor::Error(
              "scene '" + scene.name + "' has " + std::to_string(scene.animations.size()) +
              " animation(s); there is no animation " + std::to_string(options.animation));
        animation = options.animation;
        versor::pose_scene(scene, size_t(animation), options.time);
      }
      if (options.camera >= 0) versor::use_scene_camera(scene, size_t(options.camera));
    }
    if (options.lods) {
      const versor::LevelsOfDetailReport l = versor::add_levels_of_detail(scene);
      std::printf(
          "levels of detail: %zu meshes, %zu levels (%zu triangles at level 0, %zu in the "
          "levels)\n",
          l.meshes, l.levels, l.triangles, l.level_triangles);
    }
    if (options.grid > 0) {
      scene = versor::make_grid_scene(scene, options.grid);
      if (options.grid_inside) versor::view_grid_from_inside(scene);
    }
    if (options.shading) scene.shading = *options.shading;
    bool headless = options.headless || (options.out_given && !options.window);
    if (!headless && !window_available()) {
      if (options.window)
        throw versor::Error("no display to open a window on (DISPLAY is not set or unusable)");
      std::printf("no display: rendering headless to %s\n", options.out.string().c_str());
      headless = true;
    }
    if (!headless) {
      WindowOptions window;
      window.device = options.device;
      window.validation = options.validation;
      window.tangents = options.tangents;
      window.vertex_format = options.vertex_format;
      window.shadows = options.shadows;
      window.path = options.path;
      window.animation = animation;
      window.time = options.time;
      window.width = options.width;
      window.height = options.height;
      window.exercise = options.exercise;
      window.environment = options.environment;
      window.view = options.view;
      window.frames_in_flight = options.frames_in_flight;
      window.panel = options.panel;
      window.script = script;
      window.facts = options.facts;
      if (options.file.empty()) window.facts.source = "built-in scene '" + options.scene + "'";
      window.facts.vertex_format =
          options.vertex_format == versor::render::VertexFormat::compact ? "compact" : "float";
      count_model(scene, window.facts);
      window.file = options.file;
      window.hemisphere = options.hemisphere;
      window.frames = options.frames;
      if (options.particles || options.fur) {
        const int on = int(emitter_instance(scene, options.emitter, options.file.empty()));
        window.particles_on = options.particles ? on : -1;
        window.fur_on = options.fur ? on : -1;
        window.fur_strands = options.fur_strands;
      }
      return run_window(std::move(scene), window);
    }

    versor::gpu::ContextOptions context_options;
    context_options.device = options.device;
    context_options.validation = options.validation;
    // Read after everything is destroyed, so that what destruction reports counts too.
    versor::cli::ValidationReport validation_report;
    {
      versor::gpu::Context context(context_options);
      validation_report.watch(context);
      const auto environment = load_environment(context, options.environment);
      versor::render::GpuScene gpu_scene(
          context, scene, environment,
          versor::render::GpuSceneOptions{options.vertex_format,
                                          options.tangents == versor::render::TangentPath::tbn,
                                          options.shadows});
      versor::render::OffscreenRenderer renderer(context, {options.width, options.height});
      versor::render::FrameTiming timing;
      // Particles and fur: stepped to --time before the frame, drawn over it.
      std::unique_ptr<SurfaceEffects> effects;
      versor::render::Overlay overlay;
      if (options.particles || options.fur) {
        const int on = int(emitter_instance(scene, options.emitter, options.file.empty()));
        // The frame's pose, which a skinned or morphed surface is baked from.
        gpu_scene.update_frame(scene, {options.width, options.height}, options.view);
        effects = std::make_unique<SurfaceEffects>(
            context, gpu_scene, scene, options.particles ? on : -1, options.fur ? on : -1,
            options.fur_strands, versor::render::OffscreenRenderer::kColorFormat);
        versor::gpu::submit_and_wait(
            context, "stepping the particles and fur",
            [&](VkCommandBuffer cmd) { effects->record_until(cmd, options.time); });
        overlay = effects->overlay();
        std::printf("%s, on instance %d's surface\n", effects->summary(options.time).c_str(), on);
      }
      const versor::gpu::RgbaImage image = renderer.render(
          gpu_scene, scene, &timing, options.tangents, options.path, overlay, options.view);
      versor::gpu::write_png(options.out, image);
      const double total_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();

      std::printf("wrote %s\n", std::filesystem::absolute(options.out).string().c_str());
      std::printf(
          "scene: %s, %ux%u, %s, %s shading, %s frames\n", scene.name.c_str(), options.width,
          options.height, versor::render::to_string(options.path).c_str(),
          versor::render::to_string(scene.shading).c_str(),
          options.tangents == versor::render::TangentPath::quat ? "quaternion" : "TBN reference");
      size_t vertices = 0;
      for (const versor::Mesh& mesh : scene.meshes) vertices += mesh.vertex_count();
      std::printf(
          "vertices: %zu, %s format, %.1f vertex bytes each on the device, %.1f KiB of "
          "indices\n",
          vertices, versor::to_string(options.vertex_format),
          vertices ? double(gpu_scene.vertex_bytes()) / double(vertices) : 0.0,
          double(gpu_scene.index_bytes()) / 1024.0);
      const versor::ShadowPlan& shadows = gpu_scene.shadows().plan();
      size_t shadowed = 0;
      for (const uint32_t count : shadows.view_count) shadowed += count > 0;
      std::printf("shadows: %s, %zu light(s) shadowed, %zu view(s) in a %u x %u atlas (%.1f MiB)",
                  *gpu_scene.shadows().settings().enabled ? "on" : "off", shadowed,
                  shadows.views.size(), gpu_scene.shadows().settings().atlas_size,
                  gpu_scene.shadows().settings().atlas_size,
                  double(gpu_scene.shadows().atlas_bytes()) / (1024.0 * 1024.0));
      if (shadows.lights_over_budget > 0)
        std::printf(", %u light(s) over the budget lit unshadowed", shadows.lights_over_budget);
      std::printf("\n");
      if (gpu_scene.lights_left_out() > 0)
        std::fprintf(stderr, "warning: %zu light(s) left out: Versor takes %d\n",
                     gpu_scene.lights_left_out(), VERSOR_MAX_LIGHTS);
      if (animation >= 0)
        std::printf("animation: '%s' at %.3f s of %.3f s\n",
                    scene.animations[size_t(animation)].name.c_str(), double(options.time),
                    double(scene.animations[size_t(animation)].duration()));
      std::printf("device: %s\n", context.device_description().c_str());
      if (scene.shading == versor::ShadingModel::pbr && options.view.environment_light)
        std::printf("environment: %s, uploaded in %.0f ms, prefiltered to %ux%u in %.0f ms\n",
                    environment->name().c_str(), environment->upload_ms(),
                    environment->specular().desc().extent.width,
                    environment->specular().desc().extent.height, environment->prefilter_ms());
      std::printf("frame: %.2f ms GPU, %.2f ms submit-to-finish; total with set-up %.0f ms\n",
                  timing.gpu_ms, timing.cpu_ms, total_ms);
    }
    return validation_report.exit_status();
  });
}
