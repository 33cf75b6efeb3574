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

#include "file_loader.h"
#include "panel_pass.h"
#include "recent_files.h"
#include "steady_report.h"
#include "surface_effects.h"
#include "validation_status.h"
#include "versor/error.h"
#include "versor/gpu/presenter.h"
#include "versor/gpu/vk_check.h"
#include "versor/renderer.h"
#include "versor/scene/animation.h"
#include "versor/scene/framing.h"
#include "viewed_file.h"
#include "viewer_panel.h"
#include "viewer_script.h"
#include "window_input.h"
#include "window_screenshot.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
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

struct Window {
  GLFWwindow* handle;
  Window(uint32_t width, uint32_t height) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    handle = glfwCreateWindow(int(width), int(height), "Versor", nullptr, nullptr);
    if (!handle) throw versor::Error("cannot open a window");
  }
  ~Window() { glfwDestroyWindow(handle); }
};

VkExtent2D framebuffer_size(GLFWwindow* window) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  return VkExtent2D{uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
}

versor::RendererOptions renderer_options(const WindowOptions& options) {
  versor::RendererOptions r = options.renderer;
  uint32_t count = 0;
  const char** extensions = glfwGetRequiredInstanceExtensions(&count);
  for (uint32_t i = 0; i < count; ++i) r.instance_extensions.push_back(extensions[i]);
  r.presentation = true;
  return r;
}

VkSurfaceKHR create_surface(versor::gpu::Context& context, GLFWwindow* window) {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VK_CHECK(glfwCreateWindowSurface(context.instance(), window, nullptr, &surface),
           "creating the window surface");
  return surface;
}

// The viewer: input, the panel and file handling around the Renderer's frames, presented by a
// gpu::Presenter. One frame of run() reads top to bottom as what the viewer does per frame.
class WindowViewer {
 public:
  WindowViewer(GLFWwindow* window, versor::Scene scene, const WindowOptions& options)
      : window_(window),
        options_(options),
        renderer_(renderer_options(options), std::move(scene)),
        presenter_(
            renderer_.context(), create_surface(renderer_.context(), window),
            [window] { return framebuffer_size(window); }, options.renderer.frames_in_flight),
        steady_report_(options.frames) {
    validation_report_.watch(renderer_.context());
    if (renderer_.options().lighting == versor::render::LightingPath::deferred &&
        !presenter_.swapchain().transfer_dst())
      throw versor::Error(
          "the window surface takes no transfer writes, which the deferred pipeline needs");
    if (options.particles_on >= 0 || options.fur_on >= 0)
      add_surface_effects(renderer_, options.particles_on, options.fur_on, options.fur_strands);
    install_input(window_, input_);  // before the panel's backend, which chains to it
    imgui_.emplace(window_);
    panel_pass_.emplace(renderer_.context(), presenter_.swapchain().format(),
                        options.renderer.frames_in_flight);
    animation_ = options.animation;
    animation_time_ = options.time;
    environment_name_ = options.environment;
    facts_ = options.facts;
    shown_file_ = options.file;
    if (!shown_file_.empty()) shown_time_ = std::filesystem::last_write_time(shown_file_, ignored_);
    recent_ = read_recent_files();
    if (!shown_file_.empty()) remember_recent_file(recent_, shown_file_);
    scene_shown();
  }

  // Runs until the window closes; returns the process's exit status.
  int run() {
    while (!glfwWindowShouldClose(window_)) {
      glfwPollEvents();
      const std::string script_screenshot = run_script();
      if (glfwWindowShouldClose(window_)) break;
      handle_files();
      if (options_.exercise) exercise();
      apply_switches();
      if (input_.resized) {
        input_.resized = false;
        presenter_.resized();
      }
      const auto start = Clock::now();
      std::optional<versor::gpu::PresentedFrame> frame = presenter_.begin_frame();
      if (!frame) {
        if (presenter_.minimised()) glfwWaitEvents();  // until the window has a size again
        continue;
      }
      const double elapsed = std::chrono::duration<double>(start - last_frame_).count();
      last_frame_ = start;
      advance_clock(elapsed);
      place_camera();
      draw_frame(*frame, script_screenshot);
      note_frame_time(ms_since(start));
    }
    presenter_.wait_for_frames();
    report();
    return 0;
  }

  ~WindowViewer() {
    try {
      presenter_.wait_for_frames();  // before the panel's buffers and the scene go
    } catch (const versor::Error&) {
      // A lost device: nothing will run again.
    }
  }
  WindowViewer(const WindowViewer&) = delete;
  WindowViewer& operator=(const WindowViewer&) = delete;

