// Bindings and structs of the deferred pipeline: the G-buffer passes (gbuffer.*.glsl, which reuse
// the forward passes' vertex bindings), the tile culling pass (deferred_tiles.comp.glsl) and the
// lighting passes (deferred_lighting*.comp.glsl),
// with the host code in engine/render/passes/gbuffer*.cpp and deferred_lighting_pass.cpp.
#ifndef VERSOR_SHARED_DEFERRED_H
#define VERSOR_SHARED_DEFERRED_H

#include "draw.h"
#include "prelude.h"
#include "view.h"

// Lights are culled per square tile of this many pixels a side.
#define VERSOR_TILE_SIZE 16
// Each tile's light list: a count, then up to VERSOR_MAX_LIGHTS light indices (room for all of
// them, so no light is ever dropped from a tile).
#define VERSOR_TILE_LIST_STRIDE (VERSOR_MAX_LIGHTS + 1)
// Distinct (specular strength, Phong exponent, iridescence film ior) triples the G-buffer can
// name: its surface target stores the triple's slot in 8 bits.
#define VERSOR_MAX_SHADING_SLOTS 256
// The slot an unlit material's pixels name: the lit target then holds their colour, which the
// lighting passes keep as it is (255 distinct pairs remain for the lit materials).
#define VERSOR_UNLIT_SLOT (VERSOR_MAX_SHADING_SLOTS - 1)

// G-buffer pass outputs (fragment locations). Both variants store the same information; see
// docs/deferred.md for the bytes per pixel.
#define VERSOR_GBUFFER_ORIENTATION 0  // quaternion variant: R32_UINT, pack_frame_32
#define VERSOR_GBUFFER_TBN_NORMAL \
  0  // reference variant: A2B10G10R10_UNORM, world normal * 0.5 + 0.5
#define VERSOR_GBUFFER_BASE_COLOR 1  // R8G8B8A8_SRGB: base colour, a: anisotropy strength
#define VERSOR_GBUFFER_SURFACE \
  2                           // R8G8B8A8_UNORM: metallic, roughness, occlusion, shading slot / 255
#define VERSOR_GBUFFER_LIT 3  // R16G16B16A16_SFLOAT: emissive light, to which the lighting adds
#define VERSOR_GBUFFER_LAYERS \
  4  // R32G32B32A32_UINT: the material extensions' layers (gbuffer_layers.glsl)
#define VERSOR_GBUFFER_TBN_TANGENT \
  5  // reference variant: A2B10G10R10_UNORM: world tangent, a: handedness > 0

// Tile culling and lighting pass bindings (compute; each uses the ones it needs).
#define VERSOR_DEFERRED_BINDING_DEPTH 0        // sampler2D: the G-buffer pass's depth (reverse-Z)
#define VERSOR_DEFERRED_BINDING_ORIENTATION 1  // usampler2D orientation, or sampler2D TBN normal
#define VERSOR_DEFERRED_BINDING_BASE_COLOR 2   // sampler2D
#define VERSOR_DEFERRED_BINDING_LIGHTS \
  3  // uniform GpuLight[VERSOR_MAX_LIGHTS] (uniform: read fastest)
#define VERSOR_DEFERRED_BINDING_LIGHT_SPHERES \
  4                                        // vec4[]: camera-space centre, radius (< 0: everywhere)
#define VERSOR_DEFERRED_BINDING_SHADING 5  // vec4[]: x specular strength, y Phong exponent, z film ior
#define VERSOR_DEFERRED_BINDING_VIEW 6     // GpuView (storage: never folded into shaders, docs/robustness.md)
#define VERSOR_DEFERRED_BINDING_LIT 7      // image2D rgba16f: emissive in, lit colour out, linear
#define VERSOR_DEFERRED_BINDING_TILE_LIGHTS 8   // uint[]: per tile, VERSOR_TILE_LIST_STRIDE entries
#define VERSOR_DEFERRED_BINDING_SURFACE 9       // sampler2D: metallic, roughness, occlusion, slot
#define VERSOR_DEFERRED_BINDING_TBN_TANGENT 10  // sampler2D: reference variant's tangent target
#define VERSOR_DEFERRED_BINDING_LAYERS 16       // usampler2D: the layers target

// The binding list of the tile culling and lighting passes' set 0 (versor/gpu/binding_list.h;
// the environment's and the shadows' bindings from environment.h and shadow.h). One layout serves
// the three passes; two declarations differ between them, and the shaders say how:
// `tile_access` is writeonly in the tile pass, which writes the tile lights, and readonly in the
// lighting passes, which read them; `orientation_sampler` is usampler2D in the quaternion variant
// (its 32-bit orientation) and sampler2D in the reference variant (its TBN normal).
#define VERSOR_DEFERRED_BINDING_LIST(X, tile_access, orientation_sampler) \
  X(VERSOR_DEFERRED_BINDING_DEPTH, sampled_image, compute, , sampler2D, depth_map) \
  X(VERSOR_DEFERRED_BINDING_ORIENTATION, sampled_image, compute, , orientation_sampler, orientation_target) \
  X(VERSOR_DEFERRED_BINDING_BASE_COLOR, sampled_image, compute, , sampler2D, base_color_map) \
  X(VERSOR_DEFERRED_BINDING_SURFACE, sampled_image, compute, , sampler2D, surface_map) \
  X(VERSOR_DEFERRED_BINDING_TBN_TANGENT, sampled_image, compute, , sampler2D, tangent_target) \
  X(VERSOR_DEFERRED_BINDING_LAYERS, sampled_image, compute, , usampler2D, layers_map) \
  X(VERSOR_DEFERRED_BINDING_LIGHTS, uniform_buffer, compute, , Lights, GpuLight lights[VERSOR_MAX_LIGHTS]) \
  X(VERSOR_DEFERRED_BINDING_LIGHT_SPHERES, storage_buffer, compute, readonly, LightSpheres, vec4 light_spheres[]) \
  X(VERSOR_DEFERRED_BINDING_SHADING, storage_buffer, compute, readonly, Shading, vec4 shading_slots[]) \
  X(VERSOR_DEFERRED_BINDING_VIEW, storage_buffer, compute, readonly, ViewBlock, GpuView view) \
  X(VERSOR_DEFERRED_BINDING_LIT, storage_image, compute, , rgba16f, image2D lit) \
  X(VERSOR_DEFERRED_BINDING_TILE_LIGHTS, storage_buffer, compute, tile_access, TileLights, uint tile_lights[]) \
  VERSOR_DEFERRED_SHARED_LIGHT_BINDINGS(X)

// The list as the host's layout reads it (the declarations' variants leave it the same).
#define VERSOR_DEFERRED_BINDINGS(X) VERSOR_DEFERRED_BINDING_LIST(X, readonly, usampler2D)

// What the lighting passes read as the draws do (declared by deferred_shading.glsl): the
// environment and the shadows.
#define VERSOR_DEFERRED_SHARED_LIGHT_BINDINGS(X) \
  VERSOR_ENVIRONMENT_LIGHT_BINDINGS(X, compute) \
  VERSOR_SHADOW_LOOKUP_BINDINGS(X, compute, compute)

#endif
