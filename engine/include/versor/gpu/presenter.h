// Presenting frames to a window: the swapchain, a ring of frames in flight (each with its command
// buffer, acquire semaphore and fence), one "rendered" semaphore per swapchain image, and
// recreation when the window changes size. One loop serves every windowed program:
//
//   while (running) {
//     std::optional<PresentedFrame> frame = presenter.begin_frame();
//     if (!frame) { if (presenter.minimised()) wait_for_window_events(); continue; }
//     ... record into frame->cmd, drawing into frame->image ...
//     presenter.end_frame(*frame);
//   }
//
// begin_frame waits for the fence of the frame that last used the slot (frames_in_flight frames
// before), so the recording may reuse whatever that frame used; what older frames may still read
// is kept by retire() until they have finished, instead of waiting for the queue to go idle.
#pragma once

#include <vulkan/vulkan.h>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "versor/gpu/retire_queue.h"
#include "versor/gpu/swapchain.h"

namespace versor::gpu {

class Context;

// The image a frame draws into and the command buffer it records, begun.
struct PresentedFrame {
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  uint64_t number = 0;  // frames begun before this one
  uint32_t slot = 0;    // number % frames_in_flight
  uint32_t image_index = 0;
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{0, 0};
};

class Presenter {
 public:
  // Presents to `surface` (owned when owns_surface, as Swapchain) with `frames_in_flight` frames
  // (1 to 4) on the GPU at once. `framebuffer_size` gives the window's current size in pixels
  // (0 x 0 while minimised). Throws versor::Error when the device cannot present to the surface.
  Presenter(Context& context, VkSurfaceKHR surface, std::function<VkExtent2D()> framebuffer_size,
            uint32_t frames_in_flight, bool owns_surface = true);
  // Waits for the queue to go idle (the frames in flight and their presents) before destroying
  // what they use.
  ~Presenter();
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  // Waits for the slot's previous frame, acquires a swapchain image and begins the frame's
  // command buffer. Empty when there is no image to draw into now: the window is minimised
  // (minimised() is true: wait for window events) or the swapchain was out of date and has been
  // recreated (call again). A size change noticed by the window (resized()) is applied here.
  std::optional<PresentedFrame> begin_frame();
  // Ends the command buffer and submits it, waiting for the acquired image at
  // COLOR_ATTACHMENT_OUTPUT (what Renderer::record asks for), then presents the image. The
  // recording must leave the image in PRESENT_SRC_KHR.
  void end_frame(const PresentedFrame& frame);

  // The window changed size: the swapchain is made again at the next begin_frame.
  void resized() { stale_ = true; }
  bool minimised() const { return minimised_; }
  // Waits until the GPU has finished `frame` (for reading back what it drew).
  void wait_for(const PresentedFrame& frame);
  // Waits until every frame submitted so far has finished.
  void wait_for_frames();

  // Keeps `object` until the frames submitted so far have finished (what a present may still
  // use needs longer: see make_rendered_semaphores).
  template <class T>
  void retire(std::unique_ptr<T> object) {
    retired_.retire(std::move(object), frames_ == 0 ? 0 : frames_ - 1);
  }

  const Swapchain& swapchain() const { return *swapchain_; }
  uint32_t frames_in_flight() const { return uint32_t(slots_.size()); }
  uint64_t frames_submitted() const { return frames_; }

 private:
  struct Slot {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkSemaphore acquired = VK_NULL_HANDLE;
    VkFence done = VK_NULL_HANDLE;
    uint64_t number = 0;  // the frame last submitted with it
    bool used = false;    // a frame was submitted with it
  };
  // One per swapchain image: a present may still wait on one after its frame's fence.
  struct RenderedSemaphores {
    VkDevice device;
    std::vector<VkSemaphore> semaphores;
    ~RenderedSemaphores();
  };
  // Recreates the swapchain for the window's size; false while it has none.
  bool recreate();
  void make_rendered_semaphores();

  Context& context_;
  std::function<VkExtent2D()> framebuffer_size_;
  std::unique_ptr<Swapchain> swapchain_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  std::vector<Slot> slots_;
  std::unique_ptr<RenderedSemaphores> rendered_;
  RetireQueue retired_;
  uint64_t frames_ = 0;  // frames submitted
  bool stale_ = false;
  bool minimised_ = false;
};

}  // namespace versor::gpu