  const versor::cli::ValidationReport& validation() const { return validation_report_; }

 private:
  versor::Scene& scene() { return renderer_.scene(); }

  // The script's steps that are due; returns a screenshot's file when one waits for this frame.
  std::string run_script() {
    std::string screenshot;
    const std::vector<ScriptStep>& script = options_.script;
    const double since_start = std::chrono::duration<double>(Clock::now() - script_start_).count();
    while (script_next_ < script.size() && script[script_next_].seconds <= since_start &&
           screenshot.empty()) {
      const ScriptStep& due = script[script_next_];
      // ImGui lays a new window out in its first frame and shows it from the second.
      if (due.action == "screenshot" && panel_shown_ && panel_frames_ < 2) break;
      if (due.action == "screenshot" && loader_.busy()) break;  // what it opens
      const ScriptStep& step = script[script_next_++];
      std::printf("script line %d: %s %s\n", step.line, step.action.c_str(), step.argument.c_str());
      if (step.action == "key") {
        press_key(window_, step.key);
        break;  // a frame sees the key (F12's screenshot, say) before the next step runs
      }
      if (step.action == "panel") {
        panel_shown_ = step.argument == "on";
        panel_frames_ = 0;
      }
      if (step.action == "screenshot") screenshot = step.argument;
      if (step.action == "quit") glfwSetWindowShouldClose(window_, GLFW_TRUE);
      if (step.action == "open") {
        input_.dropped.emplace_back(step.argument);  // as if dropped
        break;                                       // the load starts before the next step runs
      }
    }
    return screenshot;
  }

  // Files dropped or picked, a load that finished, and the shown file changing on disk.
  void handle_files() {
    if (input_.toggle_panel) {
      input_.toggle_panel = false;
      panel_shown_ = !panel_shown_;
      panel_frames_ = 0;
    }
    for (const std::filesystem::path& file : input_.dropped) open_file(file, false);
    input_.dropped.clear();
    if (loader_.finished()) take_loaded();
    // The file shown changed on disk: read it again, keeping the view.
    if (!shown_file_.empty() && !loader_.busy() &&
        Clock::now() - last_check_ > std::chrono::milliseconds(500)) {
      last_check_ = Clock::now();
      const auto now = std::filesystem::last_write_time(shown_file_, ignored_);
      if (!ignored_ && now != shown_time_) {
        shown_time_ = now;
        open_file(shown_file_, true);
      }
    }
  }

  // The panel's pick of a material variant; the upload it needs happens here, between frames.
  void select_variant(int variant) {
    try {
      renderer_.select_variant(variant);
      const std::string name =
          variant < 0 ? "the file's own materials" : scene().variants[size_t(variant)];
      std::printf("material variant: %s\n", name.c_str());
    } catch (const versor::Error& e) {
      open_error_ = e.what();
      std::printf("could not switch the material variant: %s\n", e.what());
    }
  }

  void fail_to_open(const std::string& message) {
    open_error_ = message;
    std::printf("could not open: %s (the previous scene stays)\n", message.c_str());
  }

  // Files opened in the window (dropped, picked from the recent list, by a script, or the file
  // shown changed on disk) are read on a worker thread while the scene keeps drawing, then swapped
  // in; a file that fails leaves the scene as it was and its error in the panel. An .hdr file
  // lights the scene shown.
  void open_file(const std::filesystem::path& file, bool reload) {
    if (file.extension() == ".hdr" || file.extension() == ".HDR") {
      try {
        renderer_.set_environment(file);
        environment_name_ = file.string();
        open_error_.clear();
        remember_recent_file(recent_, file);
        std::printf("environment: %s\n", file.string().c_str());
      } catch (const versor::Error& e) {
        fail_to_open(e.what());
      }
      return;
    }
    if (loader_.busy()) {
      fail_to_open(file.string() + ": another file is still loading");
      return;
    }
    ViewingChoices choices;
    choices.hemisphere = options_.hemisphere;
    loader_.start(file, choices);
    reloading_ = reload;
    std::printf("loading %s\n", file.string().c_str());
  }

