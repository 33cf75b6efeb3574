#include "window_input.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "versor/scene/framing.h"

using versor::vec3;

Orbit Orbit::from(const versor::Scene& scene) {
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

vec3 Orbit::eye() const {
  return target + distance * vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                  std::cos(pitch) * std::cos(yaw));
}

namespace {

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
  if (key == GLFW_KEY_T) in->toggle_tangents = true;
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

}  // namespace

void install_input(GLFWwindow* window, Input& input) {
  glfwSetWindowUserPointer(window, &input);
  glfwSetMouseButtonCallback(window, on_mouse_button);
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetKeyCallback(window, on_key);
  glfwSetFramebufferSizeCallback(window, on_framebuffer_size);
  glfwSetDropCallback(window, on_drop);
}

void press_key(GLFWwindow* window, int key) {
  on_key(window, key, 0, GLFW_PRESS, 0);
}
