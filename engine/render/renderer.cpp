#include "versor/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "versor/error.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/vk_check.h"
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
  if (!context_ || !context_->device() || !lost_.empty()) return;
  try {
    context_->wait_idle("before the Renderer goes");
  } catch (const Error&) {
    // A device lost now: nothing of Versor's will run again, so nothing needs waiting for.
  }
}

template <class Call>
auto Renderer::guarded(Call&& call) -> decltype(call()) {
  if (!lost_.empty()) throw Error(lost_);
  try {
    return call();
  } catch (const gpu::DeviceLost& e) {
    lost_ = std::string("the Vulkan device was lost (") + e.what() +
            "); this Renderer cannot draw any more: destroy it and make a new one";
    throw Error(lost_);
  }
}

void Renderer::load_scene(const std::filesystem::path& file, const SceneChoice& choice) {
  guarded([&] {
    ImportOptions options;
    options.decode_images = false;  // decoded once, on upload
    options.gltf_scene = choice.gltf_scene;
    Scene scene = load_scene_file(file, options);
    if (scene.instances.empty() && scene.points_and_lines.empty())
      throw Error(file.string() + ": the scene draws nothing");
    try {
      if (!scene.animations.empty()) pose_scene(scene, 0, 0.0f);
      if (choice.camera >= 0)
        use_scene_camera(scene, size_t(choice.camera));
      else
        use_default_view(scene);
      replace_scene(std::move(scene));
      emitters_.clear();  // they were on the old scene's instances
      furs_.clear();
    } catch (const gpu::DeviceLost&) {
      throw;
    } catch (const Error& e) {
      // Posing, framing and upload errors (an image that does not decode, bounds that cannot
      // be framed) name the file too.
      const std::string message = e.what();
      if (message.find(file.string()) != std::string::npos) throw;
      throw Error(file.string() + ": " + message);
    }
  });
}

void Renderer::set_scene(Scene scene) {
  guarded([&] {
    replace_scene(std::move(scene));
    emitters_.clear();  // they were on the old scene's instances
    furs_.clear();
  });
}

size_t Renderer::add_particles(uint32_t instance, const ParticleSettings& settings,
                               const vec3& color, float opacity) {
  return guarded([&] {
    if (!std::isfinite(color.r + color.g + color.b + opacity))
      throw Error("Renderer::add_particles: the colour and opacity must be finite numbers");
    // The current pose, which a skinned or morphed instance is baked from; no frame may still
    // read the per-frame data this rewrites.
    context_->wait_idle("before adding particles");
    gpu_scene_->update_frame(scene_, {64, 64}, options_.view);
    emitters_.push_back(Emitter{std::make_unique<render::SurfaceParticles>(
                                    *context_, *gpu_scene_, scene_, instance, settings),
                                color, opacity});
    return emitters_.size() - 1;
  });
}

void Renderer::advance_particles(float time) {
  guarded([&] {
    if (!std::isfinite(time))
      throw Error("Renderer::advance_particles: the time must be a finite number of seconds");
    for (Emitter& e : emitters_) e.time = std::max(e.time, time);
  });
}

const render::ParticlePass& Renderer::particle_pass_for(VkFormat format) {
  auto found = particle_passes_.find(format);
  if (found != particle_passes_.end()) return *found->second;
  auto pass = std::make_unique<render::ParticlePass>(*context_, format);
  return *particle_passes_.emplace(format, std::move(pass)).first->second;
}

size_t Renderer::add_fur(uint32_t instance, const FurSettings& settings,
                         const render::FurLook& look) {
  return guarded([&] {
    const float sum = look.root_color.r + look.root_color.g + look.root_color.b + look.tip_color.r +
                      look.tip_color.g + look.tip_color.b + look.specular + look.shininess;
    if (!std::isfinite(sum) || !(look.width > 0.0f) || !std::isfinite(look.width) ||
        !(look.tip_width >= 0.0f && look.tip_width <= 1.0f))
      throw Error(
          "Renderer::add_fur: the look needs finite colours, a positive width and a tip width "
          "of 0 to 1");
    // As add_particles: the current pose, with no frame still reading the per-frame data.
    context_->wait_idle("before adding fur");
    gpu_scene_->update_frame(scene_, {64, 64}, options_.view);
    furs_.push_back(Fur{
        std::make_unique<render::SurfaceFur>(*context_, *gpu_scene_, scene_, instance, settings),
        look});
    return furs_.size() - 1;
  });
}

void Renderer::advance_fur(float time) {
  guarded([&] {
    if (!std::isfinite(time))
      throw Error("Renderer::advance_fur: the time must be a finite number of seconds");
    for (Fur& f : furs_) f.time = std::max(f.time, time);
  });
}

