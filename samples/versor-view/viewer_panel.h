// The viewer's panel (F1): the model's facts, every rendering switch, the camera, the lights, the
// animations and skins, and the frame time, as Dear ImGui widgets over the viewer's own state.
// Drawn by PanelPass; what it changes takes effect with the next frame.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "versor/gpu/timestamps.h"
#include "versor/render/frame/render_paths.h"
#include "versor/render/resources/view_uniforms.h"
#include "versor/scene/scene.h"

// What the panel reports about the loaded model, gathered when it was loaded.
struct ModelFacts {
  std::string source;  // the file, or the built-in scene's name
  size_t vertices = 0, triangles = 0;
  double bytes_per_vertex = 0.0;  // on the device
  std::string vertex_format;      // "compact" or "float"
  // The hemisphere preprocessing's statistics (a glTF file's import; zeros otherwise).
  size_t cloned_vertices = 0, edge_splits = 0, odd_triangles = 0;
  bool hemisphere_known = false;
  std::string device;
};

// The viewer's state the panel shows and changes.
struct PanelState {
  versor::Scene* scene = nullptr;
  versor::render::TangentPath* tangents = nullptr;
  versor::render::LightingPath* path = nullptr;
  versor::render::ViewOptions* view = nullptr;
  int* animation = nullptr;  // -1: none
  double* animation_time = nullptr;
  bool* paused = nullptr;
  bool deferred_available = true;  // the window surface takes the transfer writes it needs
  double frame_ms = 0.0;
  const ModelFacts* facts = nullptr;
  // Timings: the GPU's per pass for the last frame measured, the CPU's recording, and the
  // frame times of the last few seconds, oldest first.
  const std::vector<versor::gpu::TimedSpan>* passes = nullptr;
  double record_ms = 0.0;
  const std::vector<float>* history = nullptr;
  // Files: the recent ones, the last failure to open one, the one loading and how far.
  const std::vector<std::string>* recent = nullptr;
  const std::string* open_error = nullptr;
  std::string loading;
  float loading_progress = 0.0f;
  std::string environment;  // sky, none or the .hdr file lighting the scene
  std::string effects;      // the particles and fur drawn, or empty
  // Set by the panel for the viewer to act on.
  bool reset_camera = false;
  int view_camera = -1;  // the file's camera to look through; -1: stay
  int variant = -1;      // KHR_materials_variants: the variant drawn now (-1: the file's own)
  bool select_variant = false;  // set when the panel picked another `variant`
  bool screenshot = false;
  std::string open;  // a recent file picked to open
};

// Builds the panel for this frame (between ImGui::NewFrame and ImGui::Render).
void draw_panel(PanelState& state);
