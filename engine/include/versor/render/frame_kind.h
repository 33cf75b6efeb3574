// The two choices a frame is drawn with: which tangent-frame pipeline (quaternions, or the
// NORMAL/TANGENT + matrices reference) and which lighting path (forward or deferred).
#pragma once

#include <string>

namespace versor::render {

enum class FrameKind { quat, tbn };
enum class LightingPath { forward, deferred };

inline std::string to_string(FrameKind kind) {
  return kind == FrameKind::quat ? "quat" : "tbn";
}
inline std::string to_string(LightingPath path) {
  return path == LightingPath::forward ? "forward" : "deferred";
}

}  // namespace versor::render
