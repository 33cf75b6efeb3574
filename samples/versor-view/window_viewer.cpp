#include "window_viewer.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>

#include "environment_choice.h"
#include "file_loader.h"
#include "panel_pass.h"
#include "recent_files.h"
#include "steady_report.h"
#include "surface_effects.h"
#include "validation_status.h"
#include "versor/error.h"
#include "versor/gpu/context.h"
#include "versor/gpu/image.h"
#include "versor/gpu/swapchain.h"
#include "versor/gpu/timestamps.h"
#include "versor/gpu/vk_check.h"
#include "versor/render/gpu_scene.h"
#include "versor/render/scene_passes.h"
#include "versor/scene/animation.h"
#include "versor/scene/framing.h"
#include "viewed_file.h"
#include "viewer_panel.h"
#include "viewer_script.h"
#include "window_screenshot.h"

namespace {

using versor::vec3;

// Orbit camera around a target: yaw about +y, pitch above the horizon, a distance.
struct Orbit {
  vec3 target{0.0f};
  float distance = 5.0f, yaw = 0.0f, pitch = 0.3f;

  // Around the point ahead of the scene's camera as far away as the scene's centre, so that the
  // first frame shows what the camera shows (the headless picture).
  static Orbit from(const versor::Scene& scene) {
    Orbit o;
    const versor::Bounds b = versor::world_bounds(scene);
    const versor::Spatial& camera = scene.camera.camera_to_world;
    const vec3 forward = camera.apply_direction(vec3(0.0f, 0.0f, -1.0f));
    const float ahead = glm::dot(0.5f * (b.min + b.max) - camera.position, forward);
    o.target = camera.position + forward * std::max(ahead, 1e-3f);
    const vec3 offset = camera.position - o.target;
    o.distance = std::max(glm::length(offset), 1e-3f);
    o.yaw = std::atan2(offset.x, offset.z);
    o.pitch = std::asin(glm::clamp(offset.y / o.distance, -1.0f, 1.0f));
    return o;
  }
  vec3 eye() const {
    return target + distance * vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                    std::cos(pitch) * std::cos(yaw));
  }
};

struct Input {
  Orbit orbit, home;
  bool dragging_orbit = false, dragging_pan = false;
  double last_x = 0, last_y = 0;
  bool resized = false;
  bool toggle_frame = false;
  bool toggle_path = false;
  bool toggle_shading = false;
  bool toggle_shadows = false;
  bool paused = false;
  int step = 0;  // frames to step the paused animation by (+ / -)
  bool next_animation = false;
  bool toggle_panel = false;
  bool screenshot = false;                     // F12: the frame without the panel
  std::vector<std::filesystem::path> dropped;  // files dropped on the window, to open
};

// True while the panel is shown and wants the mouse or the keyboard for itself.
bool panel_wants_mouse() {
  return ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse;
}
bool panel_wants_keyboard() {
  return ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard;
}

void on_mouse_button(GLFWwindow* window, int button, int action, int) {
  auto* in = static_cast<Input*>(glfwGetWindowUserPointer(window));
  const bool down = action == GLFW_PRESS;
  if (down && panel_wants_mouse()) return;  // a click on the panel
  if (button == GLFW_MOUSE_BUTTON_LEFT) in->dragging_orbit = down;
  if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE)
    in->dragging_pan = down;
  glfwGetCursorPos(window, &in->last_x, &in->last_y);
}

void on_cursor(GLFWwindow* window, double x, double y) {
  auto* in = static_cast<Input*>(glfwGetWindowUserPointer(window));
  const float dx = float(x - in->last_x), dy = float(y - in->last_y);
  in->last_x = x, in->last_y = y;
  Orbit& o = in->orbit;
  if (in->dragging_orbit) {
    o.yaw -= dx * 0.01f;
    o.pitch = glm::clamp(o.pitch + dy * 0.01f, -1.5f, 1.5f);
  } else if (in->dragging_pan) {
    const vec3 forward = glm::normalize(o.target - o.eye());
    const vec3 right = glm::normalize(glm::cross(forward, vec3(0, 1, 0)));
    const vec3 up = glm::cross(right, forward);
    o.target += (-dx * right + dy * up) * (o.distance * 0.0015f);
  }
}

