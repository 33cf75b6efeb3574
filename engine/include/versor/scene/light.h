// Lights: the default directional rig and the punctual lights of KHR_lights_punctual.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "versor/math/quaternion.h"

namespace versor {

struct DirectionalLight {
  vec3 direction_to_light = glm::normalize(vec3(0.5f, 1.0f, 0.3f));  // world space, unit
  vec3 color{1.0f};                                                  // linear RGB
  bool casts_shadows = true;
};

enum class LightType { directional, point, spot };

// The type's name as KHR_lights_punctual spells it ("directional", "point", "spot"), and back
// (nullopt for any other name).
const char* light_type_name(LightType type);
std::optional<LightType> light_type_from_name(std::string_view name);

// A light as KHR_lights_punctual defines it, placed in the world by its node: it shines down the
// node's -z axis.
struct PunctualLight {
  std::string name;
  LightType type = LightType::point;
  vec3 color{1.0f};
  float intensity = 1.0f;                            // candela (point, spot) or lux (directional)
  float range = 0.0f;                                // 0: infinite
  float inner_cone = 0.0f, outer_cone = 0.7853982f;  // radians, spot only
  int32_t node = -1;
  vec3 position{0.0f};                // world
  vec3 direction{0.0f, 0.0f, -1.0f};  // world, unit, the way the light shines
  bool casts_shadows = true;          // KHR_lights_punctual lights cast by default
};

}  // namespace versor
