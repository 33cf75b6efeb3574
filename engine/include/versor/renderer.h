// Versor's embedding API: one object that holds a device context, a scene (as data and on the
// GPU) and the passes, and renders the scene headless to pixels or into the application's own
// images. The lower-level pieces it is built from (gpu::Context, render::GpuScene,
// render::ScenePasses, ...) stay public for programs that want more control.
//
// Error policy, the same everywhere in Versor: a function that cannot do what it is asked throws
// versor::Error (versor/error.h) whose message names the file or object and the problem (a
// missing file, a malformed glTF, an unsupported device, an index out of range). Versor throws
// nothing else on bad input and never logs-and-continues into a wrong picture. Preconditions
// stated below are the caller's to keep (checked by asserts in debug builds where cheap).
//
// The strong guarantee: when a Renderer call throws versor::Error, the Renderer draws exactly
// what it drew before the call, to the byte. That holds for load_scene, set_scene,
// scene_changed, add_node, add_light, pose, render_image and record, for bad files and bad
// edits, sizes the device cannot make, and for the device running out of memory (a new scene is
// uploaded while the old one stays, so a failed upload costs nothing but the attempt; memory for
// both is needed for the moment of the swap). The one exception is a lost device: then every
// later call throws the same versor::Error saying so, at once (no hang), and the Renderer is only
// good for destruction.
//
// Threads: a Renderer is used from one thread at a time (it is not internally synchronized);
// different Renderers may be used from different threads at once, each with its own Context or
// sharing an application's device. Versor submits its uploads and headless frames on the queue
// of its Context (a replaced scene is kept until the frames using it finish); Vulkan lets one
// thread at a time use a queue, so an application that uses the same queue on other threads
// while a Versor call runs must give Versor its queue lock (gpu::ExternalDevice::queue_mutex),
// which Versor holds for each of its queue calls. record() only records: submitting the command
// buffer is the application's.
#pragma once

#include <vulkan/vulkan.h>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "versor/gpu/context.h"
#include "versor/gpu/image.h"
#include "versor/gpu/image_file.h"
#include "versor/gpu/retire_queue.h"
#include "versor/render/effects/fur_pass.h"
#include "versor/render/resources/gbuffer.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/render/effects/particle_pass.h"
#include "versor/render/frame/render_paths.h"
#include "versor/render/resources/render_targets.h"
#include "versor/render/frame/scene_passes.h"
#include "versor/render/effects/surface_bake.h"
#include "versor/render/effects/surface_frames_pass.h"
#include "versor/render/effects/surface_fur.h"
#include "versor/render/effects/surface_particles.h"
#include "versor/scene/material_variants.h"
#include "versor/scene/scene.h"
#include "versor/version.h"

