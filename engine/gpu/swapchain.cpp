#include "versor/gpu/swapchain.h"

#include <algorithm>

#include "versor/error.h"
#include "versor/gpu/context.h"
#include "versor/gpu/vk_check.h"

namespace versor::gpu {

Swapchain::Swapchain(Context& context, VkSurfaceKHR surface, VkExtent2D framebuffer,
                     bool owns_surface)
    : context_(context), surface_(surface), owns_surface_(owns_surface) {
  VkBool32 supported = VK_FALSE;
  vkGetPhysicalDeviceSurfaceSupportKHR(context.physical_device(), context.queue_family(), surface,
                                       &supported);
  if (!supported) {
    if (owns_surface_) vkDestroySurfaceKHR(context.instance(), surface_, nullptr);
    throw Error(context.device_name() + " cannot present to this window from its graphics queue");
  }
  uint32_t count = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), surface, &count, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(count);
  vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), surface, &count, formats.data());
  // An sRGB format, so that the passes write linear colour as they do offscreen.
  const auto srgb = std::find_if(formats.begin(), formats.end(), [](const VkSurfaceFormatKHR& f) {
    return (f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
           f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  });
  if (srgb == formats.end()) {
    if (owns_surface_) vkDestroySurfaceKHR(context.instance(), surface_, nullptr);
    throw Error("the window surface offers no 8-bit sRGB format");
  }
  format_ = srgb->format;
  color_space_ = srgb->colorSpace;
  try {
    if (!create(framebuffer)) throw Error("the window has no size to create a swapchain for");
  } catch (...) {
    destroy_swapchain();  // the destructor does not run for a constructor that throws
    if (owns_surface_) vkDestroySurfaceKHR(context.instance(), surface_, nullptr);
    throw;
  }
}

Swapchain::~Swapchain() {
  // The queue's work, not the device's: an application's other queues are not Versor's to touch.
  try {
    context_.wait_idle("with the swapchain");
  } catch (const Error&) {
    // A lost device: nothing will use the images again.
  }
  destroy_swapchain();
  if (owns_surface_) vkDestroySurfaceKHR(context_.instance(), surface_, nullptr);
}

bool Swapchain::create(VkExtent2D framebuffer) {
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physical_device(), surface_, &caps),
           "querying the window surface");
  extent_ = caps.currentExtent.width != 0xFFFFFFFFu
                ? caps.currentExtent
                : VkExtent2D{std::clamp(framebuffer.width, caps.minImageExtent.width,
                                        caps.maxImageExtent.width),
                             std::clamp(framebuffer.height, caps.minImageExtent.height,
                                        caps.maxImageExtent.height)};
  if (extent_.width == 0 || extent_.height == 0)
    return false;  // minimised: no swapchain until it has a size
  uint32_t image_count = std::max(caps.minImageCount + 1, 2u);
  if (caps.maxImageCount > 0) image_count = std::min(image_count, caps.maxImageCount);

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface_;
  info.minImageCount = image_count;
  info.imageFormat = format_;
  info.imageColorSpace = color_space_;
  info.imageExtent = extent_;
  info.imageArrayLayers = 1;
  // Transfer writes where the surface allows them: the deferred path blits its lit image in.
  transfer_dst_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT) != 0;
  // And reads, for screenshots of the window.
  transfer_src_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
  info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                    (transfer_dst_ ? VK_IMAGE_USAGE_TRANSFER_DST_BIT : 0) |
                    (transfer_src_ ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  for (VkCompositeAlphaFlagBitsKHR mode :
       {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
        VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR}) {
    if (caps.supportedCompositeAlpha & mode) {
      info.compositeAlpha = mode;
      break;
    }
  }
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always available; paces the viewer to the display
  info.clipped = VK_TRUE;
  VK_CHECK(vkCreateSwapchainKHR(context_.device(), &info, nullptr, &swapchain_),
           "creating the swapchain");

  uint32_t count = 0;
  vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, nullptr);
  images_.resize(count);
  vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, images_.data());
  for (VkImage image : images_) {
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format_;
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView handle = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(context_.device(), &view, nullptr, &handle),
             "creating a swapchain image view");
    views_.push_back(handle);
  }
  return true;
}

void Swapchain::destroy_swapchain() {
  for (VkImageView v : views_) vkDestroyImageView(context_.device(), v, nullptr);
  views_.clear();
  images_.clear();
  if (swapchain_) vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
}

bool Swapchain::recreate(VkExtent2D framebuffer) {
  destroy_swapchain();  // the caller waited for the frames that drew into its images
  return create(framebuffer);
}

bool Swapchain::acquire(VkSemaphore acquired, uint32_t& image_index) {
  const VkResult result = vkAcquireNextImageKHR(context_.device(), swapchain_, UINT64_MAX, acquired,
                                                VK_NULL_HANDLE, &image_index);
  if (result == VK_ERROR_OUT_OF_DATE_KHR) return false;
  if (result != VK_SUBOPTIMAL_KHR) VK_CHECK(result, "acquiring a swapchain image");
  return true;
}

bool Swapchain::present(VkSemaphore rendered, uint32_t image_index) {
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &rendered;
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain_;
  info.pImageIndices = &image_index;
  VkResult result;
  {
    std::lock_guard lock(context_.queue_mutex());
    result = vkQueuePresentKHR(context_.queue(), &info);
  }
  if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) return false;
  VK_CHECK(result, "presenting a swapchain image");
  return true;
}

}  // namespace versor::gpu
