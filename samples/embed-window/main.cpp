// The minimal embedding: an application with its own window, Vulkan instance and device hands
// them to Versor, which draws a glTF file into the application's swapchain images.
//   versor-embed-window MODEL.gltf [--frames N]     (N frames, then quit; default: until closed)
#include <vulkan/vulkan.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "versor/error.h"
#include "versor/gpu/swapchain.h"
#include "versor/gpu/vk_check.h"
#include "versor/renderer.h"

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0) {
    std::printf("usage: versor-embed-window MODEL.gltf|.glb|.vsr [--frames N]\n");
    return argc < 2 ? 1 : 0;
  }
  const long frames = argc > 3 && std::strcmp(argv[2], "--frames") == 0 ? std::atol(argv[3]) : -1;
  if (!glfwInit()) return std::fprintf(stderr, "no display\n"), 2;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* window = glfwCreateWindow(960, 540, "Versor, embedded", nullptr, nullptr);
  VkInstance instance = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  int status = 0;
  try {
    // --- The application's own Vulkan objects (Versor destroys none of them). ---
    uint32_t count = 0;
    const char** glfw_extensions = glfwGetRequiredInstanceExtensions(&count);
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    instance_info.pApplicationInfo = &app;
    instance_info.enabledExtensionCount = count;
    instance_info.ppEnabledExtensionNames = glfw_extensions;
    VK_CHECK(vkCreateInstance(&instance_info, nullptr, &instance), "creating the instance");
    VK_CHECK(glfwCreateWindowSurface(instance, window, nullptr, &surface), "creating a surface");
    vkEnumeratePhysicalDevices(instance, &count, nullptr);
    std::vector<VkPhysicalDevice> gpus(count);
    vkEnumeratePhysicalDevices(instance, &count, gpus.data());
    if (gpus.empty()) throw versor::Error("no Vulkan device");
    VkPhysicalDevice gpu = gpus[0];  // a real application would choose
    uint32_t family = 0;             // assumed to do graphics, compute and present
    VkBool32 present = VK_FALSE;
    vkGetPhysicalDeviceSurfaceSupportKHR(gpu, family, surface, &present);
    if (!present) throw versor::Error("queue family 0 cannot present to the window");
    // What Versor needs enabled (versor/gpu/context.h, ExternalDevice).
    VkPhysicalDeviceVulkan13Features features13{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    features13.dynamicRendering = features13.synchronization2 = features13.maintenance4 = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
    const char* device_extensions[] = {VK_KHR_SWAPCHAIN_EXTENSION_NAME,
                                       VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue_info.queueFamilyIndex = family;
    queue_info.queueCount = 1;
    queue_info.pQueuePriorities = &priority;
    VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
    device_info.queueCreateInfoCount = 1;
    device_info.pQueueCreateInfos = &queue_info;
    device_info.enabledExtensionCount = 2;
    device_info.ppEnabledExtensionNames = device_extensions;
    VK_CHECK(vkCreateDevice(gpu, &device_info, nullptr, &device), "creating the device");
    VkQueue queue = VK_NULL_HANDLE;
    vkGetDeviceQueue(device, family, 0, &queue);

    {
      // --- Versor on the application's device. ---
      versor::Renderer renderer(versor::gpu::ExternalDevice{instance, gpu, device, queue, family});
      renderer.load_scene(argv[1]);
      int w = 0, h = 0;
      glfwGetFramebufferSize(window, &w, &h);
      versor::gpu::Swapchain swapchain(renderer.context(), surface, {uint32_t(w), uint32_t(h)},
                                       /*owns_surface=*/false);

      // Two frames in flight, Versor's default (RendererOptions::frames_in_flight): each has its
      // command buffer, acquire semaphore and fence; present waits on one semaphore per image.
      constexpr int kFrames = 2;
      VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
      pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
      pool_info.queueFamilyIndex = family;
      VkCommandPool pool;
      VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &pool), "creating a command pool");
      VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
      alloc.commandPool = pool;
      alloc.commandBufferCount = kFrames;
      VkCommandBuffer cmds[kFrames];
      VK_CHECK(vkAllocateCommandBuffers(device, &alloc, cmds), "allocating command buffers");
      VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
      VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
      fence_info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
      VkSemaphore acquired[kFrames];
      VkFence done[kFrames];
      for (int f = 0; f < kFrames; ++f) {
        vkCreateSemaphore(device, &semaphore_info, nullptr, &acquired[f]);
        vkCreateFence(device, &fence_info, nullptr, &done[f]);
      }
      std::vector<VkSemaphore> rendered(swapchain.image_count());
      for (VkSemaphore& r : rendered) vkCreateSemaphore(device, &semaphore_info, nullptr, &r);
      const double start = glfwGetTime();
      long frame = 0;
      for (; !glfwWindowShouldClose(window) && frame != frames; ++frame) {
        glfwPollEvents();
        const int f = int(frame % kFrames);
        // What record() asks: frame k waits for frame k - 2 to finish.
        vkWaitForFences(device, 1, &done[f], VK_TRUE, UINT64_MAX);
        uint32_t image = 0;
        if (!swapchain.acquire(acquired[f], image)) break;  // a real application would recreate
        vkResetFences(device, 1, &done[f]);
        if (!renderer.scene().animations.empty()) renderer.pose(0, float(glfwGetTime() - start));
        VkCommandBuffer cmd = cmds[f];
        vkResetCommandBuffer(cmd, 0);
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        vkBeginCommandBuffer(cmd, &begin);
        renderer.record(cmd, versor::TargetImage{swapchain.image(image), swapchain.view(image),
                                                 swapchain.format(), swapchain.extent(),
                                                 VK_IMAGE_LAYOUT_PRESENT_SRC_KHR});
        vkEndCommandBuffer(cmd);
        const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        submit.waitSemaphoreCount = 1;
        submit.pWaitSemaphores = &acquired[f];
        submit.pWaitDstStageMask = &wait_stage;  // what Renderer::record asks for
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cmd;
        submit.signalSemaphoreCount = 1;
        submit.pSignalSemaphores = &rendered[image];
        VK_CHECK(vkQueueSubmit(queue, 1, &submit, done[f]), "submitting a frame");
        swapchain.present(rendered[image], image);
      }
      vkDeviceWaitIdle(device);
      std::printf("rendered %ld frames of %s in an application's window\n", frame, argv[1]);
      for (int f = 0; f < kFrames; ++f) {
        vkDestroySemaphore(device, acquired[f], nullptr);
        vkDestroyFence(device, done[f], nullptr);
      }
      for (VkSemaphore r : rendered) vkDestroySemaphore(device, r, nullptr);
      vkDestroyCommandPool(device, pool, nullptr);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "versor-embed-window: %s\n", e.what());
    status = 2;
  }
  if (device) vkDestroyDevice(device, nullptr);
  if (surface) vkDestroySurfaceKHR(instance, surface, nullptr);
  if (instance) vkDestroyInstance(instance, nullptr);
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}
