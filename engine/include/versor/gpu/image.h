// A 2D VkImage with its memory and one view covering it. Move-only.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "versor/gpu/memory.h"
#include "versor/gpu/unique_handle.h"

namespace versor::gpu {

class Context;

struct ImageDesc {
  VkExtent2D extent{0, 0};
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkImageUsageFlags usage = 0;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  std::string name;
  uint32_t mip_levels = 1;   // the view covers all of them
  bool level_views = false;  // also one view per mip level (for writing levels as storage images)
};

class Image {
 public:
  Image() = default;
  // Throws versor::Error naming desc.name when the device cannot create such an image (format,
  // usage, sample count or size not supported) or allocation fails.
  Image(Context& context, const ImageDesc& desc);

  VkImage handle() const { return image_.get(); }
  VkImageView view() const { return view_.get(); }
  // The view of one mip level; only when made with desc.level_views.
  VkImageView level_view(uint32_t level) const { return level_views_.at(level).get(); }
  const ImageDesc& desc() const { return desc_; }

 private:
  using View = UniqueHandle<VkImageView, vkDestroyImageView>;

  // In the order of making: destroyed the other way round, the views first.
  DeviceMemory memory_;
  UniqueHandle<VkImage, vkDestroyImage> image_;
  View view_;
  std::vector<View> level_views_;
  ImageDesc desc_;
};

// Name of a format for messages, e.g. "VK_FORMAT_R8G8B8A8_SRGB" (common formats only).
std::string format_name(VkFormat format);

}  // namespace versor::gpu