  void take_loaded() {
    const std::filesystem::path file = loader_.file();
    const bool had_effects = renderer_.particle_emitters() > 0 || renderer_.furs() > 0;
    ViewedFile viewed;
    try {
      viewed = loader_.take();
      renderer_.set_scene(std::move(viewed.scene));  // frames in flight finish with the old one
    } catch (const versor::Error& e) {
      fail_to_open(e.what());
      return;
    }
    if (had_effects) std::printf("particles and fur stay with the scene they were made for\n");
    animation_ = viewed.animation;
    animation_time_ = 0.0;
    facts_ = viewed.facts;
    facts_.vertex_format = options_.facts.vertex_format;
    count_model(scene(), facts_);
    const Orbit view = input_.orbit;
    scene_shown();
    if (reloading_) input_.orbit = view;  // a reload keeps the view
    shown_file_ = file;
    shown_time_ = std::filesystem::last_write_time(file, ignored_);
    open_error_.clear();
    remember_recent_file(recent_, file);
    std::printf("opened %s\n", file.string().c_str());
  }

  // A new scene is shown: the orbit starts from its camera, and the facts are its.
  void scene_shown() {
    input_.orbit = input_.home = Orbit::from(scene());
    start_camera_ = scene().camera;
    start_distance_ = input_.home.distance;
    facts_.device = renderer_.context().device_description();
    if (facts_.vertices > 0)
      facts_.bytes_per_vertex =
          double(renderer_.gpu_scene().vertex_bytes()) / double(facts_.vertices);
  }

  // The test script: deferred from frame 5, resize after 10, minimise and restore after 20,
  // forward again after 25, quit after 30.
  void exercise() {
    if (frame_count_ == 5 || frame_count_ == 25) input_.toggle_path = true;
    if (frame_count_ == 10) glfwSetWindowSize(window_, 400, 300);
    if (frame_count_ == 20) {
      glfwIconifyWindow(window_);
      glfwPollEvents();
      glfwRestoreWindow(window_);
    }
    if (frame_count_ == 30) glfwSetWindowShouldClose(window_, GLFW_TRUE);
  }

  // The keys' switches: tangent path, lighting path, shading model, shadows.
  void apply_switches() {
    versor::RendererOptions& o = renderer_.options();
    using versor::render::LightingPath;
    using versor::render::TangentPath;
    if (input_.toggle_tangents) {
      input_.toggle_tangents = false;
      o.tangents = o.tangents == TangentPath::quat ? TangentPath::tbn : TangentPath::quat;
    }
    if (input_.toggle_path) {
      input_.toggle_path = false;
      if (o.lighting == LightingPath::forward && !presenter_.swapchain().transfer_dst()) {
        std::fprintf(stderr,
                     "versor-view: this window surface takes no transfer writes, which the "
                     "deferred pipeline needs\n");
      } else {
        o.lighting =
            o.lighting == LightingPath::forward ? LightingPath::deferred : LightingPath::forward;
        std::printf("pipeline: %s\n", versor::render::to_string(o.lighting).c_str());
      }
    }
    if (input_.toggle_shading) {
      input_.toggle_shading = false;
      scene().shading = scene().shading == versor::ShadingModel::pbr ? versor::ShadingModel::phong
                                                                     : versor::ShadingModel::pbr;
      std::printf("shading: %s\n", versor::render::to_string(scene().shading).c_str());
    }
    if (input_.toggle_shadows) {
      input_.toggle_shadows = false;
      o.view.shadows = !o.view.shadows;
      std::printf("shadows: %s\n", o.view.shadows ? "on" : "off");
    }
  }

  // Animation playback (real time, looping; paused, Left/Right step by 1/30 s) and the particles'
  // and fur's clock.
  void advance_clock(double elapsed) {
    if (input_.next_animation) {
      input_.next_animation = false;
      if (!scene().animations.empty()) {
        animation_ = (animation_ + 1) % int(scene().animations.size());
        animation_time_ = 0.0;
        std::printf("animation %d: '%s'\n", animation_,
                    scene().animations[size_t(animation_)].name.c_str());
      }
    }
    if (animation_ >= 0) {
      if (!input_.paused && !options_.exercise) animation_time_ += elapsed;
      if (options_.exercise) animation_time_ += 1.0 / 30.0;  // the test script: a fixed step
      animation_time_ += input_.step / 30.0;
      input_.step = 0;
      renderer_.pose(size_t(animation_), float(animation_time_));
    }
    // A stalled frame (a drag, a resize) moves the clock by a quarter second at most, so that one
    // frame never runs a long stretch of steps.
    if (!input_.paused) particle_time_ += options_.exercise ? 1.0 / 30.0 : std::min(elapsed, 0.25);
    renderer_.advance_particles(float(particle_time_));
    renderer_.advance_fur(float(particle_time_));
  }

