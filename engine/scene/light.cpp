#include "versor/scene/light.h"

namespace versor {

namespace {

struct LightTypeName {
  LightType type;
  const char* name;
};
constexpr LightTypeName kLightTypeNames[] = {{LightType::directional, "directional"},
                                             {LightType::point, "point"},
                                             {LightType::spot, "spot"}};

}  // namespace

const char* light_type_name(LightType type) {
  for (const LightTypeName& t : kLightTypeNames)
    if (t.type == type) return t.name;
  return "?";
}

std::optional<LightType> light_type_from_name(std::string_view name) {
  for (const LightTypeName& t : kLightTypeNames)
    if (name == t.name) return t.type;
  return std::nullopt;
}

}  // namespace versor
