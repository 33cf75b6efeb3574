#include "versor/gpu/image.h"

#include <utility>

#include "versor/error.h"
#include "versor/gpu/context.h"
#include "versor/gpu/vk_check.h"

namespace versor::gpu {

std::string format_name(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R8G8B8A8_UNORM:
      return "VK_FORMAT_R8G8B8A8_UNORM";
    case VK_FORMAT_R8G8B8A8_SRGB:
      return "VK_FORMAT_R8G8B8A8_SRGB";
    case VK_FORMAT_B8G8R8A8_SRGB:
      return "VK_FORMAT_B8G8R8A8_SRGB";
    case VK_FORMAT_B8G8R8A8_UNORM:
      return "VK_FORMAT_B8G8R8A8_UNORM";
    case VK_FORMAT_D32_SFLOAT:
      return "VK_FORMAT_D32_SFLOAT";
    case VK_FORMAT_R16G16B16A16_SFLOAT:
      return "VK_FORMAT_R16G16B16A16_SFLOAT";
    case VK_FORMAT_R32G32B32A32_SFLOAT:
      return "VK_FORMAT_R32G32B32A32_SFLOAT";
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
      return "VK_FORMAT_A2B10G10R10_UNORM_PACK32";
    case VK_FORMAT_R32_UINT:
      return "VK_FORMAT_R32_UINT";
    default:
      return "VkFormat(" + std::to_string(static_cast<int>(format)) + ")";
  }
}

Image::Image(Context& context, const ImageDesc& desc) : desc_(desc) {
  const std::string what = "image " + desc.name + " (" + std::to_string(desc.extent.width) + "x" +
                           std::to_string(desc.extent.height) + " " + format_name(desc.format) +
                           ")";
  VkImageFormatProperties limits{};
  const VkResult supported = vkGetPhysicalDeviceImageFormatProperties(
      context.physical_device(), desc.format, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_OPTIMAL, desc.usage,
      0, &limits);
  if (supported == VK_ERROR_FORMAT_NOT_SUPPORTED || (limits.sampleCounts & desc.samples) == 0) {
    throw Error(context.device_name() + " cannot create " + what + " with the usage Versor needs");
  }
  VK_CHECK(supported, "checking support for " + what);
  if (desc.extent.width == 0 || desc.extent.height == 0 ||
      desc.extent.width > limits.maxExtent.width || desc.extent.height > limits.maxExtent.height) {
    throw Error("cannot create " + what + ": size must be between 1x1 and " +
                std::to_string(limits.maxExtent.width) + "x" +
                std::to_string(limits.maxExtent.height) + " on " + context.device_name());
  }

  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = desc.format;
  info.extent = {desc.extent.width, desc.extent.height, 1};
  info.mipLevels = desc.mip_levels;
  info.arrayLayers = 1;
  info.samples = desc.samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = desc.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImage(context.device(), &info, nullptr, &image), "creating " + what);
  image_ = {context.device(), image};
  // A throw from here on leaves the members to destroy what was made.
  memory_ = DeviceMemory::bound_to(context.allocator(), context.device(), image,
                                   MemoryUsage::device_local, what);
  VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view_info.image = image;
  view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view_info.format = desc.format;
  view_info.subresourceRange = {desc.aspect, 0, desc.mip_levels, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImageView(context.device(), &view_info, nullptr, &view),
           "creating a view of " + what);
  view_ = {context.device(), view};
  for (uint32_t level = 0; desc.level_views && level < desc.mip_levels; ++level) {
    view_info.subresourceRange = {desc.aspect, level, 1, 0, 1};
    VkImageView level_view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(context.device(), &view_info, nullptr, &level_view),
             "creating a view of " + what + " level " + std::to_string(level));
    level_views_.emplace_back(context.device(), level_view);
  }
}

}  // namespace versor::gpu
