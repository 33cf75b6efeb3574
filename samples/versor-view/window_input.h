// The window's input: an orbit camera driven by the mouse, the keys' switches, dropped files and
// size changes, gathered by GLFW callbacks into one Input that the viewer reads each frame.
#pragma once

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <filesystem>
#include <vector>

#include "versor/scene/scene.h"

// Orbit camera around a target: yaw about +y, pitch above the horizon, a distance.
struct Orbit {
  versor::vec3 target{0.0f};
  float distance = 5.0f, yaw = 0.0f, pitch = 0.3f;

  // Around the point ahead of the scene's camera as far away as the scene's centre, so that the
  // first frame shows what the camera shows (the headless picture).
  static Orbit from(const versor::Scene& scene);
  versor::vec3 eye() const;
};

struct Input {
  Orbit orbit, home;
  bool dragging_orbit = false, dragging_pan = false;
  double last_x = 0, last_y = 0;
  bool resized = false;
  bool toggle_tangents = false;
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

// Points the window's callbacks at `input` (which must outlive the window's event handling).
// Install before the panel's GLFW backend, which chains to them.
void install_input(GLFWwindow* window, Input& input);
// What a key press does, as the key callback does it (for scripts).
void press_key(GLFWwindow* window, int key);