namespace versor {

struct RendererOptions {
  // Only for a Renderer that makes its own device: as gpu::ContextOptions.
  std::string device;       // "lavapipe", "gpu", an index or part of a name; empty: VERSOR_DEVICE
  bool validation = false;  // the Khronos validation layer (also VERSOR_VALIDATION=1)
  // For presenting to a window: the instance extensions the window system needs (e.g. from
  // glfwGetRequiredInstanceExtensions) and VK_KHR_swapchain on the device. Then make a
  // gpu::Swapchain on renderer.context() with the window's surface and record() into its images.
  std::vector<std::string> instance_extensions;
  bool presentation = false;
  // How frames are drawn (all switchable at any time).
  render::TangentPath tangents = render::TangentPath::quat;       // or the TBN reference pipeline
  render::LightingPath lighting = render::LightingPath::forward;  // or deferred
  // Whether the particles, fur and surface frames added (add_particles, add_fur,
  // add_surface_frames) are drawn over the frames, the fur cast into the shadow maps too; false:
  // frames of the scene alone, e.g. to compare against. Their simulations still run to the times
  // advance_particles and advance_fur ask for.
  bool surface_effects = true;
  // What the quaternion pipeline draws meshes from: the compact vertex stream (16 bytes per
  // vertex with one UV set) or float streams (48), for comparison. Read when a scene is loaded
  // or set (changing it takes effect with the next load_scene, set_scene or scene_changed).
  render::VertexFormat vertex_format = render::VertexFormat::compact;
  // How many frames record() may have on the GPU at once (1 to render::kMaxFramesInFlight): the
  // per-frame data (nodes, bones, camera, lights, shadow views) is kept in that many sets, used
  // in turn. Read when a scene is loaded or set.
  uint32_t frames_in_flight = 2;
  // Shadows: the atlas, its budget and filtering, read when a scene is loaded or set (enabled
  // empty: on unless VERSOR_SHADOWS=off). Per frame, view.shadows switches them; per light,
  // PunctualLight::casts_shadows (DirectionalLight::casts_shadows for the default rig).
  ShadowSettings shadows;
  // The shading model (empty: the scene's own, Scene::shading: pbr for glTF files, Phong for the
  // built-in scenes), whether the environment lights the scene and shows as the background.
  render::ViewOptions view;
  // The environment (an equirectangular Radiance .hdr file) that lights metallic-roughness
  // materials; empty: the built-in procedural sky. Read and prefiltered with the first scene.
  std::filesystem::path environment;
};

// How add_surface_frames draws an instance's tangent frames.
struct SurfaceFramesLook {
  uint32_t bake_size = 256;  // the bake's texels on a side
  uint32_t texel_step = 16;  // a frame every N texels
  float length = 0.12f;      // each stick's length in world units
};

// Which part of a file load_scene shows.
struct SceneChoice {
  int gltf_scene = -1;  // the glTF file's scene N; -1: its default scene, else its first
  int camera = -1;      // view through the file's camera N; -1: its first, else frame the scene
};

// The application's image a frame is recorded into (see Renderer::record).
struct TargetImage {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;  // a 2D colour view of mip 0, layer 0
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{0, 0};
  // The layout the image is left in, e.g. PRESENT_SRC_KHR for a swapchain image or
  // SHADER_READ_ONLY_OPTIMAL / TRANSFER_SRC_OPTIMAL for an image the application uses next.
  VkImageLayout final_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  // The image has TRANSFER_SRC usage. Transmissive materials (KHR_materials_transmission) read
  // the opaque scene back from it before they are drawn; record() refuses a scene that has them
  // when the image cannot be read.
  bool readable = false;
};

class Renderer {
 public:
  // On its own Vulkan instance and device. Throws versor::Error when no device can do what Versor
  // needs (Vulkan 1.3 with dynamic rendering, synchronization2, maintenance4, push descriptors).
  explicit Renderer(const RendererOptions& options = {});
  // On the application's device (see gpu::ExternalDevice for what it must have enabled). Versor
  // records and submits on the given queue and destroys none of the application's objects.
  explicit Renderer(const gpu::ExternalDevice& device, const RendererOptions& options = {});
  // On its own device, showing `scene` from the start (as set_scene, without the default scene
  // being uploaded first).
  Renderer(const RendererOptions& options, Scene scene);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Replaces the scene with a glTF (.gltf, .glb) or .vsr file's, viewed through its first camera
  // or framed from its bounds (or the scene and camera `choice` names), posed at the start of its
  // first animation if it has one. The old scene is kept until the frames that use it have
  // finished (see record), not waited for. Throws
  // versor::Error naming the file and the problem (a scene or camera it does not have, too);
  // the previous scene stays.
  void load_scene(const std::filesystem::path& file, const SceneChoice& choice = {});
  // Replaces the scene with `scene` (validated, see validate(const Scene&), and uploaded first: on
  // versor::Error, naming the problem, the previous scene stays).
  void set_scene(Scene scene);

