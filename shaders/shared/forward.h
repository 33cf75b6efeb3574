// Bindings and structs of the forward pass (forward.vert.glsl / forward.frag.glsl) and the host
// code that feeds it (engine/render/forward_pass.cpp, gpu_scene.cpp). One push descriptor set, set 0.
#ifndef VERSOR_SHARED_FORWARD_H
#define VERSOR_SHARED_FORWARD_H

#include "camera.h"
#include "prelude.h"
#include "spatial.h"

#define VERSOR_FORWARD_BINDING_POSITIONS 0  // vec4[]: position xyz, handedness w (+1 / -1)
#define VERSOR_FORWARD_BINDING_FRAMES 1     // vec4[]: tangent-frame quaternion (Algorithm 2.1)
#define VERSOR_FORWARD_BINDING_UVS 2        // vec2[]: TEXCOORD_0
#define VERSOR_FORWARD_BINDING_NODES 3      // GpuSpatial[]: node to world
#define VERSOR_FORWARD_BINDING_MATERIALS 4  // GpuMaterial[]
#define VERSOR_FORWARD_BINDING_FRAME 5      // GpuFrame (uniform)
#define VERSOR_FORWARD_BINDING_BASE_COLOR 6  // sampler2D, sRGB
#define VERSOR_FORWARD_BINDING_NORMAL_MAP 7  // sampler2D, linear
#define VERSOR_FORWARD_BINDING_UVS1 8       // vec2[]: TEXCOORD_1 (TEXCOORD_0 again when absent)
#define VERSOR_FORWARD_BINDING_LIGHTS 9     // uniform GpuLight[VERSOR_MAX_LIGHTS] (many-lights variant)

// Lights a scene brings to the passes that loop over a light list (the forward pass's many-lights
// variant, the reference forward pass, the deferred lighting). 512 GpuLights are 32 KiB, within
// the 64 KiB that Vulkan devices commonly allow a uniform buffer (checked at start-up).
#define VERSOR_MAX_LIGHTS 512

// Up to this many lights, the forward pass brings each light's vector into tangent space per vertex
// (one interpolated vector per light); with more, its many-lights variant interpolates the frame
// quaternion instead and loops over the light list per fragment.
#define VERSOR_FORWARD_MAX_LIGHTS 4
// Tangent-space light vectors a forward shader build interpolates: all of them, or 1 in the
// forward_1light variant, chosen per frame by the scene's light count (fewer interpolants).
#ifndef VERSOR_FORWARD_LIGHT_SLOTS
#define VERSOR_FORWARD_LIGHT_SLOTS VERSOR_FORWARD_MAX_LIGHTS
#endif

// GpuMaterial.pattern.x values.
#define VERSOR_PATTERN_NONE 0
#define VERSOR_PATTERN_BUMPS 1  // procedural tangent-space normal map: a grid of raised domes

// GpuMaterial.textures.w bits.
#define VERSOR_MATERIAL_BASE_COLOR_TEXTURE 1
#define VERSOR_MATERIAL_NORMAL_TEXTURE 2

// GpuLight.position_type.w values.
#define VERSOR_LIGHT_DIRECTIONAL 0
#define VERSOR_LIGHT_POINT 1
#define VERSOR_LIGHT_SPOT 2

VERSOR_SHARED_BEGIN

struct GpuMaterial {
  vec4 base_color;  // linear RGB, a: opacity
  vec4 shading;     // x: specular strength, y: Phong exponent, z: pattern strength, w: unused
  vec4 pattern;     // x: VERSOR_PATTERN_*, y: pattern cells per UV unit, z: checker contrast
  vec4 textures;    // x: base colour UV set, y: normal map UV set, z: normal scale, w: VERSOR_MATERIAL_* bits
};

struct GpuLight {
  vec4 position_type;     // xyz: world position (point, spot), w: VERSOR_LIGHT_*
  vec4 direction_range;   // xyz: world direction the light shines (directional, spot), w: range, 0 = infinite
  vec4 color;             // rgb: colour times intensity
  vec4 cone;              // x: cos(inner angle), y: cos(outer angle) (spot)
};

struct GpuFrame {
  GpuCamera camera;
  GpuLight lights[VERSOR_FORWARD_MAX_LIGHTS];
  vec4 ambient;     // linear RGB
  uvec4 counts;     // x: lights in `lights` (up to VERSOR_FORWARD_MAX_LIGHTS), y: in the light list
};

struct GpuDrawConstants {
  uint node_index;
  uint material_index;
  uint reserved0;
  uint reserved1;
};

VERSOR_SHARED_END

#ifdef __cplusplus
VERSOR_CHECK_LAYOUT(versor::shader::GpuMaterial, 64);
VERSOR_CHECK_LAYOUT(versor::shader::GpuLight, 64);
VERSOR_CHECK_LAYOUT(versor::shader::GpuFrame, 48 + 4 * 64 + 32);
VERSOR_CHECK_OFFSET(versor::shader::GpuFrame, lights, 48);
VERSOR_CHECK_OFFSET(versor::shader::GpuFrame, ambient, 48 + 4 * 64);
VERSOR_CHECK_LAYOUT(versor::shader::GpuDrawConstants, 16);
#endif

#endif
