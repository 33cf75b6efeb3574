// Shadow maps as the quaternion pipeline casts them: every shadow view is a spatial (light view
// to world) and the four projection numbers of project_view() (quat.glsl), no matrix. The views
// of all shadowed lights share one depth atlas; each view owns a square tile of it. Planned on
// the CPU each frame (engine/scene/shadow_views.cpp), rendered by the shadow pass
// (engine/render/passes/shadow_pass.cpp), looked up by shadows.glsl in every lit pass.
#ifndef VERSOR_SHARED_SHADOW_H
#define VERSOR_SHARED_SHADOW_H

#include "camera.h"
#include "prelude.h"

// Bindings every lit pass has (the draw layouts, shared/draw.h, and the deferred lighting
// layouts, shared/deferred.h, leave these two free).
#define VERSOR_SHADOW_BINDING_ATLAS 11  // sampler2DShadow: the atlas, reverse-Z depth
#define VERSOR_SHADOW_BINDING_VIEWS 15  // GpuShadowViews (storage buffer)

// The two in a lit pass's binding list: the atlas read by `atlas_stages`, the views by
// `views_stages` (shadows.glsl reads them; its includer declares them with its pass's list).
#define VERSOR_SHADOW_LOOKUP_BINDINGS(X, atlas_stages, views_stages) \
  X(VERSOR_SHADOW_BINDING_ATLAS, sampled_image, atlas_stages, , sampler2DShadow, shadow_atlas) \
  X(VERSOR_SHADOW_BINDING_VIEWS, storage_buffer, views_stages, readonly, ShadowBlock, GpuShadowViews shadows)

// The lit passes' specialization constant: 0 compiles the shadow lookups out (frames without
// shadow views use that build, engine/render/shadowed_pipeline.h).
#define VERSOR_SHADOW_LOOKUPS_CONSTANT 0

// Views one frame can cast from: a directional light takes one per cascade, a spot light one,
// a point light six. Lights past the budget are lit unshadowed (and counted).
#define VERSOR_MAX_SHADOW_VIEWS 32

// GpuShadowView.kind values.
#define VERSOR_SHADOW_PERSPECTIVE 0u  // spot light, or one face of a point light
#define VERSOR_SHADOW_CASCADE 1u      // one orthographic cascade of a directional light

// GpuLight.cone.z holds the light's first view + 1 (0: unshadowed) and cone.w its view count,
// both small integers stored exactly as floats.

VERSOR_SHARED_BEGIN

struct GpuShadowView {
  GpuSpatial light_to_world;  // the view looks down its -z axis
  vec4 projection;            // project_view()'s numbers (perspective: w = 0; orthographic: w > 0)
  vec4 atlas_rect;            // xy: the tile's first texel in atlas UV, zw: its size in atlas UV
  // x: one texel's world size (orthographic) or its world size per unit of distance
  // (perspective), for the normal offset; y: the cascade's far end as a view distance of the
  // camera (cascades); z: the width of the band before it where the next cascade blends in;
  // w: VERSOR_SHADOW_* kind.
  vec4 texel_range;
  mat4 world_to_clip;  // reference passes: the same view and projection as one matrix (GLM)
};
VERSOR_CHECK_LAYOUT(GpuShadowView, 144);
VERSOR_CHECK_OFFSET(GpuShadowView, world_to_clip, 80);

struct GpuShadowViews {
  // x: views, y: atlas size in texels, z: tile size in texels, w: the end of the lights that have
  // views (every light from w on has none: shadowed_light_end() in shadows.glsl)
  uvec4 counts;
  // x: normal offset in texels, y: PCF taps per side (1 or 3), z: depth bias of the lookup
  vec4 filtering;
  GpuShadowView views[VERSOR_MAX_SHADOW_VIEWS];
};
VERSOR_CHECK_OFFSET(GpuShadowViews, views, 32);
VERSOR_CHECK_LAYOUT(GpuShadowViews, 32 + VERSOR_MAX_SHADOW_VIEWS * 144);

VERSOR_SHARED_END

#endif
