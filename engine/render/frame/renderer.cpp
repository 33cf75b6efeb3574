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
#include "versor/scene/material_variants.h"
#include "versor/scene/scene_file.h"

namespace versor {

namespace {

// What `passes` holds for colour format `format`, made on first use.
template <class Passes>
Passes& made_for_format(std::map<VkFormat, std::unique_ptr<Passes>>& passes, gpu::Context& context,
                        VkFormat format) {
  auto found = passes.find(format);
  if (found == passes.end())
    found = passes.emplace(format, std::make_unique<Passes>(context, format)).first;
  return *found->second;
}

// Moves each of `effects` (emitters, furs) on to `time` (never back); `call` names the call.
template <class Effect>
void advance_to(float time, std::vector<Effect>& effects, const char* call) {
  if (!std::isfinite(time))
    throw Error(std::string(call) + ": the time must be a finite number of seconds");
  for (Effect& e : effects) e.time = std::max(e.time, time);
}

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

Renderer::Renderer(const RendererOptions& options, Scene scene)
    : options_(options), context_(std::make_unique<gpu::Context>(context_options(options))) {
  set_scene(std::move(scene));
}

Renderer::~Renderer() {
  if (!context_ || !context_->device() || !lost_.empty()) {
    retired_.release_all();
    return;
  }
  try {
    context_->wait_idle("before the Renderer goes");
  } catch (const Error&) {
    // A device lost now: nothing of Versor's will run again, so nothing needs waiting for.
  }
  retired_.release_all();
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
      retire_surface_effects();  // they were on the old scene's instances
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
    retire_surface_effects();  // they were on the old scene's instances
  });
}

void Renderer::retire_surface_effects() {
  for (Emitter& e : emitters_) retire(std::move(e.particles));
  for (Fur& f : furs_) retire(std::move(f.fur));
  for (Frames& f : surface_frames_) retire(std::move(f.baked));
  emitters_.clear();
  furs_.clear();
  surface_frames_.clear();
}

size_t Renderer::add_surface_frames(uint32_t instance, const SurfaceFramesLook& look) {
  return guarded([&] {
    if (instance >= scene_.instances.size())
      throw Error("Renderer::add_surface_frames: the scene has " +
                  std::to_string(scene_.instances.size()) + " instances; there is no instance " +
                  std::to_string(instance));
    const Mesh& mesh = scene_.meshes[scene_.instances[instance].mesh];
    if (mesh.uv_sets[0].empty() || look.bake_size == 0 || look.texel_step == 0 ||
        !(look.length > 0.0f) || !std::isfinite(look.length))
      throw Error("Renderer::add_surface_frames: instance " + std::to_string(instance) +
                  " needs TEXCOORD_0, and the look a bake size, a step and a positive length");
    if (!baker_) baker_ = std::make_unique<render::SurfaceBaker>(*context_);
    auto baked = std::make_unique<render::BakedSurface>(baker_->bake(
        *gpu_scene_, instance, {look.bake_size, look.bake_size}, render::uv_bounds(mesh)));
    surface_frames_.push_back(Frames{std::move(baked), look});
    return surface_frames_.size() - 1;
  });
}

const render::SurfaceFramesPass& Renderer::frames_pass_for(VkFormat format) {
  return made_for_format(frames_passes_, *context_, format);
}

void Renderer::set_environment(const std::filesystem::path& file) {
  guarded([&] {
    std::shared_ptr<const render::Environment> lit =
        file.empty()
            ? render::Environment::sky(*context_)
            : std::make_shared<const render::Environment>(*context_, load_hdr_environment(file));
    options_.environment = file;
    environment_ = lit;
    retire(gpu_scene_->set_environment(std::move(lit)));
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
    gpu_scene_->write_pose(scene_);
    emitters_.push_back(Emitter{std::make_unique<render::SurfaceParticles>(
                                    *context_, *gpu_scene_, scene_, instance, settings),
                                color, opacity});
    return emitters_.size() - 1;
  });
}