const render::FurPass& Renderer::fur_pass_for(VkFormat format) {
  auto found = fur_passes_.find(format);
  if (found != fur_passes_.end()) return *found->second;
  auto pass = std::make_unique<render::FurPass>(*context_, format);
  return *fur_passes_.emplace(format, std::move(pass)).first->second;
}

void Renderer::record_surface_steps(VkCommandBuffer cmd) {
  for (Emitter& e : emitters_) e.particles->record_until(cmd, e.time);
  for (Fur& f : furs_) f.fur->record_until(cmd, f.time);
}

render::Overlay Renderer::surface_overlay(VkFormat format) {
  render::Overlay overlay;
  if (emitters_.empty() && furs_.empty()) return overlay;
  const render::ParticlePass* particles = emitters_.empty() ? nullptr : &particle_pass_for(format);
  const render::FurPass* fur = furs_.empty() ? nullptr : &fur_pass_for(format);
  overlay.draw = [this, particles, fur](VkCommandBuffer cmd, VkExtent2D extent) {
    for (const Fur& f : furs_) fur->record(cmd, *gpu_scene_, *f.fur, f.look, extent);
    for (const Emitter& e : emitters_)
      particles->record(cmd, *gpu_scene_, *e.particles, e.color, e.opacity, extent);
  };
  if (fur)
    overlay.cast = [this, fur](VkCommandBuffer cmd, uint32_t view) {
      for (const Fur& f : furs_) fur->record_shadow(cmd, *gpu_scene_, *f.fur, f.look, view);
    };
  return overlay;
}

void Renderer::replace_scene(Scene scene) {
  validate(scene);
  // The new scene goes up while the old one stays: a failure leaves everything as it was. The
  // copy kept for undoing a later failed change is made before anything is swapped too.
  if (!environment_) {
    environment_ = options_.environment.empty()
                       ? render::Environment::sky(*context_)
                       : std::make_shared<const render::Environment>(
                             *context_, load_hdr_environment(options_.environment));
  }
  auto uploaded = std::make_unique<render::GpuScene>(
      *context_, scene, environment_,
      render::GpuSceneOptions{options_.vertex_format, options_.tangents == render::TangentPath::tbn,
                              options_.shadows, options_.frames_in_flight});
  Scene copy = scene;
  context_->wait_idle("with the previous scene");  // frames in flight may still read it
  gpu_scene_ = std::move(uploaded);
  drawn_ = std::move(copy);
  scene_ = std::move(scene);
}

void Renderer::scene_changed() {
  guarded([&] {
    try {
      replace_scene(scene_);
    } catch (const Error&) {
      // Back to the scene that is drawn, keeping what changed without needing an upload (the
      // camera, lights, node and instance placements, a pose), so that the next frame is the
      // last one drawn. Where those edits are what does not validate, the nodes go back too,
      // then the lights, then everything.
      Scene restored;
      for (int keep = 3; keep >= 0; --keep) {
        restored = drawn_;
        if (keep >= 1) {
          restored.cameras = scene_.cameras;
          restored.camera = scene_.camera;
          restored.light = scene_.light;
          restored.ambient = scene_.ambient;
          if (restored.instances.size() == scene_.instances.size()) {
            for (size_t i = 0; i < restored.instances.size(); ++i)
              restored.instances[i].node_to_world = scene_.instances[i].node_to_world;
          }
        }
        if (keep >= 2) restored.lights = scene_.lights;
        if (keep >= 3) restored.nodes = scene_.nodes;
        try {
          validate(restored);
          break;
        } catch (const Error&) {
        }
      }
      scene_ = std::move(restored);
      throw;
    }
  });
}

int32_t Renderer::add_node(const std::string& name, const Spatial& local, int32_t parent) {
  return guarded([&] {
    if (parent < -1 || parent >= int32_t(scene_.nodes.size()))
      throw Error("add_node '" + name + "': parent " + std::to_string(parent) + " does not exist");
    if (!(local.scale > 0.0f) || !std::isfinite(local.scale) ||
        !std::isfinite(glm::length(local.position)) ||
        !(std::abs(glm::length(local.rotation) - 1.0f) < 1e-3f))
      throw Error("add_node '" + name +
                  "': the spatial needs a unit rotation, a finite position and a positive scale");
    Node node;
    node.name = name;
    node.parent = parent;
    node.local = local;
    node.rest = NodeTransform{local.position, local.rotation, vec3(local.scale)};
    node.pose = node.rest;
    node.world = parent >= 0 ? combine(scene_.nodes[size_t(parent)].world, local) : local;
    node.mirrored = parent >= 0 && scene_.nodes[size_t(parent)].mirrored;
    scene_.nodes.push_back(node);
    return int32_t(scene_.nodes.size() - 1);
  });
}

