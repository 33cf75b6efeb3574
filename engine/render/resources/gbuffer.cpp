#include "versor/render/resources/gbuffer.h"

#include "shared/deferred.h"
#include "versor/render/passes/forward_pass.h"

namespace versor::render {

namespace {

constexpr VkImageUsageFlags kTargetUsage =
    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;

gpu::Image target(gpu::Context& context, VkExtent2D extent, VkFormat format,
                  VkImageUsageFlags usage, const char* name) {
  return gpu::Image(context, gpu::ImageDesc{extent, format, usage, VK_IMAGE_ASPECT_COLOR_BIT,
                                            VK_SAMPLE_COUNT_1_BIT, name});
}

}  // namespace

GBuffer::GBuffer(gpu::Context& context, VkExtent2D extent)
    : extent_(extent),
      orientation_(
          target(context, extent, kOrientationFormat, kTargetUsage, "G-buffer orientation")),
      base_color_(target(context, extent, kBaseColorFormat, kTargetUsage, "G-buffer base colour")),
      surface_(target(context, extent, kSurfaceFormat, kTargetUsage, "G-buffer surface")),
      layers_(target(context, extent, kLayersFormat, kTargetUsage, "G-buffer layers")),
      tbn_normal_(target(context, extent, kTbnVectorFormat, kTargetUsage, "G-buffer TBN normal")),
      tbn_tangent_(target(context, extent, kTbnVectorFormat, kTargetUsage, "G-buffer TBN tangent")),
      lit_(target(context, extent, kLitFormat,
                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                      VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                  "deferred lit")),
      tile_lights_(context,
                   VkDeviceSize(tile_count().width) * tile_count().height *
                       VERSOR_TILE_LIST_STRIDE * sizeof(uint32_t),
                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUsage::device_local,
                   "deferred tile light lists") {}

VkExtent2D GBuffer::tile_count() const {
  return {(extent_.width + VERSOR_TILE_SIZE - 1) / VERSOR_TILE_SIZE,
          (extent_.height + VERSOR_TILE_SIZE - 1) / VERSOR_TILE_SIZE};
}

std::vector<const gpu::Image*> GBuffer::targets(TangentPath tangents) const {
  static_assert(VERSOR_GBUFFER_LAYERS == 4 && VERSOR_GBUFFER_TBN_TANGENT == 5);
  if (tangents == TangentPath::quat)
    return {&orientation_, &base_color_, &surface_, &lit_, &layers_};
  return {&tbn_normal_, &base_color_, &surface_, &lit_, &layers_, &tbn_tangent_};
}

std::vector<VkFormat> GBuffer::target_formats(TangentPath tangents) {
  if (tangents == TangentPath::quat)
    return {kOrientationFormat, kBaseColorFormat, kSurfaceFormat, kLitFormat, kLayersFormat};
  return {kTbnVectorFormat, kBaseColorFormat, kSurfaceFormat,
          kLitFormat,       kLayersFormat,    kTbnVectorFormat};
}

std::vector<GBuffer::StoredTarget> GBuffer::stored_targets(TangentPath tangents) {
  static_assert(ForwardPass::kDepthFormat == VK_FORMAT_D32_SFLOAT);
  std::vector<StoredTarget> stored{{"depth", ForwardPass::kDepthFormat, 4}};
  if (tangents == TangentPath::quat) {
    stored.push_back({"orientation", kOrientationFormat, 4});
  } else {
    stored.push_back({"normal", kTbnVectorFormat, 4});
    stored.push_back({"tangent", kTbnVectorFormat, 4});
  }
  stored.push_back({"base colour", kBaseColorFormat, 4});
  stored.push_back({"surface", kSurfaceFormat, 4});
  stored.push_back({"layers", kLayersFormat, 16});
  return stored;
}

std::string GBuffer::describe(TangentPath tangents) {
  std::string text;
  for (const StoredTarget& t : stored_targets(tangents))
    text += (text.empty() ? "" : ", ") + std::string(t.name) + " " + std::to_string(t.bytes);
  return text;
}

uint32_t GBuffer::bytes_per_pixel(TangentPath tangents) {
  uint32_t bytes = 0;
  for (const StoredTarget& t : stored_targets(tangents)) bytes += t.bytes;
  return bytes;
}

}  // namespace versor::render