  void place_camera() {
    versor::Camera& camera = scene().camera;
    camera.camera_to_world = versor::look_at(input_.orbit.eye(), input_.orbit.target);
    if (camera.orthographic) {
      // An orthographic camera zooms by its height: it keeps the ratio of height to distance.
      const float zoom = input_.orbit.distance / start_distance_;
      camera.half_height = start_camera_.half_height * zoom;
      camera.far_plane = start_camera_.far_plane * std::max(zoom, 1.0f);
    } else {
      // The scene's own near plane at the start, moving with the orbit's distance.
      camera.near_plane =
          std::max(start_camera_.near_plane * input_.orbit.distance / start_distance_, 1e-6f);
    }
  }

  // The panel, built before the frame is recorded so that its changes show in it.
  void build_panel() {
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    PanelState state;
    state.scene = &scene();
    state.tangents = &renderer_.options().tangents;
    state.path = &renderer_.options().lighting;
    state.view = &renderer_.options().view;
    state.animation = &animation_;
    state.animation_time = &animation_time_;
    state.paused = &input_.paused;
    state.deferred_available = presenter_.swapchain().transfer_dst();
    state.frame_ms = frame_ms_;
    state.facts = &facts_;
    state.passes = &renderer_.last_frame_timing().passes;
    state.record_ms = renderer_.last_frame_timing().record_ms;
    plotted_.assign(frame_history_.begin(), frame_history_.end());
    state.history = &plotted_;
    state.recent = &recent_;
    state.open_error = &open_error_;
    state.loading = loader_.busy() ? loader_.file().string() : std::string();
    state.loading_progress = loader_.progress();
    state.environment = environment_name_;
    state.effects = surface_effects_summary(renderer_, float(particle_time_));
    state.variant = renderer_.variant();
    draw_panel(state);
    ImGui::Render();
    ++panel_frames_;
    if (state.reset_camera) input_.orbit = input_.home;
    if (state.view_camera >= 0) {
      scene().camera = scene().cameras[size_t(state.view_camera)].camera;
      input_.orbit = input_.home = Orbit::from(scene());
    }
    if (state.select_variant) select_variant(state.variant);
    if (state.screenshot) input_.screenshot = true;  // the next frame, without the panel
    if (!state.open.empty()) input_.dropped.emplace_back(state.open);
  }

  // Records the Renderer's frame (with the panel over it) into the swapchain image, presents it,
  // and writes a screenshot of it when one is due.
  void draw_frame(const versor::gpu::PresentedFrame& frame, const std::string& script_screenshot) {
    if (frame_count_ > 0 &&
        (frame.extent.width != extent_.width || frame.extent.height != extent_.height))
      std::printf("swapchain %ux%u\n", frame.extent.width, frame.extent.height);
    extent_ = frame.extent;
    const bool without_panel = input_.screenshot;  // F12: the frame as the scene shows it
    input_.screenshot = false;
    const bool panel = panel_shown_ && !without_panel;
    if (panel) build_panel();
    std::filesystem::path file;
    if (without_panel) file = "versor-screenshot-" + std::to_string(++screenshot_count_) + ".png";
    if (!script_screenshot.empty()) file = script_screenshot;
    const bool screenshot = !file.empty() && presenter_.swapchain().transfer_src();
    if (!file.empty() && !screenshot)
      std::fprintf(stderr, "versor-view: this window surface cannot be read back for %s\n",
                   file.string().c_str());
    versor::render::Overlay over;
    if (panel)
      over.add("panel", [this, slot = frame.slot](VkCommandBuffer cmd, VkExtent2D extent) {
        panel_pass_->record(cmd, *ImGui::GetDrawData(), extent, slot);
      });
    renderer_.record(frame.cmd,
                     versor::TargetImage{frame.image, frame.view, frame.format, frame.extent,
                                         screenshot ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL
                                                    : VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                                         presenter_.swapchain().transfer_src()},
                     over);
    std::optional<WindowScreenshot> shot;
    if (screenshot)
      shot.emplace(renderer_.context(), frame.cmd, frame.image, frame.format, frame.extent, file);
    presenter_.end_frame(frame);
    if (shot) {
      presenter_.wait_for(frame);
      shot->write();
      std::printf("screenshot: %s (%ux%u%s)\n", shot->file().string().c_str(), frame.extent.width,
                  frame.extent.height, panel ? ", with the panel" : "");
    }
    ++frame_count_;
    steady_report_.frame_done(frame_count_);
    if (frame_count_ == 1) first_frame_ = Clock::now();
    if (options_.frames != 0 && frame_count_ == options_.frames)
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
  }

