// What every pass knows about the rendered frame's view: the camera (a spatial and four projection
// numbers for the quaternion passes, matrices made by GLM for the reference ones), the lights,
// the ambient and background colours, the target size and the shading model. One storage buffer
// (a uniform block would make lavapipe compile a shader per draw for the branches that read it,
// docs/robustness.md), written once per rendered frame by engine/render/resources/view_uniforms.cpp.
#ifndef VERSOR_SHARED_VIEW_H
#define VERSOR_SHARED_VIEW_H

#include "camera.h"
#include "prelude.h"

// Lights a scene brings to the passes that loop over a light list (the forward pass's many-lights
// variant, the reference forward pass, the deferred lighting). 512 GpuLights are 32 KiB, within
// the 64 KiB that Vulkan devices commonly allow a uniform buffer (checked at start-up).
#define VERSOR_MAX_LIGHTS 512

// Up to this many lights, the forward pass brings each light's vector into tangent space per vertex
// (one interpolated vector per light, from GpuView.lights); with more, its many-lights variant
// interpolates the frame quaternion instead and loops over the light list per fragment.
#define VERSOR_FORWARD_MAX_LIGHTS 4

// The view in a pass's binding list (versor/gpu/binding_list.h, shaders/bindings.glsl), at
// `binding`, read by `stages`.
#define VERSOR_VIEW_BINDING(X, binding, stages) \
  X(binding, storage_buffer, stages, readonly, ViewBlock, GpuView view)

// GpuLight.position_type.w values.
#define VERSOR_LIGHT_DIRECTIONAL 0
#define VERSOR_LIGHT_POINT 1
#define VERSOR_LIGHT_SPOT 2

// GpuView.tone_mapping.x values (versor::ToneMapping).
#define VERSOR_TONE_MAPPING_LINEAR 0
#define VERSOR_TONE_MAPPING_NEUTRAL 1
#define VERSOR_TONE_MAPPING_ACES 2

// GpuView.shading.x values.
#define VERSOR_SHADING_PHONG 0  // the chapter's model: Lambert diffuse plus a Phong lobe
#define VERSOR_SHADING_PBR 1    // glTF 2.0 metallic-roughness (its Appendix B BRDF)

VERSOR_SHARED_BEGIN

struct GpuLight {
  vec4 position_type;    // xyz: world position (point, spot), w: VERSOR_LIGHT_*
  vec4 direction_range;  // xyz: world direction the light shines (directional, spot), w: range, 0 =
                         // infinite
  vec4 color;            // rgb: colour times intensity
  vec4 cone;             // x: cos(inner angle), y: cos(outer angle) (spot)
};
VERSOR_CHECK_LAYOUT(GpuLight, 64);

struct GpuView {
  GpuCamera camera;              // quaternion passes: the camera spatial and projection numbers
  mat4 view_projection;          // reference passes: the same projection as a matrix (GLM)
  mat4 inverse_view_projection;  // reference deferred lighting: positions from depth
  vec4 eye;                      // world position of the camera
  vec4 ambient;                  // linear RGB (Phong; PBR without an environment)
  vec4 background;               // linear RGB where nothing is drawn
  uvec4 counts;   // x: lights in `lights` (up to VERSOR_FORWARD_MAX_LIGHTS), y: in the light list,
                  // z: target width, w: target height
  uvec4 shading;  // x: VERSOR_SHADING_*, y: 1 when an environment lights the scene, z: its
                  // specular mip levels, w: 1 when the background shows the environment
  vec4 exposure;        // x: the linear colour's scale before tone mapping, 2^EV
  uvec4 tone_mapping;   // x: VERSOR_TONE_MAPPING_* (shaders/tone_mapping.glsl)
  GpuLight lights[VERSOR_FORWARD_MAX_LIGHTS];
};
VERSOR_CHECK_OFFSET(GpuView, view_projection, 48);
VERSOR_CHECK_OFFSET(GpuView, inverse_view_projection, 112);
VERSOR_CHECK_OFFSET(GpuView, counts, 224);
VERSOR_CHECK_OFFSET(GpuView, exposure, 256);
VERSOR_CHECK_OFFSET(GpuView, lights, 288);
VERSOR_CHECK_LAYOUT(GpuView, 288 + VERSOR_FORWARD_MAX_LIGHTS * 64);

VERSOR_SHARED_END

#endif