  // The scene as data. Moving things needs nothing more: change a node's local spatial
  // (Scene::nodes[i].local, then update_world(scene())), an instance's node_to_world, the camera
  // (scene().camera.camera_to_world) or a light (scene().lights), and the next frame shows it.
  // Adding or removing meshes, materials, textures or instances changes GPU data: call
  // scene_changed() afterwards (it validates and re-uploads; the old upload is retired); until
  // then render_image and record refuse a scene whose instances, skins or joints no longer match
  // what was uploaded. When the changed scene does not validate or upload, scene_changed throws
  // and scene() is back to the scene last drawn: the uploaded data as it was (Versor keeps a copy
  // for this) with the changes that need no upload kept (camera, lights, nodes, instance
  // placements), unless those are what does not validate (then they go back too).
  Scene& scene() { return scene_; }
  const Scene& scene() const { return scene_; }
  void scene_changed();

  // KHR_materials_variants: the scene's variant names, and the one drawn (kNoVariant, -1: the
  // file's own materials). select_variant shows variant `index` (kNoVariant: the file's own) or
  // the variant `choice` names (its name, or its index as text) from the next frame on, through
  // scene_changed(). Throws versor::Error naming the scene and the variants it has when there is
  // no such variant; the scene stays as it was.
  const std::vector<std::string>& variants() const { return scene_.variants; }
  int32_t variant() const;
  void select_variant(int32_t index);
  void select_variant(const std::string& choice);

  // Adds a node (for a light, a camera or instances to hang on it) and returns its index, with its
  // world spatial. Throws versor::Error for a parent out of range or a spatial that is not one
  // (non-unit rotation, non-finite position, scale not positive).
  int32_t add_node(const std::string& name, const Spatial& local, int32_t parent = -1);
  // Adds a punctual light attached to `node` (-1: placed by light.position / direction in world
  // space) and returns its index. Takes effect at the next frame; no re-upload. Throws
  // versor::Error for a node out of range or a light with numbers that are not finite.
  size_t add_light(PunctualLight light, int32_t node = -1);

  // Poses the scene `time` seconds into animation `index`, looping (see pose_scene). Throws
  // versor::Error, changing nothing, when there is no such animation or `time` is not finite.
  void pose(size_t animation, float time);

  // Particles streaming off instance `instance`'s surface (its TEXCOORD_0 bake, uniformly by
  // area; docs/particles-and-fur.md), drawn over every frame in `color` (linear RGB) and `opacity`
  // (under 1: blended, without depth writes) from now on. Returns the emitter's index. The
  // surface is baked where the instance is now, a skinned or morphed one again from each frame's
  // pose. Waits for the GPU. Emitters go with the scene when load_scene or
  // set_scene replaces it, and stay through scene_changed. Throws versor::Error naming the
  // instance when there is no such instance, its mesh has no TEXCOORD_0 or no texel of its bake
  // is covered, or the settings are not usable (capacity 0, time step not positive); nothing is
  // added then.
  size_t add_particles(uint32_t instance, const ParticleSettings& settings,
                       const vec3& color = vec3(1.0f, 0.55f, 0.2f), float opacity = 1.0f);
  // Runs every emitter's simulation to `time` seconds after it was added, in its fixed steps
  // (so that a time gives the same particles every run), at the next render_image or record. A
  // time before an emitter's current one leaves it where it is. Throws versor::Error for a time
  // that is not finite.
  void advance_particles(float time);
  size_t particle_emitters() const { return emitters_.size(); }

  // Fur on instance `instance`'s surface (strands grown uniformly by area along its baked frames
  // and simulated on the GPU; docs/particles-and-fur.md), drawn over every frame as `look` says
  // and cast into the shadow maps, from now on. Returns the fur's index. It follows a skinned or
  // morphed instance (baked again from each frame's pose). Waits for the GPU. Fur goes with the
  // scene when load_scene or set_scene replaces it. Throws versor::Error naming the instance when
  // there is no such instance, its mesh has no TEXCOORD_0 or no texel of its bake is covered, or
  // the settings or the look are out of range; nothing is added then.
  size_t add_fur(uint32_t instance, const FurSettings& settings, const render::FurLook& look = {});
  // Runs every fur's simulation to `time` seconds after it was added, in its fixed steps, at the
  // next render_image or record; as advance_particles. Throws versor::Error for a time that is
  // not finite.
  void advance_fur(float time);
  size_t furs() const { return furs_.size(); }

