// The minimal embedding: an application with its own window, Vulkan instance and device hands
// them to Versor, which draws a glTF file into the application's swapchain images.
//   versor-embed-window MODEL.gltf [--frames N]     (N frames, then quit; default: until closed)
#include <vulkan/vulkan.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "versor/error.h"
#include "versor/gpu/presenter.h"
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
      // Versor's presenter on the application's surface (which stays the application's): the
      // swapchain, two frames in flight (Versor's default, RendererOptions::frames_in_flight)
      // with their command buffers, semaphores and fences, recreated when the window's size
      // changes.
      versor::gpu::Presenter presenter(
          renderer.context(), surface,
          [window] {
            int w = 0, h = 0;
            glfwGetFramebufferSize(window, &w, &h);
            return VkExtent2D{uint32_t(w > 0 ? w : 0), uint32_t(h > 0 ? h : 0)};
          },
          renderer.options().frames_in_flight, /*owns_surface=*/false);
      glfwSetWindowUserPointer(window, &presenter);
      glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) {
        static_cast<versor::gpu::Presenter*>(glfwGetWindowUserPointer(w))->resized();
      });
      const double start = glfwGetTime();
      long frame = 0;
      while (!glfwWindowShouldClose(window) && frame != frames) {
        glfwPollEvents();
        // What record() asks: frame k begins after frame k - 2 has finished (the presenter
        // waits for its fence).
        const std::optional<versor::gpu::PresentedFrame> presented = presenter.begin_frame();
        if (!presented) {
          if (presenter.minimised()) glfwWaitEvents();
          continue;
        }
        if (!renderer.scene().animations.empty()) renderer.pose(0, float(glfwGetTime() - start));
        renderer.record(presented->cmd,
                        versor::TargetImage{presented->image, presented->view, presented->format,
                                            presented->extent, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                                            presenter.swapchain().transfer_src()});
        presenter.end_frame(*presented);
        ++frame;
      }
      presenter.wait_for_frames();
      std::printf("rendered %ld frames of %s in an application's window\n", frame, argv[1]);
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
