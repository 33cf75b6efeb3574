// Where each shadowed light looks from: its shadow views as spatials plus project_view()'s four
// projection numbers (no matrices), and which tile of the shared atlas each view renders into.
// Planned on the CPU every frame, from the lights, the camera and the scene's bounds; the GPU
// side (shared/shadow.h) takes the plan as it is.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "versor/geometry/mesh.h"
#include "versor/scene/camera.h"
#include "versor/scene/light.h"

namespace versor {

struct ShadowSettings {
  // Whether lights cast shadows at all. Empty: as the VERSOR_SHADOWS environment variable says
  // (on unless it is "off"), so that a run checking other things can leave them out.
  std::optional<bool> enabled;
  uint32_t atlas_size = 2048;  // texels per side of the one depth atlas
  uint32_t tile_size = 512;    // texels per side of one view's tile: (atlas / tile)^2 views fit
  uint32_t cascades = 3;       // per directional light, 1 to 4
  // How far from the camera directional shadows reach (cascades split this by the practical
  // scheme); 0: as far as the scene's bounds.
  float max_distance = 0.0f;
  float normal_offset_texels = 1.0f;  // receivers move this many texels along their normal
  uint32_t pcf_taps = 3;              // per side, 1 or 3 (each tap a bilinear 2x2 comparison)
};

enum class ShadowViewKind { perspective, cascade };

struct ShadowView {
  ShadowViewKind kind = ShadowViewKind::perspective;
  uint32_t light = 0;        // index into the planned lights
  Spatial light_to_world;    // the view looks down its -z axis with +y up; scale 1
  vec4 projection{0.0f};     // project_view()'s numbers
  uint32_t tile = 0;         // tile index in the atlas, row by row
  float texel_world = 0.0f;  // one texel's world size (cascade) or per unit distance (perspective)
  float cascade_end = 0.0f;  // cascades: the far end of the slice, as camera view distance
  float cascade_blend = 0.0f;  // cascades: the band before the end where the next one blends in
};

struct ShadowPlan {
  std::vector<ShadowView> views;
  // Per light: its first view and view count (count 0: unshadowed).
  std::vector<uint32_t> first_view, view_count;
  uint32_t lights_over_budget = 0;  // shadow-casting lights the atlas had no room for
  uint32_t tiles = 0;               // tiles the atlas holds
};

// The six faces of a point light's cube: six distinct rotations looking down +x, -x, +y, -y,
// +z, -z (face order of shadow_cube_face). Not (0,0,0,+-1), (+-1,0,0,0), (0,+-1,0,0): q and -q
// are one rotation, so those are only three views.
std::span<const quat, 6> shadow_cube_rotations();
// The face of a point light's cube that direction d (from the light) falls in.
uint32_t shadow_cube_face(const vec3& d);

// Plans the views. `casts[i]` says whether light i casts shadows; lights are taken in order
// until the atlas is full. aspect: the camera's image width / height. scene_bounds: the world
// bounds of every caster.
// Precondition: settings.tile_size divides settings.atlas_size; 1 <= cascades <= 4.
// settings.enabled empty counts as on.
ShadowPlan plan_shadows(std::span<const PunctualLight> lights, std::span<const bool> casts,
                        const Camera& camera, float aspect, const Bounds& scene_bounds,
                        const ShadowSettings& settings);

}  // namespace versor
