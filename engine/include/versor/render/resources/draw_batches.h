// The scene's opaque draws grouped for culling on the GPU (shared/culling.h): draws of one mesh
// with one material and one pipeline form a batch, every drawn copy of them a candidate with the
// mesh's bounding sphere. Skinned and morphed draws are batches of their own whose candidate is
// always kept (their vertices leave the mesh's sphere). A mesh with levels of detail
// (Scene::levels_of_detail) has, after its batch, one batch per coarser level, which the culling
// pass chooses per copy. Each view (the camera, then the shadow
// views) has its own region of indirect commands and counts, written by CullingPass and drawn
// with vkCmdDrawIndexedIndirectCount. Made once per GpuScene; what changes per frame (the node
// spatials) is read from the scene's nodes buffer, and what the camera saw last frame is kept in
// the visibility buffer.
#pragma once

#include <string>
#include <vector>

#include "shared/shadow.h"
#include "versor/gpu/buffer.h"
#include "versor/scene/scene.h"

namespace versor::render {

struct GpuDraw;
struct GpuMesh;

struct DrawBatch {
  uint32_t draw = 0;           // the draw whose material, pipeline and descriptors it uses
  uint32_t mesh = 0;           // the mesh it draws: the draw's, or one of its levels of detail
  uint32_t first_command = 0;  // its commands' start within a view's region
  uint32_t candidates = 0;     // the most commands it can keep (its level 0's copies)
};

class DrawBatches {
 public:
  // The views with regions: the camera (its early phase, or all of it without occlusion), the
  // camera's late phase (what occlusion culling found newly visible), then each shadow view.
  static constexpr uint32_t kCameraView = 0;
  static constexpr uint32_t kCameraLateView = 1;
  static constexpr uint32_t shadow_view(uint32_t v) { return 2 + v; }
  static constexpr uint32_t kViews = 2 + VERSOR_MAX_SHADOW_VIEWS;

  // Throws versor::Error (naming `name`) when the buffers cannot be made.
  DrawBatches(gpu::Context& context, const Scene& scene, const std::vector<GpuDraw>& draws,
              const std::vector<GpuMesh>& meshes, const std::string& name);

  const std::vector<DrawBatch>& batches() const { return batches_; }
  // The draw batch `b` records: its draw, drawing the batch's mesh.
  GpuDraw draw_of(const std::vector<GpuDraw>& draws, uint32_t b) const;
  uint32_t candidates() const { return candidate_count_; }
  const gpu::Buffer& candidate_buffer() const { return candidates_; }
  const gpu::Buffer& batch_buffer() const { return batch_table_; }
  const gpu::Buffer& commands() const { return commands_; }
  const gpu::Buffer& counts() const { return counts_; }
  // Per batch, the commands the culling pass kept in view `view`'s region in the last frame,
  // read back (waits for the queue to be idle). For tests and tools; 0s before any culling.
  std::vector<uint32_t> read_counts(gpu::Context& context, uint32_t view) const;
  // Per candidate, 1 when the camera's late phase found it visible (kept from frame to frame).
  const gpu::Buffer& visibility() const { return visibility_; }
  // Whether a frame recorded before has written the camera's visibility (VERSOR_CULL_FIRST or
  // _LATE), so that occlusion culling has something to start from. Noted when the frame is
  // recorded: a recorded frame that never runs leaves the bits zero, which costs that frame's
  // early phase its draws but not the picture (the late phase draws what shows).
  bool camera_visibility_known() const { return camera_visibility_known_; }
  void note_camera_visibility() const { camera_visibility_known_ = true; }
  // Where view `view`'s commands and counts start, in commands and in counts (not bytes).
  uint32_t first_command(uint32_t view) const { return view * command_capacity_; }
  uint32_t first_count(uint32_t view) const { return view * uint32_t(batches_.size()); }

 private:
  std::vector<DrawBatch> batches_;
  uint32_t candidate_count_ = 0;
  uint32_t command_capacity_ = 0;  // commands per view: every batch's candidates
  gpu::Buffer candidates_, batch_table_, commands_, counts_, visibility_;
  mutable bool camera_visibility_known_ = false;  // state of the recording, not of the scene
};

}  // namespace versor::render
