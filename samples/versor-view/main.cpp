// versor-view: renders a scene through the quaternion pipeline, in a window (window_viewer.h) or
// headless: one frame offscreen, written to a PNG.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "command_line.h"
#include "surface_effects.h"
#include "validation_status.h"
#include "versor/error.h"
#include "versor/gpu/image_file.h"
#include "versor/math/tone_mapping.h"
#include "versor/renderer.h"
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
  --variant V      show the file's KHR_materials_variants variant V, by name or number (default:
                   the materials the file gives outside any variant; the panel switches them)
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
  --tangents T     quat: the quaternion tangent pipeline (default); tbn: the reference
                   pipeline with NORMAL/TANGENT attributes and matrices, for comparison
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
  --tone-mapping T  how the linear colour becomes the picture's: linear (the default: clamped,
                   bright highlights clip), neutral (Khronos PBR Neutral: base colours kept,
                   highlights rolled off to white) or aces (ACES filmic, Narkowicz's fit)
  --exposure EV    scales the linear colour by 2^EV before the tone mapping (default 0)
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
  // How the frames are drawn (the window's and the headless one's); its environment comes from
  // `environment` below (renderer_options).
  versor::RendererOptions renderer;
  std::string scene = "default";
  std::filesystem::path file;
  int camera = -1;
  int gltf_scene = -1;
  std::string variant;  // KHR_materials_variants: a name or index; empty: the file's own
  std::optional<versor::ShadingModel> shading;  // empty: the scene's own
  std::string environment = "sky";              // sky, none or an .hdr file
  std::filesystem::path out = "versor.png";
  uint32_t width = 1280, height = 720;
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

void set_background(Options& options, const std::string& option, const std::string& value) {
  float r = 0, g = 0, b = 0;
  char end = 0;
  if (value == "environment") {
    options.renderer.view.environment_background = true;
  } else if (value == "flat") {
    options.renderer.view.environment_background = false;
  } else if (std::sscanf(value.c_str(), "%f,%f,%f%c", &r, &g, &b, &end) == 3 && std::isfinite(r) &&
             std::isfinite(g) && std::isfinite(b)) {
    options.renderer.view.background = versor::vec3(r, g, b);
  } else {
    usage_error(option + " wants environment, flat or R,G,B, got '" + value + "'");
  }
}

bool on_off(const std::string& option, const std::string& value) {
  return versor::cli::choice_value<bool>(option, value, {{"on", true}, {"off", false}},
                                         "versor-view", 1);
}

// A whole or real number from `least` to `most`, or a usage error saying what it counts.
long whole(const std::string& option, const std::string& text, const char* what, long least,
           long most) {
  return versor::cli::whole_value(option, text, what, least, most, "versor-view", 1);
}
float real(const std::string& option, const std::string& text, const char* what, float least,
           float most) {
  return versor::cli::real_value(option, text, what, least, most, "versor-view", 1);
}

using Setter = std::function<void(Options&, const std::string& option, const std::string& value)>;

// The part of the options a setter writes: Options itself or its RendererOptions.
template <class Part>
Part& part(Options& o) {
  if constexpr (std::is_same_v<Part, Options>)
    return o;
  else
    return o.renderer;
}

// Setters for the usual kinds of value: the text as given, one of named choices, a whole number.
template <class Part, class T>
Setter text(T Part::*member) {
  return
      [member](Options& o, const std::string&, const std::string& v) { part<Part>(o).*member = v; };
}
template <class Part, class T>
Setter one_of(T Part::*member, std::vector<std::pair<const char*, T>> choices) {
  return [member, choices](Options& o, const std::string& n, const std::string& v) {
    part<Part>(o).*member = versor::cli::choice_value(n, v, choices, "versor-view", 1);
  };
}
template <class Part, class T>
Setter whole_number(T Part::*member, std::string what, long least, long most) {
  return [=](Options& o, const std::string& n, const std::string& v) {
    part<Part>(o).*member = T(whole(n, v, what.c_str(), least, most));
  };
}

// The options that take a value, each with what it sets.
const std::map<std::string, Setter>& valued_options() {
  using versor::ShadingModel;
  using versor::render::LightingPath;
  using versor::render::TangentPath;
  using versor::render::VertexFormat;
  constexpr long kFramesInFlight = versor::render::kMaxFramesInFlight;
  static const std::map<std::string, Setter> table = {
      {"--scene", text(&Options::scene)},
      {"--tangents", one_of(&versor::RendererOptions::tangents,
                            {{"quat", TangentPath::quat}, {"tbn", TangentPath::tbn}})},
      {"--shading",
       one_of(&Options::shading, {{"pbr", ShadingModel::pbr}, {"phong", ShadingModel::phong}})},
      {"--vertex-format",
       one_of(&versor::RendererOptions::vertex_format,
              {{"compact", VertexFormat::compact}, {"float", VertexFormat::float32}})},
      {"--pipeline",
       one_of(&versor::RendererOptions::lighting,
              {{"forward", LightingPath::forward}, {"deferred", LightingPath::deferred}})},
      {"--grid-view", one_of(&Options::grid_inside, {{"inside", true}, {"outside", false}})},
      {"--environment",
       [](Options& o, auto&, auto& v) {
         o.environment = v;
         o.renderer.view.environment_light = v != "none";
       }},
      {"--background", [](Options& o, auto& n, auto& v) { set_background(o, n, v); }},
      {"--culling", [](Options& o, auto& n, auto& v) { o.renderer.view.culling = on_off(n, v); }},
      {"--occlusion",
       [](Options& o, auto& n, auto& v) {
         o.renderer.view.occlusion = on_off(n, v);
         o.renderer.view.occlusion_min_copies = 0;  // asked for: whatever the number of copies
       }},
      {"--lod-error",
       [](Options& o, auto& n, auto& v) {
         o.renderer.view.lod_error_pixels = real(n, v, "pixels from 0 to 1000", 0.0f, 1000.0f);
       }},
      {"--shadows",
       [](Options& o, auto& n, auto& v) { o.renderer.shadows.enabled = on_off(n, v); }},
      {"--tone-mapping",
       [](Options& o, auto& n, auto& v) {
         std::vector<std::pair<const char*, versor::ToneMapping>> curves;
         for (versor::ToneMapping c : versor::kToneMappings) curves.push_back({to_string(c), c});
         o.renderer.view.tone_mapping = versor::cli::choice_value(n, v, curves, "versor-view", 1);
       }},
      {"--exposure",
       [](Options& o, auto& n, auto& v) {
         o.renderer.view.exposure_ev = real(n, v, "an exposure from -20 to 20 EV", -20.0f, 20.0f);
       }},
      {"--grid", whole_number(&Options::grid, "a count of 1 to 1000 per side", 1, 1000)},
      {"--animation", whole_number(&Options::animation, "an animation number", 0, 100000)},
      {"--gltf-scene", whole_number(&Options::gltf_scene, "a scene number", 0, 1000000)},
      {"--camera", whole_number(&Options::camera, "a camera number", 0, 1000000)},
      {"--variant", [](Options& o, auto&, auto& v) { o.variant = v; }},
      {"--frames-in-flight",
       whole_number(&versor::RendererOptions::frames_in_flight,
                    versor::cli::whole_number_from(1, kFramesInFlight), 1, kFramesInFlight)},
      {"--frames",
       whole_number(&Options::frames, versor::cli::whole_number_from(1, 1000000), 1, 1000000)},
      {"--fur-strands",
       [](Options& o, auto& n, auto& v) {
         o.fur_strands = uint32_t(whole(n, v, "a count of 1 to 1000000", 1, 1000000));
         o.fur = true;
       }},
      {"--emitter",
       [](Options& o, auto& n, auto& v) {
         o.emitter = int(whole(n, v, "an instance number", 0, 100000000));
         if (!o.fur) o.particles = true;
       }},
      {"--time",
       [](Options& o, auto& n, auto& v) {
         o.time = real(n, v, "seconds", -std::numeric_limits<float>::max(),
                       std::numeric_limits<float>::max());
       }},
      {"--script", text(&Options::script)},  // implies the window (parse)
      {"--out", text(&Options::out)},
      {"--size",
       [](Options& o, auto& n, auto& v) {
         if (!parse_size(v, o.width, o.height))
           usage_error(n + " wants WxH with both between 1 and 16384, got '" + v + "'");
       }},
      {"--device", text(&versor::RendererOptions::device)},
  };
  return table;
}

// The options that take no value.
const std::map<std::string, std::function<void(Options&)>>& flags() {
  static const std::map<std::string, std::function<void(Options&)>> table = {
      {"--lods", [](Options& o) { o.lods = true; }},
      {"--particles", [](Options& o) { o.particles = true; }},
      {"--fur", [](Options& o) { o.fur = true; }},
      {"--no-animation", [](Options& o) { o.animation = -1; }},
      {"--no-hemisphere", [](Options& o) { o.hemisphere = false; }},
      {"--headless", [](Options& o) { o.headless = true; }},
      {"--window", [](Options& o) { o.window = true; }},
      {"--panel", [](Options& o) { o.panel = true; }},
      {"--exercise-window", [](Options& o) { o.window = o.exercise = true; }},
      {"--validation", [](Options& o) { o.renderer.validation = true; }},
  };
  return table;
}

Options parse(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    }
    if (arg == "--frame")
      usage_error("unknown argument '--frame' (the tangent pipeline is --tangents quat|tbn)");
    if (const auto flag = flags().find(arg); flag != flags().end()) {
      flag->second(options);
    } else if (const auto valued = valued_options().find(arg); valued != valued_options().end()) {
      valued->second(options, arg, versor::cli::option_value(argc, argv, i, "versor-view", 1));
      options.out_given |= arg == "--out";
    } else if (!arg.empty() && arg[0] != '-' && options.file.empty()) {
      options.file = arg;
    } else {
      usage_error("unknown argument '" + arg + "'");
    }
  }
  if (!options.script.empty()) options.window = true;  // a script drives the window
  if (options.scene != "default" && options.scene != "tube" && light_grid_count(options.scene) == 0)
    usage_error("unknown scene '" + options.scene + "' (built-in scenes: default, lightsN, tube)");
  return options;
}