size_t Renderer::add_light(PunctualLight light, int32_t node) {
  return guarded([&] {
    if (node < -1 || node >= int32_t(scene_.nodes.size()))
      throw Error("add_light '" + light.name + "': node " + std::to_string(node) +
                  " does not exist");
    light.node = node;
    if (node >= 0) {
      const Spatial& w = scene_.nodes[size_t(node)].world;
      light.position = w.position;
      light.direction = w.apply_direction(vec3(0, 0, -1));
    }
    Scene probe;  // the light checked alone, before the scene changes
    probe.name = scene_.name;
    probe.lights = {light};
    probe.lights.back().node = -1;
    validate(probe);
    scene_.lights.push_back(light);
    return scene_.lights.size() - 1;
  });
}

void Renderer::pose(size_t animation, float time) {
  guarded([&] { pose_scene(scene_, animation, time); });
}

gpu::RgbaImage Renderer::render_image(VkExtent2D size) {
  return guarded([&] {
    // A size the device refuses changes nothing (the new targets are made before the old go).
    if (!offscreen_)
      offscreen_ = std::make_unique<render::OffscreenRenderer>(*context_, size);
    else
      offscreen_->resize(size);
    // Frames record() put in flight may still read the per-frame buffers written next.
    if (recorded_) context_->wait_idle("before rendering an image");
    recorded_ = false;
    gpu_scene_->begin_frame();
    if (!emitters_.empty() || !furs_.empty()) {
      // This frame's pose first: a skinned or morphed surface is baked from it before the steps.
      gpu_scene_->prepare(*context_, scene_, options_.tangents);
      gpu_scene_->update_frame(scene_, size, options_.view);
      gpu::submit_and_wait(*context_, "stepping the particles and fur",
                           [&](VkCommandBuffer cmd) { record_surface_steps(cmd); });
    }
    render::FrameTiming timing;
    gpu::RgbaImage image =
        offscreen_->render(*gpu_scene_, scene_, &timing, options_.tangents, options_.lighting,
                           surface_overlay(render::OffscreenRenderer::kColorFormat), options_.view);
    timing_ = std::move(timing);
    return image;
  });
}

render::ScenePasses& Renderer::passes_for(VkFormat format) {
  auto found = passes_.find(format);
  if (found != passes_.end()) return *found->second;
  auto passes = std::make_unique<render::ScenePasses>(*context_, format);
  return *passes_.emplace(format, std::move(passes)).first->second;
}

Renderer::SizedTargets& Renderer::targets_for(VkExtent2D extent) {
  if (!targets_ || targets_extent_.width != extent.width ||
      targets_extent_.height != extent.height) {
    auto t = std::make_unique<SizedTargets>();
    t->depth = gpu::Image(
        *context_,
        gpu::ImageDesc{extent, render::ScenePasses::kDepthFormat, render::GBuffer::kDepthUsage,
                       VK_IMAGE_ASPECT_DEPTH_BIT, VK_SAMPLE_COUNT_1_BIT, "renderer depth"});
    t->gbuffer = std::make_unique<render::GBuffer>(*context_, extent);
    t->pyramid = std::make_unique<render::DepthPyramid>(*context_, extent);
    targets_ = std::move(t);
    targets_extent_ = extent;
  }
  return *targets_;
}

void Renderer::record(VkCommandBuffer cmd, const TargetImage& target) {
  guarded([&] {
    if (!cmd || !target.image || !target.view || target.extent.width == 0 ||
        target.extent.height == 0)
      throw Error(
          "Renderer::record: a command buffer, the target image, its view and a non-zero size "
          "are needed");
    render::ScenePasses& passes = passes_for(target.format);
    SizedTargets& sized = targets_for(target.extent);
    gpu_scene_->prepare(*context_, scene_, options_.tangents);
    gpu_scene_->begin_frame();  // the set of per-frame buffers the oldest frame in flight used
    recorded_ = true;
    gpu_scene_->update_frame(scene_, target.extent, options_.view);
    const auto start = std::chrono::steady_clock::now();
    if (!timestamps_)
      timestamps_ = std::make_unique<gpu::Timestamps>(*context_, render::kMaxFramesInFlight);
    timestamps_->begin(cmd, gpu_scene_->frame_slot());  // reads that slot's last frame
    record_surface_steps(cmd);
    if (!emitters_.empty() || !furs_.empty()) timestamps_->mark(cmd, "particle and fur steps");
    passes.record(cmd, *gpu_scene_,
                  render::FrameTargets{target.image, target.view, target.final_layout,
                                       sized.depth.handle(), sized.depth.view(), target.extent,
                                       sized.gbuffer.get(), sized.pyramid.get()},
                  options_.tangents, options_.lighting, surface_overlay(target.format),
                  timestamps_.get());
    timing_.passes = timestamps_->last();
    timing_.gpu_ms = timestamps_->last_total_ms();
    timing_.cpu_ms = 0.0;  // the application submits and waits
    timing_.record_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  });
}

}  // namespace versor
