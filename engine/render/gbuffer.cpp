#include "versor/render/gbuffer.h"

#include "shared/deferred.h"
#include "versor/render/forward_pass.h"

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
      material_(target(context, extent, kMaterialFormat, kTargetUsage, "G-buffer material")),
      tbn_normal_(target(context, extent, kTbnVectorFormat, kTargetUsage, "G-buffer TBN normal")),
      tbn_tangent_(target(context, extent, kTbnVectorFormat, kTargetUsage, "G-buffer TBN tangent")),
      lit_(target(context, extent, kLitFormat,
                  VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, "deferred lit")),
      tile_lights_(context,
                   VkDeviceSize(tile_count().width) * tile_count().height *
                       VERSOR_TILE_LIST_STRIDE * sizeof(uint32_t),
                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUsage::device_local,
                   "deferred tile light lists") {}

VkExtent2D GBuffer::tile_count() const {
  return {(extent_.width + VERSOR_TILE_SIZE - 1) / VERSOR_TILE_SIZE,
          (extent_.height + VERSOR_TILE_SIZE - 1) / VERSOR_TILE_SIZE};
}

std::vector<const gpu::Image*> GBuffer::targets(TangentPath kind) const {
  if (kind == TangentPath::quat) return {&orientation_, &material_};
  return {&tbn_normal_, &material_, &tbn_tangent_};
}

std::vector<VkFormat> GBuffer::target_formats(TangentPath kind) {
  if (kind == TangentPath::quat) return {kOrientationFormat, kMaterialFormat};
  return {kTbnVectorFormat, kMaterialFormat, kTbnVectorFormat};
}

uint32_t GBuffer::bytes_per_pixel(TangentPath kind) {
  constexpr uint32_t depth = 4;  // ForwardPass::kDepthFormat, D32_SFLOAT
  static_assert(ForwardPass::kDepthFormat == VK_FORMAT_D32_SFLOAT);
  return depth + 4 * uint32_t(target_formats(kind).size());  // every target is 32 bits
}

}  // namespace versor::render