  // The frame time: smoothed for the title, the last seconds' for the panel's graph.
  void note_frame_time(double this_frame_ms) {
    frame_ms_ = 0.9 * frame_ms_ + 0.1 * this_frame_ms;
    // About the last five seconds of frames for the panel's graph (at least 60 frames).
    const size_t history_length = std::max<size_t>(60, size_t(5000.0 / std::max(frame_ms_, 1.0)));
    frame_history_.push_back(float(this_frame_ms));
    while (frame_history_.size() > history_length) frame_history_.pop_front();
    if (Clock::now() - title_time_ < std::chrono::milliseconds(500)) return;
    char title[256];
    char playing[128] = "";
    if (animation_ >= 0) {
      const versor::Animation& a = scene().animations[size_t(animation_)];
      std::snprintf(playing, sizeof(playing), " - '%s' %.2f / %.2f s%s", a.name.c_str(),
                    a.duration() > 0.0f ? std::fmod(animation_time_, double(a.duration())) : 0.0,
                    double(a.duration()), input_.paused ? " (paused)" : "");
    }
    const versor::RendererOptions& o = renderer_.options();
    std::snprintf(title, sizeof(title), "Versor - %s - %s, %s, %s tangents - %.1f ms%s",
                  scene().name.c_str(), versor::render::to_string(o.lighting).c_str(),
                  versor::render::to_string(scene().shading).c_str(),
                  o.tangents == versor::render::TangentPath::quat ? "quaternion" : "TBN reference",
                  frame_ms_, playing);
    glfwSetWindowTitle(window_, title);
    title_time_ = Clock::now();
  }

  void report() const {
    const double seconds = std::chrono::duration<double>(Clock::now() - first_frame_).count();
    if (animation_ >= 0)
      std::printf("played animation '%s' to %.2f s\n",
                  renderer_.scene().animations[size_t(animation_)].name.c_str(), animation_time_);
    const std::string effects = surface_effects_summary(renderer_, float(particle_time_));
    if (!effects.empty()) std::printf("%s\n", effects.c_str());
    std::printf("rendered %llu frames in a window on %s\n",
                static_cast<unsigned long long>(frame_count_),
                renderer_.context().device_description().c_str());
    // Frames after the first (which includes start-up work) over the time they took to finish.
    if (frame_count_ > 1)
      std::printf("%.2f frames per second with %u frames in flight\n",
                  double(frame_count_ - 1) / seconds, presenter_.frames_in_flight());
    steady_report_.print();
  }

  GLFWwindow* window_;
  const WindowOptions& options_;
  // Read after everything is destroyed (declared first), so that destruction's messages count.
  versor::cli::ValidationReport validation_report_;
  versor::Renderer renderer_;
  versor::gpu::Presenter presenter_;
  Input input_;
  std::optional<ImGuiSession> imgui_;
  std::optional<PanelPass> panel_pass_;  // made in the ImGui context
  versor::view::SteadyReport steady_report_;
  // The scene's camera when it was shown, which the orbit's zoom scales.
  versor::Camera start_camera_;
  float start_distance_ = 1.0f;
  int animation_ = -1;
  double animation_time_ = 0.0;
  double particle_time_ = 0.0;
  ModelFacts facts_;
  std::string environment_name_;  // sky, none or an .hdr file
  bool panel_shown_ = false;
  uint32_t panel_frames_ = 0;  // frames drawn with the panel since it was last shown
  size_t script_next_ = 0;
  Clock::time_point script_start_ = Clock::now();
  uint32_t screenshot_count_ = 0;
  FileLoader loader_;
  bool reloading_ = false;
  std::filesystem::path shown_file_;
  std::filesystem::file_time_type shown_time_{};
  std::error_code ignored_;
  Clock::time_point last_check_ = Clock::now();
  std::string open_error_;
  std::vector<std::string> recent_;
  uint64_t frame_count_ = 0;
  VkExtent2D extent_{0, 0};                       // the last frame's
  Clock::time_point first_frame_ = Clock::now();  // after the first frame's submission
  Clock::time_point last_frame_ = Clock::now();
  Clock::time_point title_time_ = Clock::now();
  double frame_ms_ = 0.0;
  std::deque<float> frame_history_;  // the last frames' times, for the panel's graph
  std::vector<float> plotted_;
};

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
  Window window(options.width, options.height);
  versor::cli::ValidationReport validation_report;
  {
    WindowViewer viewer(window.handle, std::move(scene), options);
    viewer.run();
    validation_report = viewer.validation();
  }
  return validation_report.exit_status();
}
