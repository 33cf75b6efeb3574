#include "versor/renderer.h"

#include "versor/error.h"
#include "versor/scene/animation.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/framing.h"
#include "versor/scene/scene_file.h"

namespace versor {

namespace {

gpu::ContextOptions context_options(const RendererOptions& o) {
  gpu::ContextOptions c;
  c.device = o.device;
  c.validation = o.validation;
  c.instance_extensions = o.instance_extensions;
  if (o.presentation) c.device_extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  return c;
}

}  // namespace

Renderer::Renderer(const RendererOptions& options)
    : options_(options), context_(std::make_unique<gpu::Context>(context_options(options))) {
  set_scene(make_default_scene());
}

Renderer::Renderer(const gpu::ExternalDevice& device, const RendererOptions& options)
    : options_(options), context_(std::make_unique<gpu::Context>(device)) {
  set_scene(make_default_scene());
}

Renderer::~Renderer() {
  if (context_ && context_->device()) vkQueueWaitIdle(context_->queue());
}

void Renderer::load_scene(const std::filesystem::path& file) {
  ImportOptions options;
  options.decode_images = false;  // decoded once, on upload
  Scene scene = load_scene_file(file, options);
  if (scene.instances.empty()) throw Error(file.string() + ": the scene draws nothing");
  if (!scene.animations.empty()) pose_scene(scene, 0, 0.0f);
  use_default_view(scene);
  set_scene(std::move(scene));
}

void Renderer::set_scene(Scene scene) {
  validate(scene);
  vkQueueWaitIdle(context_->queue());
  gpu_scene_.reset();
  scene_ = std::move(scene);
  gpu_scene_ = std::make_unique<render::GpuScene>(*context_, scene_);
}

void Renderer::scene_changed() {
  set_scene(std::move(scene_));
}

int32_t Renderer::add_node(const std::string& name, const Spatial& local, int32_t parent) {
  if (parent < -1 || parent >= int32_t(scene_.nodes.size()))
    throw Error("add_node '" + name + "': parent " + std::to_string(parent) + " does not exist");
  Node node;
  node.name = name;
  node.parent = parent;
  node.local = local;
  node.rest = NodeTransform{local.position, local.rotation, vec3(local.scale)};
  node.pose = node.rest;
  scene_.nodes.push_back(node);
  update_world(scene_);
  return int32_t(scene_.nodes.size() - 1);
}

size_t Renderer::add_light(PunctualLight light, int32_t node) {
  if (node < -1 || node >= int32_t(scene_.nodes.size()))
    throw Error("add_light '" + light.name + "': node " + std::to_string(node) + " does not exist");
  light.node = node;
  scene_.lights.push_back(light);
  if (node >= 0) update_world(scene_);
  return scene_.lights.size() - 1;
}

void Renderer::pose(size_t animation, float time) {
  pose_scene(scene_, animation, time);
}

gpu::RgbaImage Renderer::render_image(VkExtent2D size) {
  if (!offscreen_ || offscreen_->extent().width != size.width ||
      offscreen_->extent().height != size.height) {
    offscreen_.reset();
    offscreen_ = std::make_unique<render::OffscreenRenderer>(*context_, size);
  }
  return offscreen_->render(*gpu_scene_, scene_, nullptr, options_.frame, options_.lighting);
}

render::ScenePasses& Renderer::passes_for(VkFormat format) {
  auto& passes = passes_[format];
  if (!passes) passes = std::make_unique<render::ScenePasses>(*context_, format);
  return *passes;
}

Renderer::SizedTargets& Renderer::targets_for(VkExtent2D extent) {
  if (!targets_ || targets_extent_.width != extent.width ||
      targets_extent_.height != extent.height) {
    targets_.reset();
    auto t = std::make_unique<SizedTargets>();
    t->depth = gpu::Image(
        *context_,
        gpu::ImageDesc{extent, render::ScenePasses::kDepthFormat, render::GBuffer::kDepthUsage,
                       VK_IMAGE_ASPECT_DEPTH_BIT, VK_SAMPLE_COUNT_1_BIT, "renderer depth"});
    t->gbuffer = std::make_unique<render::GBuffer>(*context_, extent);
    targets_ = std::move(t);
    targets_extent_ = extent;
  }
  return *targets_;
}

void Renderer::record(VkCommandBuffer cmd, const TargetImage& target) {
  if (!target.image || !target.view || target.extent.width == 0 || target.extent.height == 0)
    throw Error("Renderer::record: the target image, its view and a non-zero size are needed");
  render::ScenePasses& passes = passes_for(target.format);
  SizedTargets& sized = targets_for(target.extent);
  gpu_scene_->update_frame(scene_, target.extent);
  passes.record(
      cmd, *gpu_scene_,
      render::FrameTargets{target.image, target.view, target.final_layout, sized.depth.handle(),
                           sized.depth.view(), target.extent, sized.gbuffer.get()},
      options_.frame, options_.lighting);
}

}  // namespace versor
