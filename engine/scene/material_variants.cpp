#include "versor/scene/material_variants.h"

#include <charconv>

#include "versor/error.h"

namespace versor {

namespace {

std::string variant_list(const Scene& scene) {
  if (scene.variants.empty()) return "it has none";
  std::string list;
  for (size_t i = 0; i < scene.variants.size(); ++i)
    list += (i ? ", " : "") + std::to_string(i) + " '" + scene.variants[i] + "'";
  return "it has " + list;
}

uint32_t material_under(const Instance& instance, int32_t variant) {
  if (instance.variant_materials.empty()) return instance.material;
  return variant == kNoVariant ? instance.default_material
                               : instance.variant_materials[size_t(variant)];
}

}  // namespace

int32_t find_variant(const Scene& scene, const std::string& choice) {
  for (size_t i = 0; i < scene.variants.size(); ++i)
    if (scene.variants[i] == choice) return int32_t(i);
  int32_t index = -1;
  const char* end = choice.data() + choice.size();
  const auto [at, error] = std::from_chars(choice.data(), end, index);
  if (error == std::errc() && at == end && index >= 0 && size_t(index) < scene.variants.size())
    return index;
  throw Error("scene '" + scene.name + "': no material variant '" + choice + "'; " +
              variant_list(scene));
}

void select_variant(Scene& scene, int32_t variant) {
  if (variant != kNoVariant && (variant < 0 || size_t(variant) >= scene.variants.size()))
    throw Error("scene '" + scene.name + "': no material variant " + std::to_string(variant) +
                "; " + variant_list(scene));
  for (Instance& instance : scene.instances) instance.material = material_under(instance, variant);
}

int32_t current_variant(const Scene& scene) {
  bool own = true;
  for (const Instance& instance : scene.instances)
    own = own && instance.material == material_under(instance, kNoVariant);
  if (own) return kNoVariant;
  for (size_t v = 0; v < scene.variants.size(); ++v) {
    bool all = true;
    for (const Instance& instance : scene.instances)
      all = all && instance.material == material_under(instance, int32_t(v));
    if (all) return int32_t(v);
  }
  return kNoVariant;
}

}  // namespace versor
