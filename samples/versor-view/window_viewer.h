// The interactive viewer: a GLFW window with an orbit camera (left drag orbits, right or middle
// drag pans, the wheel zooms), T to switch quaternion / TBN reference tangents, D to switch forward
// / deferred lighting, Space to pause the animation, Left/Right to step it, N for the next one, R
// to reset the view, Esc or Q to quit, F1 for the panel (viewer_panel.h), F12 for a screenshot
// without it, and the frame time in the title bar. Resizing and minimising are handled; --script
// runs a test script.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "versor/renderer.h"
#include "versor/scene/scene.h"
#include "viewer_panel.h"
#include "viewer_script.h"

struct WindowOptions {
  // How the Renderer draws (device, validation, tangents, lighting, vertex format, frames in
  // flight, shadows, view, environment file); the window adds what presenting needs.
  versor::RendererOptions renderer;
  std::string environment = "sky";  // as --environment: sky, none or an .hdr file (for the panel)
  int animation = -1;               // the animation to play (looping), -1: none
  float time = 0.0f;                // where playback starts, seconds
  uint32_t width = 1280, height = 720;
  // For tests: render a fixed script (frames, a switch to deferred and back, a resize, a
  // minimise and restore) and quit.
  bool exercise = false;
  int particles_on = -1;  // the instance particles stream off (--particles); -1: none
  int fur_on = -1;        // the instance fur grows on (--fur); -1: none
  uint32_t fur_strands = 40000;
  uint64_t frames = 0;             // quit after this many frames; 0: when the window closes
  bool panel = false;              // the panel shown from the start (F1 switches it)
  std::vector<ScriptStep> script;  // a test script's steps (viewer_script.h)
  ModelFacts facts;                // what the panel says about the model
  std::filesystem::path file;      // the file shown (reloaded when it changes); empty: built in
  bool hemisphere = true;          // for files opened in the window, as --no-hemisphere says
};

// True when a window can be opened (GLFW initializes and finds a display).
bool window_available();

// Runs until the window is closed. Returns the process exit status (3 when validation reported
// problems). Throws versor::Error for failures.
int run_window(versor::Scene scene, const WindowOptions& options);