void on_scroll(GLFWwindow* window, double, double y) {
  if (panel_wants_mouse()) return;
  auto* in = static_cast<Input*>(glfwGetWindowUserPointer(window));
  // Clamped: an eye on the target has no view direction.
  in->orbit.distance = glm::clamp(in->orbit.distance * std::pow(0.9f, float(y)), 1e-3f, 1e6f);
}

void on_key(GLFWwindow* window, int key, int, int action, int) {
  const bool stepping = key == GLFW_KEY_LEFT || key == GLFW_KEY_RIGHT;
  if (action != GLFW_PRESS && !(action == GLFW_REPEAT && stepping)) return;
  auto* in = static_cast<Input*>(glfwGetWindowUserPointer(window));
  if (key == GLFW_KEY_F1) in->toggle_panel = true;
  if (key == GLFW_KEY_F12) in->screenshot = true;
  if (panel_wants_keyboard()) return;  // typing into the panel
  if (key == GLFW_KEY_ESCAPE || key == GLFW_KEY_Q) glfwSetWindowShouldClose(window, GLFW_TRUE);
  if (key == GLFW_KEY_T) in->toggle_frame = true;
  if (key == GLFW_KEY_M) in->toggle_shading = true;
  if (key == GLFW_KEY_S) in->toggle_shadows = true;
  if (key == GLFW_KEY_R) in->orbit = in->home;
  if (key == GLFW_KEY_D) in->toggle_path = true;
  if (key == GLFW_KEY_SPACE) in->paused = !in->paused;
  if (key == GLFW_KEY_RIGHT) ++in->step;
  if (key == GLFW_KEY_LEFT) --in->step;
  if (key == GLFW_KEY_N) in->next_animation = true;
}

void on_drop(GLFWwindow* window, int count, const char** paths) {
  auto* in = static_cast<Input*>(glfwGetWindowUserPointer(window));
  for (int i = 0; i < count; ++i) in->dropped.emplace_back(paths[i]);
}

void on_framebuffer_size(GLFWwindow* window, int, int) {
  static_cast<Input*>(glfwGetWindowUserPointer(window))->resized = true;
}

// Dear ImGui for the panel, with its GLFW backend for input (it calls the viewer's callbacks,
// installed before it, too); drawn by PanelPass.
struct ImGuiSession {
  explicit ImGuiSession(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working directory
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForVulkan(window, true);
  }
  ~ImGuiSession() {
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
};

struct GlfwSession {
  GlfwSession() {
    if (!glfwInit()) throw versor::Error("cannot initialize GLFW (no display?)");
  }
  ~GlfwSession() { glfwTerminate(); }
};

VkExtent2D framebuffer_size(GLFWwindow* window) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  return VkExtent2D{uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
}

versor::gpu::Image make_depth(versor::gpu::Context& context, VkExtent2D extent) {
  return versor::gpu::Image(
      context,
      versor::gpu::ImageDesc{extent, versor::render::ScenePasses::kDepthFormat,
                             versor::render::GBuffer::kDepthUsage, VK_IMAGE_ASPECT_DEPTH_BIT,
                             VK_SAMPLE_COUNT_1_BIT, "window depth"});
}

}  // namespace

bool window_available() {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) return false;
  glfwSetErrorCallback([](int code, const char* description) {
    std::fprintf(stderr, "GLFW error %d: %s\n", code, description ? description : "");
  });
  // Left initialized when it works: run_window's glfwInit() is then a no-op, and a terminate
  // followed by a second initialization (which failed now and then under load) is avoided.
  if (!glfwInit()) return false;
  if (glfwVulkanSupported() == GLFW_TRUE) return true;
  glfwTerminate();
  return false;
}

