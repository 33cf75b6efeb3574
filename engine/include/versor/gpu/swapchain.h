// A swapchain on a window surface, recreated when the window changes size.
//
// Acquire and present report an out-of-date or suboptimal swapchain by returning false instead of
// throwing (those are expected when a window is resized); the caller then calls recreate() with
// the new framebuffer size. A zero-sized framebuffer (a minimised window) must not be passed: wait
// until the window has a size again.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

namespace versor::gpu {

class Context;

class Swapchain {
 public:
  // Takes ownership of `surface` (destroyed with the swapchain). Throws versor::Error when the
  // device cannot present to the surface or creation fails.
  // With owns_surface false the surface stays the caller's (an embedding application's).
  Swapchain(Context& context, VkSurfaceKHR surface, VkExtent2D framebuffer,
            bool owns_surface = true);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // False when the surface has no size now (a minimised window): there is no swapchain until a
  // later recreate() succeeds. Precondition: the frames that drew into its images have finished
  // (Presenter waits for their fences).
  bool recreate(VkExtent2D framebuffer);

  // Acquires the next image, signalling `acquired`. False: out of date, recreate and try again.
  bool acquire(VkSemaphore acquired, uint32_t& image_index);
  // Presents image_index after `rendered` is signalled. False: out of date or suboptimal.
  bool present(VkSemaphore rendered, uint32_t image_index);

  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  // Whether the images take transfer writes (VK_IMAGE_USAGE_TRANSFER_DST_BIT).
  bool transfer_dst() const { return transfer_dst_; }
  // Whether its images can be copied from (screenshots).
  bool transfer_src() const { return transfer_src_; }
  VkImage image(uint32_t i) const { return images_[i]; }
  VkImageView view(uint32_t i) const { return views_[i]; }
  uint32_t image_count() const { return uint32_t(images_.size()); }

 private:
  bool create(VkExtent2D framebuffer);
  void destroy_swapchain();

  Context& context_;
  VkSurfaceKHR surface_;
  bool owns_surface_ = true;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkColorSpaceKHR color_space_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  bool transfer_dst_ = false;
  bool transfer_src_ = false;
  VkExtent2D extent_{0, 0};
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
};

}  // namespace versor::gpu