  // The tangent frames of instance `instance`'s surface, baked (from its TEXCOORD_0) where the
  // instance is now and drawn over every frame as sticks: tangent red, bitangent green, normal
  // blue (samples/surface-frames). Returns their index. Throws versor::Error naming the instance
  // when there is no such instance or its mesh has no TEXCOORD_0; nothing is added then. They go
  // with the scene when load_scene or set_scene replaces it.
  size_t add_surface_frames(uint32_t instance, const SurfaceFramesLook& look = {});

  // Lights metallic-roughness materials with the equirectangular Radiance .hdr `file` (empty:
  // the built-in procedural sky) from the next frame on; frames in flight finish with the old
  // one. Throws versor::Error naming the file when it does not load; the environment stays.
  void set_environment(const std::filesystem::path& file);

  RendererOptions& options() { return options_; }

  // Renders a frame into Versor's own offscreen target of `size` and returns its pixels (sRGB).
  // Waits for the GPU (for frames record() put in flight, too). Throws versor::Error when the
  // device cannot make targets of that size (0 x 0 included), or the scene was changed without
  // scene_changed().
  gpu::RgbaImage render_image(VkExtent2D size);

  // Records a frame into the application's image, with Versor's own depth and G-buffer targets
  // for that size (made on first use and kept; a size change remakes them: call it only when the
  // GPU no longer uses the previous frame's, e.g. after the frame's fence). Preconditions: `cmd`
  // is recording on the queue family of context(); the image was made with COLOR_ATTACHMENT and,
  // for the deferred path, TRANSFER_DST usage; its previous contents are discarded.
  // Synchronization: the recording waits for nothing before COLOR_ATTACHMENT_OUTPUT, so wait on a
  // swapchain acquire semaphore (or order your own earlier use of the image) at that stage; the
  // image's writes are made available to COPY (TRANSFER_SRC_OPTIMAL) or presentation
  // (PRESENT_SRC_KHR) by the final barrier; for other final layouts add your own barrier after.
  // Frames in flight: the per-frame data (camera, lights, bones, nodes) is written by the CPU
  // when this is called, into the next of RendererOptions::frames_in_flight sets of buffers. With
  // n frames in flight, record frame k only after the GPU has finished frame k - n (wait for its
  // fence); frames submitted on one queue in the order recorded need nothing more from the
  // application (each frame's passes wait for the earlier frame's use of the targets and
  // buffers they share). The depth and G-buffer targets are shared by the frames in flight.
  // `application`: the application's own layers (a panel, say), drawn after Versor's overlays
  // (particles, fur, surface frames), each timed under its name in last_frame_timing().
  // Destruction: what a replaced scene, environment or target size used is kept until the frames
  // that may use it have finished (by the frames-in-flight rule above), not waited for.
  void record(VkCommandBuffer cmd, const TargetImage& target,
              const render::Overlay& application = {});

  // What the GPU spent on each pass of the last frame whose times are known, and the CPU's
  // recording time (see render::FrameTiming): after render_image, that frame's; after record,
  // the frame that last used the same set of per-frame buffers (frames_in_flight frames before,
  // which the application waited for), with this frame's recording time. Empty passes where the
  // queue has no timestamps. With particles or fur, the passes begin with a span named
  // kSurfaceStepsSpan: their simulation steps (and a deforming surface's re-bake), counted in
  // gpu_ms too; render_image submits them before the frame and adds their submit-to-finish time
  // to cpu_ms.
  const render::FrameTiming& last_frame_timing() const { return timing_; }
  static constexpr const char* kSurfaceStepsSpan = "particle and fur steps";