int run_window(versor::Scene scene, const WindowOptions& options) {
  GlfwSession glfw;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* window =
      glfwCreateWindow(int(options.width), int(options.height), "Versor", nullptr, nullptr);
  if (!window) throw versor::Error("cannot open a window");
  struct WindowCloser {
    GLFWwindow* w;
    ~WindowCloser() { glfwDestroyWindow(w); }
  } closer{window};

  uint32_t extension_count = 0;
  const char** extensions = glfwGetRequiredInstanceExtensions(&extension_count);
  versor::gpu::ContextOptions context_options;
  context_options.device = options.device;
  context_options.validation = options.validation;
  for (uint32_t i = 0; i < extension_count; ++i)
    context_options.instance_extensions.push_back(extensions[i]);
  context_options.device_extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  // Read after everything is destroyed, so that what destruction reports counts too.
  versor::cli::ValidationReport validation_report;
  {
    versor::gpu::Context context(context_options);
    validation_report.watch(context);

    VkSurfaceKHR surface = VK_NULL_HANDLE;
    VK_CHECK(glfwCreateWindowSurface(context.instance(), window, nullptr, &surface),
             "creating the window surface");
    auto swapchain =
        std::make_unique<versor::gpu::Swapchain>(context, surface, framebuffer_size(window));
    std::shared_ptr<const versor::render::Environment> environment =
        load_environment(context, options.environment);
    std::string environment_name = options.environment;  // sky, none or an .hdr file
    const versor::render::GpuSceneOptions gpu_options{options.vertex_format, false, options.shadows,
                                                      options.frames_in_flight};
    // A unique_ptr: a file opened in the window replaces it.
    auto gpu_scene =
        std::make_unique<versor::render::GpuScene>(context, scene, environment, gpu_options);
    versor::render::ScenePasses passes(context, swapchain->format());
    // Particles and fur (--particles, --fur): stepped to the viewer's own clock each frame,
    // drawn over it.
    std::unique_ptr<SurfaceEffects> effects;
    double particle_time = 0.0;
    if (options.particles_on >= 0 || options.fur_on >= 0) {
      // The first pose, which a skinned or morphed surface is baked from.
      gpu_scene->update_frame(scene, swapchain->extent(), options.view);
      effects = std::make_unique<SurfaceEffects>(context, *gpu_scene, scene, options.particles_on,
                                                 options.fur_on, options.fur_strands,
                                                 swapchain->format());
    }
    versor::gpu::Image depth = make_depth(context, swapchain->extent());
    auto gbuffer = std::make_unique<versor::render::GBuffer>(context, swapchain->extent());
    auto pyramid = std::make_unique<versor::render::DepthPyramid>(context, swapchain->extent());

    VkDevice device = context.device();
    // The per-frame objects, destroyed (after waiting for the GPU) before the scene, passes and
    // targets they refer to, on every way out of this function including exceptions. Each frame
    // in flight has its command buffer, acquire semaphore and fence.
    struct FrameObjects {
      VkDevice device;
      VkCommandPool pool = VK_NULL_HANDLE;
      std::vector<VkCommandBuffer> commands;
      std::vector<VkSemaphore> acquired;
      std::vector<VkFence> done;
      std::vector<VkSemaphore> rendered;  // one per swapchain image: present may still wait on one
      ~FrameObjects() {
        vkDeviceWaitIdle(device);
        for (VkFence f : done) vkDestroyFence(device, f, nullptr);
        for (VkSemaphore s : rendered) vkDestroySemaphore(device, s, nullptr);
        for (VkSemaphore s : acquired) vkDestroySemaphore(device, s, nullptr);
        if (pool) vkDestroyCommandPool(device, pool, nullptr);
      }
    } objects{device};
    const uint32_t in_flight = gpu_scene->frames_in_flight();
    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool_info.queueFamilyIndex = context.queue_family();
    VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &objects.pool),
             "creating the window's command pool");
    objects.commands.resize(in_flight);
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = objects.pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = in_flight;
    VK_CHECK(vkAllocateCommandBuffers(device, &alloc, objects.commands.data()),
             "allocating the window's command buffers");
    VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fence_info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    for (uint32_t f = 0; f < in_flight; ++f) {
      VK_CHECK(vkCreateSemaphore(device, &semaphore_info, nullptr,
                                 &objects.acquired.emplace_back(VK_NULL_HANDLE)),
               "creating a semaphore");
      VK_CHECK(
          vkCreateFence(device, &fence_info, nullptr, &objects.done.emplace_back(VK_NULL_HANDLE)),
          "creating a fence");
    }
    const auto make_rendered_semaphores = [&]() {
      for (VkSemaphore s : objects.rendered) vkDestroySemaphore(device, s, nullptr);
      objects.rendered.assign(swapchain->image_count(), VK_NULL_HANDLE);
      for (VkSemaphore& s : objects.rendered) {
        VK_CHECK(vkCreateSemaphore(device, &semaphore_info, nullptr, &s), "creating a semaphore");
      }
    };
    make_rendered_semaphores();
    std::vector<VkSemaphore>& rendered = objects.rendered;
    const auto wait_for_all_frames = [&] {
      VK_CHECK(vkWaitForFences(device, in_flight, objects.done.data(), VK_TRUE, UINT64_MAX),
               "waiting for the frames in flight");
    };

    Input input;
    input.orbit = input.home = Orbit::from(scene);
    // An orthographic camera zooms by its height: it keeps the ratio of height to orbit distance.
    versor::Camera start_camera = scene.camera;
    float start_distance = input.home.distance;
    glfwSetWindowUserPointer(window, &input);
    glfwSetMouseButtonCallback(window, on_mouse_button);
    glfwSetCursorPosCallback(window, on_cursor);
    glfwSetScrollCallback(window, on_scroll);
    glfwSetKeyCallback(window, on_key);
    glfwSetFramebufferSizeCallback(window, on_framebuffer_size);
    glfwSetDropCallback(window, on_drop);
    const ImGuiSession imgui(window);
    ModelFacts facts = options.facts;
    facts.device = context.device_description();
    if (facts.vertices > 0)
      facts.bytes_per_vertex = double(gpu_scene->vertex_bytes()) / double(facts.vertices);
    PanelPass panel_pass(context, swapchain->format(), in_flight);
    versor::gpu::Timestamps timestamps(context, in_flight);
    std::deque<float> frame_history;  // the last frames' times, for the panel's graph
    std::vector<float> plotted;
    double record_ms = 0.0;
    bool panel_shown = options.panel;
    uint32_t panel_frames = 0;  // frames drawn with the panel since it was last shown
    const std::vector<ScriptStep>& script = options.script;
    size_t script_next = 0;
    const auto script_start = std::chrono::steady_clock::now();
    uint32_t screenshot_count = 0;

    versor::render::TangentPath kind = options.tangents;
    versor::render::ViewOptions view = options.view;  // S switches its shadows
    versor::render::LightingPath path = options.path;
    if (path == versor::render::LightingPath::deferred && !swapchain->transfer_dst())
      throw versor::Error(
          "the window surface takes no transfer writes, which the deferred pipeline needs");
    const auto recreate = [&]() {
      // Minimised (no size, for GLFW or for the surface): wait for events until there is one.
      for (;;) {
        const VkExtent2D size = framebuffer_size(window);
        if (size.width != 0 && size.height != 0 && swapchain->recreate(size)) break;
        glfwWaitEvents();
        if (glfwWindowShouldClose(window)) return;
      }
      depth = make_depth(context, swapchain->extent());
      gbuffer.reset();  // the old one's memory first
      gbuffer = std::make_unique<versor::render::GBuffer>(context, swapchain->extent());
      pyramid.reset();
      pyramid = std::make_unique<versor::render::DepthPyramid>(context, swapchain->extent());
      // New semaphores with the new swapchain: an old present may still be waiting on the old ones.
      make_rendered_semaphores();
      std::printf("swapchain %ux%u\n", swapchain->extent().width, swapchain->extent().height);
    };

    // Animation playback: real time, looping; paused, Left/Right step by 1/30 s.
    int animation = options.animation;
    double animation_time = options.time;
    auto last_frame = std::chrono::steady_clock::now();

    uint64_t frame_count = 0;
    versor::view::SteadyReport steady_report(options.frames);
    auto first_frame = std::chrono::steady_clock::now();  // after the first frame's submission
    double frame_ms = 0.0;
    auto title_time = std::chrono::steady_clock::now();
    // Files opened in the window (dropped, picked from the recent list, by a script, or the file
    // shown changed on disk): read on a worker thread while the scene keeps drawing, then swapped
    // in; a file that fails leaves the scene as it was and its error in the panel.
    FileLoader loader;
    bool reloading = false;
    std::filesystem::path shown_file = options.file;
    std::filesystem::file_time_type shown_time{};
    std::error_code time_error;
    if (!shown_file.empty()) shown_time = std::filesystem::last_write_time(shown_file, time_error);
    auto last_check = std::chrono::steady_clock::now();
    std::string open_error;
    std::vector<std::string> recent = read_recent_files();
    if (!shown_file.empty()) remember_recent_file(recent, shown_file);
    const auto fail_to_open = [&](const std::string& message) {
      open_error = message;
      std::printf("could not open: %s (the previous scene stays)\n", message.c_str());
    };
    const auto open_file = [&](const std::filesystem::path& file, bool reload) {
      if (file.extension() == ".hdr" || file.extension() == ".HDR") {
        // A new environment lights the scene that is shown.
        try {
          auto lit = load_environment(context, file.string());
          wait_for_all_frames();
          auto fresh = std::make_unique<versor::render::GpuScene>(context, scene, lit, gpu_options);
          effects.reset();
          gpu_scene = std::move(fresh);
          environment = std::move(lit);
          environment_name = file.string();
          open_error.clear();
          remember_recent_file(recent, file);
          std::printf("environment: %s\n", file.string().c_str());
        } catch (const versor::Error& e) {
          fail_to_open(e.what());
        }
        return;
      }
      if (loader.busy()) {
        fail_to_open(file.string() + ": another file is still loading");
        return;
      }
      ViewingChoices choices;
      choices.hemisphere = options.hemisphere;
      loader.start(file, choices);
      reloading = reload;
      std::printf("loading %s\n", file.string().c_str());
    };
    const auto take_loaded = [&] {
      const std::filesystem::path file = loader.file();
      ViewedFile viewed;
      try {
        viewed = loader.take();
        wait_for_all_frames();  // the old scene's frames may still read it
        auto fresh = std::make_unique<versor::render::GpuScene>(context, viewed.scene, environment,
                                                                gpu_options);
        if (effects) std::printf("particles and fur stay with the scene they were made for\n");
        effects.reset();
        gpu_scene = std::move(fresh);
      } catch (const versor::Error& e) {
        fail_to_open(e.what());
        return;
      }
      scene = std::move(viewed.scene);
      animation = viewed.animation;
      animation_time = 0.0;
      facts = viewed.facts;
      facts.device = context.device_description();
      facts.vertex_format = options.facts.vertex_format;
      count_model(scene, facts);
      if (facts.vertices > 0)
        facts.bytes_per_vertex = double(gpu_scene->vertex_bytes()) / double(facts.vertices);
      input.home = Orbit::from(scene);
      if (!reloading) input.orbit = input.home;  // a reload keeps the view
      start_camera = scene.camera;
      start_distance = input.home.distance;
      shown_file = file;
      shown_time = std::filesystem::last_write_time(file, time_error);
      open_error.clear();
      remember_recent_file(recent, file);
      std::printf("opened %s\n", file.string().c_str());
    };

    while (!glfwWindowShouldClose(window)) {
      glfwPollEvents();
      // The script's steps that are due; a screenshot waits for the frame it shows.
      std::string script_screenshot;
      const double since_start =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - script_start).count();
      while (script_next < script.size() && script[script_next].seconds <= since_start &&
             script_screenshot.empty()) {
        // ImGui lays a new window out in its first frame and shows it from the second.
        if (script[script_next].action == "screenshot" && panel_shown && panel_frames < 2) break;
        if (script[script_next].action == "screenshot" && loader.busy()) break;  // what it opens
        const ScriptStep& step = script[script_next++];
        std::printf("script line %d: %s %s\n", step.line, step.action.c_str(),
                    step.argument.c_str());
        if (step.action == "key") {
          on_key(window, step.key, 0, GLFW_PRESS, 0);
          break;  // a frame sees the key (F12's screenshot, say) before the next step runs
        }
        if (step.action == "panel") {
          panel_shown = step.argument == "on";
          panel_frames = 0;
        }
        if (step.action == "screenshot") script_screenshot = step.argument;
        if (step.action == "quit") glfwSetWindowShouldClose(window, GLFW_TRUE);
        if (step.action == "open") {
          input.dropped.emplace_back(step.argument);  // as if dropped
          break;                                      // the load starts before the next step runs
        }
      }
      if (glfwWindowShouldClose(window)) break;
      if (input.toggle_panel) {
        input.toggle_panel = false;
        panel_shown = !panel_shown;
        panel_frames = 0;
      }
      for (const std::filesystem::path& file : input.dropped) open_file(file, false);
      input.dropped.clear();
      if (loader.finished()) take_loaded();
      // The file shown changed on disk: read it again, keeping the view.
      if (!shown_file.empty() && !loader.busy() &&
          std::chrono::steady_clock::now() - last_check > std::chrono::milliseconds(500)) {
        last_check = std::chrono::steady_clock::now();
        const auto now = std::filesystem::last_write_time(shown_file, time_error);
        if (!time_error && now != shown_time) {
          shown_time = now;
          open_file(shown_file, true);
        }
      }
      if (options.exercise) {
        // The test script: deferred from frame 5, resize after 10, minimise and restore after 20,
        // forward again after 25, quit after 30.
        if (frame_count == 5 || frame_count == 25) input.toggle_path = true;
        if (frame_count == 10) glfwSetWindowSize(window, 400, 300);
        if (frame_count == 20) {
          glfwIconifyWindow(window);
          glfwPollEvents();
          glfwRestoreWindow(window);
        }
        if (frame_count == 30) glfwSetWindowShouldClose(window, GLFW_TRUE);
      }
      if (input.toggle_frame) {
        kind = kind == versor::render::TangentPath::quat ? versor::render::TangentPath::tbn
                                                         : versor::render::TangentPath::quat;
        input.toggle_frame = false;
      }
      if (input.toggle_path) {
        input.toggle_path = false;
        if (path == versor::render::LightingPath::forward && !swapchain->transfer_dst()) {
          std::fprintf(stderr,
                       "versor-view: this window surface takes no transfer writes, which the "
                       "deferred pipeline needs\n");
        } else {
          path = path == versor::render::LightingPath::forward
                     ? versor::render::LightingPath::deferred
                     : versor::render::LightingPath::forward;
          std::printf("pipeline: %s\n", versor::render::to_string(path).c_str());
        }
      }
      if (input.toggle_shading) {
        input.toggle_shading = false;
        scene.shading = scene.shading == versor::ShadingModel::pbr ? versor::ShadingModel::phong
                                                                   : versor::ShadingModel::pbr;
        std::printf("shading: %s\n", versor::render::to_string(scene.shading).c_str());
      }
      if (input.toggle_shadows) {
        input.toggle_shadows = false;
        view.shadows = !view.shadows;
        std::printf("shadows: %s\n", view.shadows ? "on" : "off");
      }
      if (input.resized) {
        input.resized = false;
        wait_for_all_frames();
        recreate();
        if (glfwWindowShouldClose(window)) break;
      }
      const auto start = std::chrono::steady_clock::now();
      // This frame's objects and per-frame buffers were last used in_flight frames ago.
      const uint32_t slot = uint32_t(frame_count % in_flight);
      VkFence frame_done = objects.done[slot];
      VkSemaphore acquired = objects.acquired[slot];
      VkCommandBuffer cmd = objects.commands[slot];
      VK_CHECK(vkWaitForFences(device, 1, &frame_done, VK_TRUE, UINT64_MAX),
               "waiting for a frame in flight");
      uint32_t image = 0;
      if (!swapchain->acquire(acquired, image)) {
        wait_for_all_frames();
        recreate();
        continue;
      }
      VK_CHECK(vkResetFences(device, 1, &frame_done), "resetting the frame fence");
      const auto now = std::chrono::steady_clock::now();
      const double elapsed = std::chrono::duration<double>(now - last_frame).count();
      last_frame = now;
      if (input.next_animation) {
        input.next_animation = false;
        if (!scene.animations.empty()) {
          animation = (animation + 1) % int(scene.animations.size());
          animation_time = 0.0;
          std::printf("animation %d: '%s'\n", animation,
                      scene.animations[size_t(animation)].name.c_str());
        }
      }
      if (animation >= 0) {
        if (!input.paused && !options.exercise) animation_time += elapsed;
        if (options.exercise) animation_time += 1.0 / 30.0;  // the test script: a fixed step
        animation_time += input.step / 30.0;
        input.step = 0;
        versor::pose_scene(scene, size_t(animation), float(animation_time));
      }
      scene.camera.camera_to_world = versor::look_at(input.orbit.eye(), input.orbit.target);
      if (scene.camera.orthographic) {
        const float zoom = input.orbit.distance / start_distance;
        scene.camera.half_height = start_camera.half_height * zoom;
        scene.camera.far_plane = start_camera.far_plane * std::max(zoom, 1.0f);
      } else {
        // The scene's own near plane at the start, moving with the orbit's distance.
        scene.camera.near_plane =
            std::max(start_camera.near_plane * input.orbit.distance / start_distance, 1e-6f);
      }
      const VkExtent2D extent = swapchain->extent();
      gpu_scene->prepare(context, scene,
                         kind);  // the reference streams, the first time T shows them
      // The panel, built before the frame's data is written so that its changes show in it.
      const bool screenshot_without_panel = input.screenshot;
      input.screenshot = false;
      const bool draw_the_panel = panel_shown && !screenshot_without_panel;
      if (draw_the_panel) {
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        PanelState state;
        state.scene = &scene;
        state.frames = &kind;
        state.path = &path;
        state.view = &view;
        state.animation = &animation;
        state.animation_time = &animation_time;
        state.paused = &input.paused;
        state.deferred_available = swapchain->transfer_dst();
        state.frame_ms = frame_ms;
        state.facts = &facts;
        state.passes = &timestamps.last();
        state.record_ms = record_ms;
        plotted.assign(frame_history.begin(), frame_history.end());
        state.history = &plotted;
        state.recent = &recent;
        state.open_error = &open_error;
        state.loading = loader.busy() ? loader.file().string() : std::string();
        state.loading_progress = loader.progress();
        state.environment = environment_name;
        if (effects) state.effects = effects->summary(float(particle_time));
        draw_panel(state);
        ImGui::Render();
        ++panel_frames;
        if (state.reset_camera) input.orbit = input.home;
        if (state.view_camera >= 0) {
          scene.camera = scene.cameras[size_t(state.view_camera)].camera;
          input.orbit = input.home = Orbit::from(scene);
        }
        if (state.screenshot) input.screenshot = true;  // the next frame, without the panel
        if (!state.open.empty()) input.dropped.emplace_back(state.open);
      }
      gpu_scene->begin_frame();
      gpu_scene->update_frame(scene, extent, view);

      VK_CHECK(vkResetCommandBuffer(cmd, 0), "resetting the command buffer");
      VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
      begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
      VK_CHECK(vkBeginCommandBuffer(cmd, &begin), "beginning a frame");
      const auto recording = std::chrono::steady_clock::now();
      timestamps.begin(cmd, slot);  // reads what this slot's previous frame measured
      versor::render::Overlay overlay;
      if (effects) {
        // A stalled frame (a drag, a resize) moves the clock by a quarter second at most, so
        // that one frame never runs a long stretch of steps.
        if (!input.paused) particle_time += options.exercise ? 1.0 / 30.0 : std::min(elapsed, 0.25);
        effects->record_until(cmd, float(particle_time));
        timestamps.mark(cmd, "particle and fur steps");
        overlay = effects->overlay();
      }
      if (draw_the_panel) {
        // Over the scene and its effects.
        auto effects_draw = overlay.draw;
        overlay.draw = [&, effects_draw, slot](VkCommandBuffer c, VkExtent2D e) {
          if (effects_draw) {
            effects_draw(c, e);
            timestamps.mark(c, "particles and fur");
          }
          panel_pass.record(c, *ImGui::GetDrawData(), e, slot);
          timestamps.mark(c, "panel");
        };
      }
      std::filesystem::path screenshot_file;
      if (screenshot_without_panel)
        screenshot_file = "versor-screenshot-" + std::to_string(++screenshot_count) + ".png";
      if (!script_screenshot.empty()) screenshot_file = script_screenshot;
      const bool screenshot = !screenshot_file.empty() && swapchain->transfer_src();
      if (!screenshot_file.empty() && !screenshot)
        std::fprintf(stderr, "versor-view: this window surface cannot be read back for %s\n",
                     screenshot_file.string().c_str());
      passes.record(
          cmd, *gpu_scene,
          versor::render::FrameTargets{
              swapchain->image(image), swapchain->view(image),
              screenshot ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL : VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
              depth.handle(), depth.view(), extent, gbuffer.get(), pyramid.get()},
          kind, path, overlay, &timestamps);
      record_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - recording)
              .count();
      std::optional<WindowScreenshot> shot;
      if (screenshot)
        shot.emplace(context, cmd, swapchain->image(image), swapchain->format(), extent,
                     screenshot_file);
      VK_CHECK(vkEndCommandBuffer(cmd), "recording a frame");
      VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
      wait.semaphore = acquired;
      wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
      VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
      signal.semaphore = rendered[image];
      signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
      VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
      cmd_info.commandBuffer = cmd;
      VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
      submit.waitSemaphoreInfoCount = 1;
      submit.pWaitSemaphoreInfos = &wait;
      submit.commandBufferInfoCount = 1;
      submit.pCommandBufferInfos = &cmd_info;
      submit.signalSemaphoreInfoCount = 1;
      submit.pSignalSemaphoreInfos = &signal;
      context.submit(submit, frame_done, "a frame");
      if (!swapchain->present(rendered[image], image)) input.resized = true;
      if (shot) {
        VK_CHECK(vkWaitForFences(device, 1, &frame_done, VK_TRUE, UINT64_MAX),
                 "waiting for a screenshot's frame");
        shot->write();
        std::printf("screenshot: %s (%ux%u%s)\n", shot->file().string().c_str(), extent.width,
                    extent.height, draw_the_panel ? ", with the panel" : "");
      }
      ++frame_count;
      steady_report.frame_done(frame_count);
      if (frame_count == 1) first_frame = std::chrono::steady_clock::now();
      if (options.frames != 0 && frame_count == options.frames)
        glfwSetWindowShouldClose(window, GLFW_TRUE);

      const double this_frame_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      frame_ms = 0.9 * frame_ms + 0.1 * this_frame_ms;
      // About the last five seconds of frames for the panel's graph (at least 60 frames).
      const size_t history_length = std::max<size_t>(60, size_t(5000.0 / std::max(frame_ms, 1.0)));
      frame_history.push_back(float(this_frame_ms));
      while (frame_history.size() > history_length) frame_history.pop_front();
      if (std::chrono::steady_clock::now() - title_time > std::chrono::milliseconds(500)) {
        char title[256];
        char playing[128] = "";
        if (animation >= 0) {
          const versor::Animation& a = scene.animations[size_t(animation)];
          std::snprintf(playing, sizeof(playing), " - '%s' %.2f / %.2f s%s", a.name.c_str(),
                        a.duration() > 0.0f ? std::fmod(animation_time, double(a.duration())) : 0.0,
                        double(a.duration()), input.paused ? " (paused)" : "");
        }
        std::snprintf(title, sizeof(title), "Versor - %s - %s, %s, %s frames - %.1f ms%s",
                      scene.name.c_str(), versor::render::to_string(path).c_str(),
                      versor::render::to_string(scene.shading).c_str(),
                      kind == versor::render::TangentPath::quat ? "quaternion" : "TBN reference",
                      frame_ms, playing);
        glfwSetWindowTitle(window, title);
        title_time = std::chrono::steady_clock::now();
      }
    }
    vkDeviceWaitIdle(device);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - first_frame).count();
    if (animation >= 0)
      std::printf("played animation '%s' to %.2f s\n",
                  scene.animations[size_t(animation)].name.c_str(), animation_time);
    if (effects) std::printf("%s\n", effects->summary(float(particle_time)).c_str());
    std::printf("rendered %llu frames in a window on %s\n",
                static_cast<unsigned long long>(frame_count), context.device_description().c_str());
    // Frames after the first (which includes start-up work) over the time they took to finish.
    if (frame_count > 1)
      std::printf("%.2f frames per second with %u frames in flight\n",
                  double(frame_count - 1) / seconds, in_flight);
    steady_report.print();
  }
  return validation_report.exit_status();
}
