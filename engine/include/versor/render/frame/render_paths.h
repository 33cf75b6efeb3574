// The choices a rendered frame is drawn with: which tangent-space pipeline (the quaternion one,
// or the NORMAL/TANGENT + matrices reference), which lighting path (forward or deferred) and
// which shading model (the chapter's Phong, or glTF's metallic-roughness).
#pragma once

#include <string>

#include "versor/scene/material.h"

namespace versor::render {

enum class TangentPath { quat, tbn };
enum class LightingPath { forward, deferred };

inline std::string to_string(TangentPath path) {
  return path == TangentPath::quat ? "quat" : "tbn";
}
inline std::string to_string(LightingPath path) {
  return path == LightingPath::forward ? "forward" : "deferred";
}
inline std::string to_string(ShadingModel model) {
  return model == ShadingModel::phong ? "phong" : "pbr";
}

}  // namespace versor::render