void Renderer::advance_particles(float time) {
  guarded([&] { advance_to(time, emitters_, "Renderer::advance_particles"); });
}

const render::ParticlePass& Renderer::particle_pass_for(VkFormat format) {
  return made_for_format(particle_passes_, *context_, format);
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
    gpu_scene_->write_pose(scene_);
    furs_.push_back(Fur{
        std::make_unique<render::SurfaceFur>(*context_, *gpu_scene_, scene_, instance, settings),
        look});
    return furs_.size() - 1;
  });
}

void Renderer::advance_fur(float time) {
  guarded([&] { advance_to(time, furs_, "Renderer::advance_fur"); });
}

const render::FurPass& Renderer::fur_pass_for(VkFormat format) {
  return made_for_format(fur_passes_, *context_, format);
}

void Renderer::record_surface_steps(VkCommandBuffer cmd) {
  for (Emitter& e : emitters_) e.particles->record_until(cmd, e.time);
  for (Fur& f : furs_) f.fur->record_until(cmd, f.time);
}

render::Overlay Renderer::overlay_for(VkFormat format, const render::Overlay& application) {
  render::Overlay overlay;
  if (options_.surface_effects && !surface_frames_.empty()) {
    const render::SurfaceFramesPass* pass = &frames_pass_for(format);
    overlay.add("surface frames", [this, pass](VkCommandBuffer cmd, VkExtent2D extent) {
      for (const Frames& f : surface_frames_)
        pass->record(cmd, *gpu_scene_, *f.baked, f.look.texel_step, f.look.length, extent);
    });
  }
  if (options_.surface_effects && has_surface_effects()) {
    const render::ParticlePass* particles =
        emitters_.empty() ? nullptr : &particle_pass_for(format);
    const render::FurPass* fur = furs_.empty() ? nullptr : &fur_pass_for(format);
    overlay.add("particles and fur",
                [this, particles, fur](VkCommandBuffer cmd, VkExtent2D extent) {
                  for (const Fur& f : furs_) fur->record(cmd, *gpu_scene_, *f.fur, f.look, extent);
                  for (const Emitter& e : emitters_)
                    particles->record(cmd, *gpu_scene_, *e.particles, e.color, e.opacity, extent);
                });
    if (fur)
      overlay.cast = [this, fur](VkCommandBuffer cmd, uint32_t view) {
        for (const Fur& f : furs_) fur->record_shadow(cmd, *gpu_scene_, *f.fur, f.look, view);
      };
  }
  for (const render::OverlayLayer& layer : application.layers) overlay.layers.push_back(layer);
  if (application.cast) {
    auto own = overlay.cast;
    overlay.cast = [own, theirs = application.cast](VkCommandBuffer cmd, uint32_t view) {
      if (own) own(cmd, view);
      theirs(cmd, view);
    };
  }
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
  retire(std::move(gpu_scene_));  // frames in flight may still read it
  gpu_scene_ = std::move(uploaded);
  drawn_ = std::move(copy);
  scene_ = std::move(scene);
}

int32_t Renderer::variant() const { return current_variant(scene_); }

void Renderer::select_variant(int32_t index) {
  Scene selected = scene_;
  versor::select_variant(selected, index);  // throws before anything changes
  scene_ = std::move(selected);
  scene_changed();
}

