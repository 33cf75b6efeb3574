// A screenshot of the window: a swapchain image copied into a host buffer in the frame that drew
// it, written as a PNG once the frame's fence has signalled (8-bit BGRA or RGBA swapchains).
#pragma once

#include <vulkan/vulkan.h>

#include <filesystem>
#include <memory>

#include "versor/gpu/buffer.h"

class WindowScreenshot {
 public:
  // Records the copy of `image` (in TRANSFER_SRC_OPTIMAL, its writes made available to copies)
  // and leaves the image in PRESENT_SRC_KHR. Throws versor::Error for a format it cannot write.
  WindowScreenshot(versor::gpu::Context& context, VkCommandBuffer cmd, VkImage image,
                   VkFormat format, VkExtent2D extent, std::filesystem::path file);
  // After the frame's fence: writes the PNG. Throws versor::Error naming the file.
  void write() const;
  const std::filesystem::path& file() const { return file_; }

 private:
  versor::gpu::Buffer pixels_;
  VkExtent2D extent_;
  bool bgra_;
  std::filesystem::path file_;
};
