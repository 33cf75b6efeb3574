// KHR_materials_variants: a file's named sets of materials for the same meshes (the colours of one
// product), chosen by index or name. A variant sets each instance's material to its mapping for
// that variant (Instance::variant_materials), or back to the file's own with none.
#pragma once

#include <string>

#include "versor/scene/scene.h"

namespace versor {

// No variant: every instance with the material the file gives it outside any variant.
inline constexpr int32_t kNoVariant = -1;

// The index of the variant `choice` names: its index ("0", "2") or its name. Throws versor::Error
// naming the scene, the choice and the variants there are when the scene has no such variant.
int32_t find_variant(const Scene& scene, const std::string& choice);

// Sets every instance's material to its material under `variant` (kNoVariant: the file's own).
// Throws versor::Error naming the scene when the variant is out of range; nothing changes then.
// Changing materials changes what is uploaded: a Renderer's scene needs scene_changed() after
// (Renderer::select_variant does both).
void select_variant(Scene& scene, int32_t variant);

// The variant the instances show now: kNoVariant when they show the file's own materials (or the
// scene has no variants), else the first variant whose mappings every instance has (kNoVariant
// when none has them all).
int32_t current_variant(const Scene& scene);

}  // namespace versor
