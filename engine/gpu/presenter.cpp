#include "versor/gpu/presenter.h"

#include <cassert>
#include <cstdio>

#include "versor/error.h"
#include "versor/gpu/context.h"
#include "versor/gpu/vk_check.h"

namespace versor::gpu {

Presenter::RenderedSemaphores::~RenderedSemaphores() {
  for (VkSemaphore s : semaphores) vkDestroySemaphore(device, s, nullptr);
}

Presenter::Presenter(Context& context, VkSurfaceKHR surface,
                     std::function<VkExtent2D()> framebuffer_size, uint32_t frames_in_flight,
                     bool owns_surface)
    : context_(context), framebuffer_size_(std::move(framebuffer_size)) {
  assert(frames_in_flight >= 1 && frames_in_flight <= 4);
  swapchain_ = std::make_unique<Swapchain>(context, surface, framebuffer_size_(), owns_surface);
  VkDevice device = context.device();
  try {
    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool_info.queueFamilyIndex = context.queue_family();
    VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &pool_),
             "creating the window's command pool");
    slots_.resize(frames_in_flight);
    std::vector<VkCommandBuffer> commands(frames_in_flight);
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = frames_in_flight;
    VK_CHECK(vkAllocateCommandBuffers(device, &alloc, commands.data()),
             "allocating the window's command buffers");
    const VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fence_info.flags = VK_FENCE_CREATE_SIGNALED_BIT;  // the first wait on each returns at once
    for (uint32_t i = 0; i < frames_in_flight; ++i) {
      slots_[i].cmd = commands[i];
      VK_CHECK(vkCreateSemaphore(device, &semaphore_info, nullptr, &slots_[i].acquired),
               "creating a frame's acquire semaphore");
      VK_CHECK(vkCreateFence(device, &fence_info, nullptr, &slots_[i].done),
               "creating a frame's fence");
    }
    make_rendered_semaphores();
  } catch (...) {
    for (const Slot& s : slots_) {
      if (s.done) vkDestroyFence(device, s.done, nullptr);
      if (s.acquired) vkDestroySemaphore(device, s.acquired, nullptr);
    }
    if (pool_) vkDestroyCommandPool(device, pool_, nullptr);
    throw;
  }
}

Presenter::~Presenter() {
  try {
    // The queue, not only the frames' fences: the last presents still wait on their semaphores.
    context_.wait_idle("with the presenter");
  } catch (const Error&) {
    // A lost device: nothing will run again.
  }
  retired_.release_all();
  rendered_.reset();
  VkDevice device = context_.device();
  for (const Slot& s : slots_) {
    vkDestroyFence(device, s.done, nullptr);
    vkDestroySemaphore(device, s.acquired, nullptr);
  }
  vkDestroyCommandPool(device, pool_, nullptr);
}

void Presenter::make_rendered_semaphores() {
  auto fresh = std::make_unique<RenderedSemaphores>();
  fresh->device = context_.device();
  const VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (uint32_t i = 0; i < swapchain_->image_count(); ++i) {
    VkSemaphore s = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSemaphore(context_.device(), &info, nullptr, &s),
             "creating a frame's rendered semaphore");
    fresh->semaphores.push_back(s);
  }
  // An old present may still wait on the old ones, and presents have no fence: they go once the
  // frames submitted after the next frames_in_flight ones have finished too, by when the queue
  // (in order) has carried out those presents.
  if (rendered_) retired_.retire(std::move(rendered_), frames_ + slots_.size());
  rendered_ = std::move(fresh);
}

bool Presenter::recreate() {
  const VkExtent2D size = framebuffer_size_();
  minimised_ = size.width == 0 || size.height == 0;
  if (minimised_) return false;
  wait_for_frames();  // their images go with the old swapchain
  if (!swapchain_->recreate(size)) {
    minimised_ = true;  // the surface reports no size yet
    return false;
  }
  make_rendered_semaphores();
  stale_ = false;
  return true;
}

std::optional<PresentedFrame> Presenter::begin_frame() {
  if (stale_ || minimised_) {
    if (!recreate()) return std::nullopt;
  }
  const uint32_t slot_index = uint32_t(frames_ % slots_.size());
  Slot& slot = slots_[slot_index];
  VkDevice device = context_.device();
  VK_CHECK(vkWaitForFences(device, 1, &slot.done, VK_TRUE, UINT64_MAX),
           "waiting for a frame in flight");
  // The slot's frame was the oldest in flight: what only it and earlier frames used is done with.
  if (slot.used) retired_.release_finished(slot.number);
  PresentedFrame frame;
  if (!swapchain_->acquire(slot.acquired, frame.image_index)) {
    stale_ = true;
    return std::nullopt;
  }
  VK_CHECK(vkResetFences(device, 1, &slot.done), "resetting a frame's fence");
  VK_CHECK(vkResetCommandBuffer(slot.cmd, 0), "resetting a frame's command buffer");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(slot.cmd, &begin), "beginning a frame's command buffer");
  frame.cmd = slot.cmd;
  frame.number = frames_;
  frame.slot = slot_index;
  frame.image = swapchain_->image(frame.image_index);
  frame.view = swapchain_->view(frame.image_index);
  frame.format = swapchain_->format();
  frame.extent = swapchain_->extent();
  return frame;
}

void Presenter::end_frame(const PresentedFrame& frame) {
  Slot& slot = slots_[frame.slot];
  VK_CHECK(vkEndCommandBuffer(frame.cmd), "recording a frame");
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = slot.acquired;
  wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = rendered_->semaphores[frame.image_index];
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmd_info.commandBuffer = frame.cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = 1;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmd_info;
  submit.signalSemaphoreInfoCount = 1;
  submit.pSignalSemaphoreInfos = &signal;
  context_.submit(submit, slot.done, "a frame");
  slot.number = frames_++;
  slot.used = true;
  if (!swapchain_->present(signal.semaphore, frame.image_index)) stale_ = true;
}

void Presenter::wait_for(const PresentedFrame& frame) {
  VK_CHECK(vkWaitForFences(context_.device(), 1, &slots_[frame.slot].done, VK_TRUE, UINT64_MAX),
           "waiting for a frame");
}

void Presenter::wait_for_frames() {
  std::vector<VkFence> fences;
  for (const Slot& s : slots_) fences.push_back(s.done);
  VK_CHECK(vkWaitForFences(context_.device(), uint32_t(fences.size()), fences.data(), VK_TRUE,
                           UINT64_MAX),
           "waiting for the frames in flight");
  if (frames_ > 0) retired_.release_finished(frames_ - 1);  // what only those frames used
}

}  // namespace versor::gpu