void Renderer::select_variant(const std::string& choice) { select_variant(find_variant(scene_, choice)); }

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
    retired_.release_all();  // no frame is in flight now
    gpu_scene_->begin_frame();
    render::FrameTiming steps;  // timed as record() times them in its frame
    if (has_surface_effects()) {
      // This frame's pose first: a skinned or morphed surface is baked from it before the steps.
      (void)gpu_scene_->prepare(*context_, scene_, options_.tangents);  // no frame in flight
      gpu_scene_->write_pose(scene_);
      if (!step_timestamps_) step_timestamps_ = std::make_unique<gpu::Timestamps>(*context_, 1);
      const auto start = std::chrono::steady_clock::now();
      gpu::submit_and_wait(*context_, "stepping the particles and fur", [&](VkCommandBuffer cmd) {
        step_timestamps_->begin(cmd, 0);
        record_surface_steps(cmd);
        step_timestamps_->mark(cmd, kSurfaceStepsSpan);
      });
      step_timestamps_->read(0);
      steps.cpu_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      steps.gpu_ms = step_timestamps_->last_total_ms();
      steps.passes = step_timestamps_->last();
    }
    render::FrameTiming timing;
    gpu::RgbaImage image =
        offscreen_->render(*gpu_scene_, scene_, &timing, options_.tangents, options_.lighting,
                           overlay_for(render::OffscreenRenderer::kColorFormat, {}), options_.view);
    timing.cpu_ms += steps.cpu_ms;
    timing.gpu_ms += steps.gpu_ms;
    timing.passes.insert(timing.passes.begin(), steps.passes.begin(), steps.passes.end());
    timing_ = std::move(timing);
    return image;
  });
}

render::ScenePasses& Renderer::passes_for(VkFormat format) {
  return made_for_format(passes_, *context_, format);
}

render::RenderTargets& Renderer::targets_for(VkExtent2D extent) {
  if (!targets_ || targets_->extent().width != extent.width ||
      targets_->extent().height != extent.height) {
    auto fresh = std::make_unique<render::RenderTargets>(*context_, extent);  // before the old go
    retire(std::move(targets_));  // earlier frames in flight may still draw into them
    targets_ = std::move(fresh);
  }
  return *targets_;
}

void Renderer::record(VkCommandBuffer cmd, const TargetImage& target,
                      const render::Overlay& application) {
  guarded([&] {
    if (!cmd || !target.image || !target.view || target.extent.width == 0 ||
        target.extent.height == 0)
      throw Error(
          "Renderer::record: a command buffer, the target image, its view and a non-zero size "
          "are needed");
    // The application waited for frame k - frames_in_flight before recording frame k.
    const uint64_t in_flight = gpu_scene_->frames_in_flight();
    if (frames_recorded_ >= in_flight) retired_.release_finished(frames_recorded_ - in_flight);
    render::ScenePasses& passes = passes_for(target.format);
    render::RenderTargets& sized = targets_for(target.extent);
    // The reference streams, the first time the TBN pipeline draws: what they replace may still
    // be read by frames in flight.
    std::vector<render::GpuMesh> replaced =
        gpu_scene_->prepare(*context_, scene_, options_.tangents);
    if (!replaced.empty())
      retire(std::make_unique<std::vector<render::GpuMesh>>(std::move(replaced)));
    gpu_scene_->begin_frame();  // the set of per-frame buffers the oldest frame in flight used
    recorded_ = true;
    gpu_scene_->update_frame(scene_, target.extent, options_.view);
    const auto start = std::chrono::steady_clock::now();
    if (!timestamps_)
      timestamps_ = std::make_unique<gpu::Timestamps>(*context_, render::kMaxFramesInFlight);
    timestamps_->begin(cmd, gpu_scene_->frame_slot());  // reads that slot's last frame
    record_surface_steps(cmd);
    if (has_surface_effects()) timestamps_->mark(cmd, kSurfaceStepsSpan);
    passes.record(cmd, *gpu_scene_,
                  sized.frame(target.image, target.view, target.final_layout,
                              target.readable && gpu_scene_->has_transmission()),
                  options_.tangents, options_.lighting, overlay_for(target.format, application),
                  timestamps_.get());
    ++frames_recorded_;
    timing_.passes = timestamps_->last();
    timing_.gpu_ms = timestamps_->last_total_ms();
    timing_.cpu_ms = 0.0;  // the application submits and waits
    timing_.record_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  });
}

}  // namespace versor
