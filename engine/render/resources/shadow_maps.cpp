#include "versor/render/resources/shadow_maps.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>

#include "versor/error.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/context.h"
#include "versor/render/resources/view_uniforms.h"

namespace versor::render {

namespace {

// Lookups compare each texel (nearest) and filter the results themselves (shadows.glsl): linear
// filtering of depth formats is optional, and lavapipe has none.
constexpr VkFormatFeatureFlags2 kNeeded = VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT |
                                          VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT |
                                          VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_DEPTH_COMPARISON_BIT;

void check_settings(gpu::Context& context, const ShadowSettings& s, const std::string& name) {
  const auto fail = [&](const std::string& what) {
    throw Error(name + ": shadow settings: " + what);
  };
  if (s.tile_size == 0 || s.atlas_size == 0 || s.atlas_size % s.tile_size != 0)
    fail("the tile size (" + std::to_string(s.tile_size) + ") must divide the atlas size (" +
         std::to_string(s.atlas_size) + ")");
  if (s.cascades < 1 || s.cascades > 4) fail(std::to_string(s.cascades) + " cascades (1 to 4)");
  if (s.pcf_taps != 1 && s.pcf_taps != 3) fail(std::to_string(s.pcf_taps) + " PCF taps (1 or 3)");
  if (!(s.normal_offset_texels >= 0.0f && s.normal_offset_texels <= 16.0f))
    fail("a normal offset of " + std::to_string(s.normal_offset_texels) + " texels (0 to 16)");
  const uint32_t limit = context.properties().limits.maxImageDimension2D;
  if (s.atlas_size > limit)
    fail("an atlas of " + std::to_string(s.atlas_size) + " texels, but " + context.device_name() +
         " allows " + std::to_string(limit));
  VkFormatProperties3 features{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_3};
  VkFormatProperties2 properties{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_2, &features};
  vkGetPhysicalDeviceFormatProperties2(context.physical_device(), ShadowMaps::kFormat, &properties);
  if ((features.optimalTilingFeatures & kNeeded) != kNeeded)
    throw Error(context.device_name() + " cannot render, sample and depth-compare " +
                gpu::format_name(ShadowMaps::kFormat) + " images, which shadow maps need");
}

// The settings with `enabled` decided: as given, or by VERSOR_SHADOWS.
ShadowSettings resolved(ShadowSettings s) {
  if (s.enabled) return s;
  const char* env = std::getenv("VERSOR_SHADOWS");
  const std::string value = env ? env : "";
  if (value != "" && value != "on" && value != "off")
    throw Error("VERSOR_SHADOWS is '" + value + "'; it takes on or off");
  s.enabled = value != "off";
  return s;
}

gpu::Image depth_image(gpu::Context& context, uint32_t size, const std::string& name) {
  gpu::ImageDesc desc;
  desc.extent = {size, size};
  desc.format = ShadowMaps::kFormat;
  desc.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
               VK_IMAGE_USAGE_TRANSFER_SRC_BIT |  // read back by tests and tools
               VK_IMAGE_USAGE_TRANSFER_DST_BIT;   // the stand-in is cleared
  desc.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
  desc.name = name;
  return gpu::Image(context, desc);
}

gpu::SamplerDesc comparison_sampler() {
  gpu::SamplerDesc desc;
  desc.mag = desc.min = VK_FILTER_NEAREST;
  desc.mipmaps = false;
  desc.mip = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  desc.wrap_u = desc.wrap_v = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  // Reverse-Z: a receiver is lit where its depth is at least the nearest caster's.
  desc.compare = VK_COMPARE_OP_GREATER_OR_EQUAL;
  return desc;
}

// The reference passes' matrix of a view: GLM's from the spatial and the same projection.
glm::mat4 world_to_clip(const ShadowView& view) {
  return projection_matrix(view.projection) * glm::inverse(model_matrix(view.light_to_world));
}

}  // namespace

ShadowMaps::ShadowMaps(gpu::Context& context, const ShadowSettings& settings,
                       const std::string& name, uint32_t frames)
    : settings_(resolved(settings)),
      sampler_((check_settings(context, settings, name), context), comparison_sampler()) {
  // Without shadows the atlas is never drawn: a texel stands in for it.
  atlas_ =
      depth_image(context, *settings_.enabled ? settings.atlas_size : 1u, name + " shadow atlas");
  stand_in_ = depth_image(context, 1, name + " shadow stand-in");
  for (uint32_t f = 0; f < std::max(frames, 1u); ++f) {
    views_.emplace_back(context, sizeof(shader::GpuShadowViews), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                        gpu::MemoryUsage::upload, name + " shadow views " + std::to_string(f));
    std::memset(views_.back().mapped(), 0, sizeof(shader::GpuShadowViews));
  }
  // The stand-in holds "far" (reverse-Z: 0), so every lookup in it is lit.
  const VkImage image = stand_in_.handle();
  gpu::submit_and_wait(context, "clearing the shadow stand-in", [&](VkCommandBuffer cmd) {
    gpu::transition_image(
        cmd, {image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
              VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
              VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
    const VkClearDepthStencilValue far{0.0f, 0};
    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
    vkCmdClearDepthStencilImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &far, 1, &range);
    gpu::transition_image(
        cmd, {image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
              VK_ACCESS_2_TRANSFER_WRITE_BIT,
              VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
  });
}

void ShadowMaps::update(uint32_t frame, std::span<const PunctualLight> lights,
                        shader::GpuLight* gpu_lights, const Camera& camera, float aspect,
                        const Bounds& casters, bool enabled) {
  const std::unique_ptr<bool[]> casts(new bool[lights.size()]);
  for (size_t i = 0; i < lights.size(); ++i) casts[i] = lights[i].casts_shadows;
  ShadowSettings settings = settings_;
  settings.enabled = *settings_.enabled && enabled;
  plan_ = plan_shadows(lights, std::span<const bool>(casts.get(), lights.size()), camera, aspect,
                       casters, settings);
  frame_ = frame % uint32_t(views_.size());
  auto* out = static_cast<shader::GpuShadowViews*>(views_[frame_].mapped());
  const uint32_t per_side = settings_.atlas_size / settings_.tile_size;
  const float tile_uv = 1.0f / float(per_side);
  uint32_t shadowed_end = 0;
  for (size_t i = 0; i < lights.size(); ++i)
    if (plan_.view_count[i] > 0) shadowed_end = uint32_t(i + 1);
  out->counts = glm::uvec4(uint32_t(plan_.views.size()), settings_.atlas_size, settings_.tile_size,
                           shadowed_end);
  out->filtering = vec4(settings_.normal_offset_texels, float(settings_.pcf_taps), 0.0f, 0.0f);
  for (size_t v = 0; v < plan_.views.size(); ++v) {
    const ShadowView& view = plan_.views[v];
    shader::GpuShadowView& g = out->views[v];
    g.light_to_world = to_gpu(view.light_to_world);
    g.projection = view.projection;
    g.atlas_rect = vec4(float(view.tile % per_side) * tile_uv,
                        float(view.tile / per_side) * tile_uv, tile_uv, tile_uv);
    g.texel_range = vec4(view.texel_world, view.cascade_end, view.cascade_blend,
                         view.kind == ShadowViewKind::cascade ? float(VERSOR_SHADOW_CASCADE)
                                                              : float(VERSOR_SHADOW_PERSPECTIVE));
    g.world_to_clip = world_to_clip(view);
  }
  for (size_t i = 0; i < lights.size(); ++i) {
    const bool shadowed = plan_.view_count[i] > 0;
    gpu_lights[i].cone.z = shadowed ? float(plan_.first_view[i] + 1) : 0.0f;
    gpu_lights[i].cone.w = shadowed ? float(plan_.view_count[i]) : 0.0f;
  }
}

VkImageView ShadowMaps::lookup_view() const {
  return plan_.views.empty() ? stand_in_.view() : atlas_.view();
}

VkDeviceSize ShadowMaps::atlas_bytes() const {
  const VkExtent2D e = atlas_.desc().extent;
  return VkDeviceSize(e.width) * e.height * 4;  // D32
}

}  // namespace versor::render