// The scene to view: a built-in one or the file's, posed, with levels of detail or a grid when
// asked. `animation`: the one shown, or -1.
versor::Scene scene_to_view(Options& options, int& animation) {
  versor::Scene scene;
  animation = -1;
  if (!options.file.empty()) {
    ViewingChoices choices;
    choices.hemisphere = options.hemisphere;
    choices.gltf_scene = options.gltf_scene;
    choices.camera = options.camera;
    choices.variant = options.variant;
    choices.animation = options.animation;
    choices.time = options.time;
    ViewedFile viewed = open_for_viewing(options.file, choices);
    for (const std::string& warning : viewed.warnings)
      std::fprintf(stderr, "warning: %s\n", warning.c_str());
    scene = std::move(viewed.scene);
    animation = viewed.animation;
    options.facts = viewed.facts;
  } else {
    const uint32_t lights = light_grid_count(options.scene);
    scene = lights > 0                ? versor::make_light_grid_scene(lights)
            : options.scene == "tube" ? versor::make_skinned_tube_scene(64, 32, 3)
                                      : versor::make_default_scene();
    if (options.animation >= 0 && !scene.animations.empty()) {
      if (size_t(options.animation) >= scene.animations.size())
        throw versor::Error(
            "scene '" + scene.name + "' has " + std::to_string(scene.animations.size()) +
            " animation(s); there is no animation " + std::to_string(options.animation));
      animation = options.animation;
      versor::pose_scene(scene, size_t(animation), options.time);
    }
    if (options.camera >= 0) versor::use_scene_camera(scene, size_t(options.camera));
    if (!options.variant.empty())
      versor::select_variant(scene, versor::find_variant(scene, options.variant));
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
  return scene;
}

// How the Renderer draws, for the window and the headless frame alike.
versor::RendererOptions renderer_options(const Options& options) {
  versor::RendererOptions r = options.renderer;
  if (options.environment != "sky" && options.environment != "none")
    r.environment = options.environment;
  return r;
}

WindowOptions window_options(const Options& options, const versor::Scene& scene, int animation) {
  WindowOptions window;
  window.renderer = renderer_options(options);
  window.animation = animation;
  window.time = options.time;
  window.width = options.width;
  window.height = options.height;
  window.exercise = options.exercise;
  window.environment = options.environment;
  window.panel = options.panel;
  window.facts = options.facts;
  if (options.file.empty()) window.facts.source = "built-in scene '" + options.scene + "'";
  window.facts.vertex_format =
      options.renderer.vertex_format == versor::render::VertexFormat::compact ? "compact" : "float";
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
  return window;
}

// What the headless frame drew: the scene, its vertices, shadows, lights, environment and times.
void print_headless_report(const Options& options, const versor::Renderer& renderer, int animation,
                           double total_ms) {
  const versor::Scene& scene = renderer.scene();
  const versor::render::GpuScene& gpu_scene = renderer.gpu_scene();
  std::printf("wrote %s\n", std::filesystem::absolute(options.out).string().c_str());
  std::printf("scene: %s, %ux%u, %s, %s shading, %s tangents\n", scene.name.c_str(), options.width,
              options.height, versor::render::to_string(options.renderer.lighting).c_str(),
              versor::render::to_string(scene.shading).c_str(),
              options.renderer.tangents == versor::render::TangentPath::quat ? "quaternion"
                                                                             : "TBN reference");
  size_t vertices = 0;
  for (const versor::Mesh& mesh : scene.meshes) vertices += mesh.vertex_count();
  std::printf(
      "vertices: %zu, %s format, %.1f vertex bytes each on the device, %.1f KiB of indices\n",
      vertices, versor::to_string(options.renderer.vertex_format),
      vertices ? double(gpu_scene.vertex_bytes()) / double(vertices) : 0.0,
      double(gpu_scene.index_bytes()) / 1024.0);
  const versor::render::ShadowMaps& shadow_maps = gpu_scene.shadows();
  const versor::ShadowPlan& shadows = shadow_maps.plan();
  size_t shadowed = 0;
  for (const uint32_t count : shadows.view_count) shadowed += count > 0;
  std::printf("shadows: %s, %zu light(s) shadowed, %zu view(s) in a %u x %u atlas (%.1f MiB)",
              *shadow_maps.settings().enabled ? "on" : "off", shadowed, shadows.views.size(),
              shadow_maps.settings().atlas_size, shadow_maps.settings().atlas_size,
              double(shadow_maps.atlas_bytes()) / (1024.0 * 1024.0));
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
  std::printf("device: %s\n", renderer.context().device_description().c_str());
  const versor::render::Environment& environment = renderer.environment();
  if (scene.shading == versor::ShadingModel::pbr && options.renderer.view.environment_light)
    std::printf("environment: %s, uploaded in %.0f ms, prefiltered to %ux%u in %.0f ms\n",
                environment.name().c_str(), environment.upload_ms(),
                environment.specular().desc().extent.width,
                environment.specular().desc().extent.height, environment.prefilter_ms());
  const versor::render::FrameTiming& timing = renderer.last_frame_timing();
  std::printf("frame: %.2f ms GPU, %.2f ms submit-to-finish; total with set-up %.0f ms\n",
              timing.gpu_ms, timing.cpu_ms, total_ms);
}

// One frame offscreen through the Renderer, written to --out.
int render_headless(const Options& options, versor::Scene scene, int animation,
                    std::chrono::steady_clock::time_point start) {
  // Read after everything is destroyed, so that what destruction reports counts too.
  versor::cli::ValidationReport validation_report;
  {
    const bool built_in = options.file.empty();
    const int on = options.particles || options.fur
                       ? int(emitter_instance(scene, options.emitter, built_in))
                       : -1;
    versor::Renderer renderer(renderer_options(options), std::move(scene));
    validation_report.watch(renderer.context());
    if (on >= 0) {
      // Particles and fur: stepped to --time before the frame, drawn over it.
      add_surface_effects(renderer, options.particles ? on : -1, options.fur ? on : -1,
                          options.fur_strands);
      renderer.advance_particles(options.time);
      renderer.advance_fur(options.time);
    }
    const versor::gpu::RgbaImage image = renderer.render_image({options.width, options.height});
    if (on >= 0)
      std::printf("%s, on instance %d's surface\n",
                  surface_effects_summary(renderer, options.time).c_str(), on);
    versor::gpu::write_png(options.out, image);
    const double total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    print_headless_report(options, renderer, animation, total_ms);
  }
  return validation_report.exit_status();
}

}  // namespace

int main(int argc, char** argv) {
  Options options = parse(argc, argv);
  return versor::cli::run_reporting_errors("versor-view", [&]() -> int {
    const auto start = std::chrono::steady_clock::now();
    // A script is checked whole before anything opens.
    const std::vector<ScriptStep> script =
        options.script.empty() ? std::vector<ScriptStep>{} : read_script(options.script);
    int animation = -1;
    versor::Scene scene = scene_to_view(options, animation);
    bool headless = options.headless || (options.out_given && !options.window);
    if (!headless && !window_available()) {
      if (options.window)
        throw versor::Error("no display to open a window on (DISPLAY is not set or unusable)");
      std::printf("no display: rendering headless to %s\n", options.out.string().c_str());
      headless = true;
    }
    if (headless) return render_headless(options, std::move(scene), animation, start);
    WindowOptions window = window_options(options, scene, animation);
    window.script = script;
    return run_window(std::move(scene), window);
  });
}
