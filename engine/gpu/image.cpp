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

Image::Image(Context& context, const ImageDesc& desc) : context_(&context), desc_(desc) {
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
  VK_CHECK(vkCreateImage(context.device(), &info, nullptr, &image_), "creating " + what);
  try {
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(context.device(), image_, &requirements);
    allocation_ = context.allocator().allocate(requirements, MemoryUsage::device_local, what);
    VK_CHECK(vkBindImageMemory(context.device(), image_, allocation_.memory, 0),
             "binding memory to " + what);
    VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view_info.image = image_;
    view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view_info.format = desc.format;
    view_info.subresourceRange = {desc.aspect, 0, desc.mip_levels, 0, 1};
    VK_CHECK(vkCreateImageView(context.device(), &view_info, nullptr, &view_),
             "creating a view of " + what);
    for (uint32_t level = 0; desc.level_views && level < desc.mip_levels; ++level) {
      view_info.subresourceRange = {desc.aspect, level, 1, 0, 1};
      VkImageView level_view = VK_NULL_HANDLE;
      VK_CHECK(vkCreateImageView(context.device(), &view_info, nullptr, &level_view),
               "creating a view of " + what + " level " + std::to_string(level));
      level_views_.push_back(level_view);
    }
  } catch (...) {
    release();
    throw;
  }
}

Image::~Image() {
  release();
}

Image::Image(Image&& other) noexcept {
  *this = std::move(other);
}

Image& Image::operator=(Image&& other) noexcept {
  if (this != &other) {
    release();
    context_ = std::exchange(other.context_, nullptr);
    image_ = std::exchange(other.image_, VK_NULL_HANDLE);
    view_ = std::exchange(other.view_, VK_NULL_HANDLE);
    level_views_ = std::move(other.level_views_);
    other.level_views_.clear();
    allocation_ = std::exchange(other.allocation_, Allocation{});
    desc_ = std::move(other.desc_);
  }
  return *this;
}

void Image::release() {
  if (!context_) return;
  for (VkImageView level_view : level_views_)
    vkDestroyImageView(context_->device(), level_view, nullptr);
  level_views_.clear();
  if (view_) vkDestroyImageView(context_->device(), view_, nullptr);
  if (image_) vkDestroyImage(context_->device(), image_, nullptr);
  context_->allocator().free(allocation_);
  view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  context_ = nullptr;
}

}  // namespace versor::gpu
