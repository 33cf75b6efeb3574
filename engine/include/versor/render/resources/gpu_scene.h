// A Scene on the device, made of parts with one job each: its geometry (scene_geometry.h),
// textures and samplers (scene_textures.h), materials (material_upload.h), the environment, the
// per-frame data ring (frame_data_ring.h: nodes, bones, the view, the lights), the shadow maps
// (shadow_maps.h) and the draw batches culling reads (draw_batches.h). It writes each frame's
// data from the scene (update_frame); the passes read it.
#pragma once

#include <map>
#include <memory>
#include <vector>

#include <optional>

#include "shared/deferred.h"
#include "shared/forward.h"
#include "shared/forward_tbn.h"
#include "shared/points_lines.h"
#include "versor/gpu/buffer.h"
#include "versor/gpu/texture.h"
#include "versor/render/frame/render_paths.h"
#include "versor/render/resources/draw_batches.h"
#include "versor/render/resources/environment.h"
#include "versor/render/resources/frame_data_ring.h"
#include "versor/render/resources/gpu_mesh.h"
#include "versor/render/resources/scene_geometry.h"
#include "versor/render/resources/scene_textures.h"
#include "versor/render/resources/shadow_maps.h"
#include "versor/render/resources/view_uniforms.h"
#include "versor/scene/posed_bounds.h"
#include "versor/scene/scene.h"

namespace versor::render {

struct GpuSceneOptions {
  // What the quaternion pipeline draws static meshes from: the compact stream (16 bytes per
  // vertex with one UV set), or float streams (the chapter's layout, 48 bytes), for comparison.
  VertexFormat vertex_format = VertexFormat::compact;
  // Upload the reference pipeline's streams now rather than when it first draws (prepare).
  bool reference_streams = false;
  // The shadow atlas and its budget (ViewOptions::shadows switches them per frame).
  ShadowSettings shadows;
  // Sets of the data the CPU writes each frame (nodes, bones, morph weights, view, lights,
  // shadow views), so that the CPU can write frame N + 1 while the GPU still draws frame N.
  uint32_t frames_in_flight = 2;
};

class GpuScene {
 public:
  // Validates and uploads the scene, decoding images that are still encoded, lit by
  // `environment` (null: the built-in procedural sky, made here). Throws versor::Error naming
  // the scene and the problem.
  GpuScene(gpu::Context& context, const Scene& scene,
           std::shared_ptr<const Environment> environment = nullptr,
           const GpuSceneOptions& options = {});

  // Uploads what drawing with `kind` needs and is not on the device yet: for the reference
  // pipeline, the first time, every mesh's NORMAL/TANGENT and float streams. Call before
  // recording the frame (OffscreenRenderer and Renderer do). Throws versor::Error naming the
  // scene when the upload fails (the GpuScene then draws as before). Returns the buffers the new
  // streams replaced: frames in flight may still read them, so keep them until those frames have
  // finished (Renderer retires them; a caller with no frame in flight may drop them). Precondition:
  // `scene` is the one uploaded (same meshes).
  [[nodiscard]] std::vector<GpuMesh> prepare(gpu::Context& context, const Scene& scene,
                                             TangentPath tangents);
  VertexFormat vertex_format() const { return vertex_format_; }
  // Bytes on the device of every mesh's vertex buffers and of their index buffers.
  VkDeviceSize vertex_bytes() const;
  VkDeviceSize index_bytes() const;

  // Moves on to the next set of per-frame buffers (GpuSceneOptions::frames_in_flight), which
  // update_frame then writes and the passes recorded after it read. Call once per frame before
  // update_frame, and only when the GPU has finished the frame that last used that set: with
  // n frames in flight, frame k - n (wait for its fence). A program that waits for each frame
  // before the next need not call it.
  void begin_frame();
  uint32_t frames_in_flight() const { return ring_->size(); }
  uint32_t frame_slot() const { return ring_->slot(); }

  // Writes the scene's current pose (see pose_scene) into this frame's set of per-frame buffers:
  // the node spatials and matrices, the skins' bones and the morph weights. What a surface bake
  // of a skinned or morphed instance reads; update_frame does it too. Throws versor::Error, as
  // update_frame, for a scene of another shape.
  void write_pose(const Scene& scene);

  // Writes the pose (write_pose), the camera and the lighting for a target of `extent`. Throws
  // versor::Error, writing nothing, when `scene` no longer has the shape that was uploaded (other
  // instances, meshes, materials, skins or joints): upload such a scene again. The scene's punctual
  // lights are used when it has any, otherwise its default directional light; the first
  // VERSOR_MAX_LIGHTS go into the light list, the first VERSOR_FORWARD_MAX_LIGHTS also into the
  // view uniform. `options`: the shading model, the environment's use and the background.
  void update_frame(const Scene& scene, VkExtent2D extent, const ViewOptions& options = {});

  // Says that casters drawn beside the instance's mesh (Overlay::cast: fur) reach up to
  // `distance` world units beyond its posed bounds, so that the shadow views, fitted to the
  // casters' bounds, hold them too. The largest distance given for an instance is kept.
  // Precondition: instance < draws().size(), distance finite.
  void reach_casters(uint32_t instance, float distance);