  gpu::Context& context() { return *context_; }
  const gpu::Context& context() const { return *context_; }

  // The scene on the device (its byte counts, shadow plan, lights left out), the environment,
  // and particles and fur by index: for reports. Valid until the scene is replaced.
  const render::GpuScene& gpu_scene() const { return *gpu_scene_; }
  const render::Environment& environment() const { return *environment_; }
  const render::SurfaceParticles& particles(size_t emitter) const {
    return *emitters_.at(emitter).particles;
  }
  const render::SurfaceFur& fur(size_t index) const { return *furs_.at(index).fur; }

 private:
  struct Emitter {
    std::unique_ptr<render::SurfaceParticles> particles;
    vec3 color;
    float opacity;
    float time = 0.0f;  // where advance_particles asked it to be
  };
  struct Fur {
    std::unique_ptr<render::SurfaceFur> fur;
    render::FurLook look;
    float time = 0.0f;  // where advance_fur asked it to be
  };
  struct Frames {
    std::unique_ptr<render::BakedSurface> baked;
    SurfaceFramesLook look;
  };
  render::ScenePasses& passes_for(VkFormat format);
  const render::ParticlePass& particle_pass_for(VkFormat format);
  const render::FurPass& fur_pass_for(VkFormat format);
  const render::SurfaceFramesPass& frames_pass_for(VkFormat format);
  // The particles' and the fur's steps, and their draws and shadow casters over a frame, then
  // the application's layers.
  void record_surface_steps(VkCommandBuffer cmd);
  render::Overlay overlay_for(VkFormat format, const render::Overlay& application);
  bool has_surface_effects() const { return !emitters_.empty() || !furs_.empty(); }
  render::RenderTargets& targets_for(VkExtent2D extent);
  void replace_scene(Scene scene);
  // Keeps `object` until the frames recorded so far have finished.
  template <class T>
  void retire(T object) {
    retired_.retire(std::move(object), frames_recorded_ == 0 ? 0 : frames_recorded_ - 1);
  }
  // Retires the particles, fur and surface frames of the scene being replaced.
  void retire_surface_effects();
  // Runs a public call: refuses every call once the device is lost, and notes the loss.
  template <class Call>
  auto guarded(Call&& call) -> decltype(call());

  RendererOptions options_;
  std::unique_ptr<gpu::Context> context_;
  Scene scene_;
  Scene drawn_;       // the scene the GPU data was made from, for undoing a failed scene_changed
  std::string lost_;  // the error every call throws once the device is lost
  bool recorded_ = false;  // record() was called since render_image last waited for the queue
  std::unique_ptr<gpu::Timestamps> timestamps_;       // record()'s, one slot per frame in flight
  std::unique_ptr<gpu::Timestamps> step_timestamps_;  // render_image's particle and fur steps
  render::FrameTiming timing_;
  std::shared_ptr<const render::Environment> environment_;
  std::unique_ptr<render::GpuScene> gpu_scene_;
  std::map<VkFormat, std::unique_ptr<render::ScenePasses>> passes_;
  std::unique_ptr<render::RenderTargets> targets_;  // record()'s
  std::unique_ptr<render::OffscreenRenderer> offscreen_;
  std::vector<Emitter> emitters_;
  std::map<VkFormat, std::unique_ptr<render::ParticlePass>> particle_passes_;
  std::vector<Fur> furs_;
  std::map<VkFormat, std::unique_ptr<render::FurPass>> fur_passes_;
  std::vector<Frames> surface_frames_;
  std::unique_ptr<render::SurfaceBaker> baker_;
  std::map<VkFormat, std::unique_ptr<render::SurfaceFramesPass>> frames_passes_;
  // What frames in flight may still use; record() k releases what only frames up to
  // k - frames_in_flight used (the application waited for those).
  gpu::RetireQueue retired_;
  uint64_t frames_recorded_ = 0;
};

}  // namespace versor
