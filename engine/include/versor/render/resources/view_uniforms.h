// What a rendered frame's view uniform holds (shared/view.h), made from the scene: the camera as
// a spatial and as the reference pipeline's matrices (made by GLM), the lights in their GPU form
// and the shading model.
#pragma once

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "shared/spatial.h"
#include "shared/view.h"
#include "versor/math/tone_mapping.h"
#include "versor/scene/scene.h"

namespace versor::render {

// Linear colour of the pixels no surface covers, in every pass.
inline const vec3 kBackground{0.16f, 0.19f, 0.24f};

// How a view is lit and what its background shows, beyond the scene itself.
struct ViewOptions {
  std::optional<ShadingModel> shading;  // empty: the scene's own (Scene::shading)
  bool environment_light = true;        // metallic-roughness: light from the environment (else
                                        // the flat Scene::ambient, as the Phong model always has)
  bool environment_background = false;  // the background shows the environment, else `background`
  vec3 background = kBackground;        // linear RGB
  bool shadows = true;                  // lights that cast shadows do (GpuSceneOptions::shadows)
  // Opaque instances outside the view are culled on the GPU and the rest drawn indirectly
  // (docs/culling.md), where the device can (gpu::Context::indirect_draws); else every instance
  // is drawn.
  bool culling = true;
  // With culling, the camera also culls what is hidden behind what it drew first (two phases
  // against a depth pyramid, docs/culling.md) when the frame's targets have a DepthPyramid and
  // the scene has at least occlusion_min_copies opaque copies to cull: building the pyramid
  // costs about as much as drawing a few hundred copies, so fewer are drawn as they come.
  bool occlusion = true;
  uint32_t occlusion_min_copies = 256;
  // With culling, a copy of a mesh with levels of detail (Scene::levels_of_detail) is drawn at
  // the coarsest level whose error, projected to the view, covers at most this many pixels; 0:
  // always the finest.
  float lod_error_pixels = 0.5f;
  // How the linear colour becomes the target's: scaled by 2^exposure_ev, then the curve
  // (versor/math/tone_mapping.h; docs/materials.md, "Tone mapping", argues the default). The
  // panel and the overlays' sticks are drawn as they are.
  ToneMapping tone_mapping = ToneMapping::linear;
  float exposure_ev = 0.0f;
};

// The light the scene uses when it has no punctual light: its default directional light.
PunctualLight default_light(const Scene& scene);

// The lights the passes use: the scene's punctual lights, or its default light when it has none.
std::vector<PunctualLight> view_lights(const Scene& scene);

// The sphere of influence of a light in camera space (xyz centre, w radius), for tiled culling;
// w < 0 for lights that reach everywhere (directional lights, lights without a range).
vec4 light_sphere(const PunctualLight& light, const Spatial& camera_to_world);

shader::GpuLight to_gpu(const PunctualLight& light);
shader::GpuSpatial to_gpu(const Spatial& spatial);

// The reference pipeline's matrix for a spatial, built with GLM from its parts as a conventional
// engine would from a node's TRS (glm::mat4_cast, not the quaternion code of engine/math).
glm::mat4 model_matrix(const Spatial& spatial);

// project_view()'s four numbers as the usual matrix, for the reference passes: reverse-Z, Vulkan
// clip space (y down); orthographic where projection.w > 0, else perspective with an infinite
// far plane (as orthographic() in shaders/quat.glsl decides).
glm::mat4 projection_matrix(const vec4& projection);

// The view uniform for a target of `extent`, `light_count` lights in the light list (its first
// VERSOR_FORWARD_MAX_LIGHTS copied into the uniform from `lights`).
shader::GpuView view_uniform(const Scene& scene, VkExtent2D extent, const ViewOptions& options,
                             const shader::GpuLight* lights, uint32_t light_count);

}  // namespace versor::render