  const std::vector<GpuMesh>& meshes() const { return geometry_.meshes; }
  const std::vector<GpuDraw>& draws() const { return geometry_.draws; }
  // The draws after the opaque scene, blended or transmissive (indices into draws()), farthest
  // from the camera first, as of the last update_frame: by the distance of each instance's
  // bounds centre.
  const std::vector<uint32_t>& blended_order() const { return blended_order_; }
  // Some instance has a transmissive material (KHR_materials_transmission): the frame copies the
  // opaque scene's picture for it (TransmissionSource).
  bool has_transmission() const { return transmission_; }
  const std::vector<GpuSkinnedInstance>& skinned() const { return geometry_.skinned; }
  const std::vector<GpuMorphedInstance>& morphed() const { return geometry_.morphed; }
  const std::vector<GpuPointsOrLines>& points_and_lines() const {
    return geometry_.points_and_lines;
  }
  // This frame's bones per skin and weights per morphed instance.
  const std::vector<GpuSkinBones>& skin_bones() const { return frame().skin_bones; }
  const gpu::Buffer& morph_weights(size_t morphed) const { return frame().morph_weights[morphed]; }
  // A white texture for bindings whose reads do not matter (the transmission source where no
  // transmissive surface is drawn).
  TextureStandIn texture_stand_in() const { return textures_->stand_in(); }
  // Material `index`'s textures, bound as set VERSOR_MATERIAL_SET of a draw layout.
  VkDescriptorSet material_textures(uint32_t index) const { return textures_->material_set(index); }
  const gpu::Buffer& nodes() const { return frame().nodes; }
  // The opaque draws grouped for culling on the GPU, and whether this frame culls (the last
  // update_frame's ViewOptions::culling, on a device with indirect draws).
  const DrawBatches& batches() const { return *batches_; }
  bool culling() const { return culling_; }
  // The camera of the last update_frame: its spatial and projection numbers.
  const Spatial& camera_to_world() const { return camera_to_world_; }
  const vec4& camera_projection() const { return camera_projection_; }
  const gpu::Buffer& materials() const { return materials_; }
  const Environment& environment() const { return *environment_; }
  // Lights the scene with `environment` from the next recorded frame on (the passes read it while
  // recording). Returns the previous one, which frames recorded before may still read.
  // Precondition: environment is not null.
  std::shared_ptr<const Environment> set_environment(
      std::shared_ptr<const Environment> environment) {
    environment.swap(environment_);
    return environment;
  }
  // The options of the last update_frame.
  const ViewOptions& view_options() const { return view_options_; }
  // The view uniform (shared/view.h), for every pass.
  const gpu::Buffer& view() const { return frame().view; }
  // The reference pipeline's node matrices (made with GLM, see forward_tbn.h).
  const gpu::Buffer& node_matrices() const { return frame().node_matrices; }
  // Lights in the light list after the last update_frame (1 to VERSOR_MAX_LIGHTS), and the
  // scene's lights beyond VERSOR_MAX_LIGHTS, left out.
  uint32_t light_count() const { return light_count_; }
  size_t lights_left_out() const { return lights_left_out_; }

  // The light list (uniform GpuLight[VERSOR_MAX_LIGHTS]); for the deferred passes also the lights'
  // camera-space spheres of influence (vec4[]) and the shading slots the G-buffer names (vec4[]).
  const gpu::Buffer& lights() const { return frame().lights; }
  // The shadow atlas and this frame's shadow views (planned by update_frame).
  const ShadowMaps& shadows() const { return *shadows_; }
  const gpu::Buffer& light_spheres() const { return frame().light_spheres; }
  const gpu::Buffer& shading_slots() const { return shading_slots_; }
  // Distinct (specular strength, Phong exponent) pairs of the scene's materials; the deferred
  // passes refuse scenes with more than VERSOR_MAX_SHADING_SLOTS.
  size_t shading_pair_count() const { return shading_pair_count_; }
  const std::string& name() const { return geometry_.name; }

 private:
  const GpuFrameData& frame() const { return ring_->current(); }
  // World bounds of what casts shadows this frame: every opaque instance's posed bounds.
  Bounds caster_bounds(const Scene& scene) const;

  // The parts, each with one job.
  SceneGeometry geometry_;  // meshes, draws, skinned and morphed outputs
  std::unique_ptr<SceneTextures> textures_;
  gpu::Buffer materials_;
  gpu::Buffer shading_slots_;
  size_t shading_pair_count_ = 0;
  std::shared_ptr<const Environment> environment_;
  std::unique_ptr<FrameDataRing> ring_;   // what the CPU writes per frame
  std::unique_ptr<ShadowMaps> shadows_;   // the atlas and this frame's shadow views
  std::unique_ptr<DrawBatches> batches_;  // the opaque draws, grouped for culling
  // What the last update_frame worked out.
  VertexFormat vertex_format_ = VertexFormat::compact;
  std::vector<uint32_t> blended_order_;
  bool transmission_ = false;
  std::vector<float> caster_reach_;  // per instance, reach_casters' distance
  bool indirect_draws_ = false;      // the device can draw what culling keeps
  bool culling_ = false;
  Spatial camera_to_world_;
  vec4 camera_projection_{0.0f};
  ViewOptions view_options_;
  size_t lights_left_out_ = 0;
  uint32_t light_count_ = 0;
};

}  // namespace versor::render
