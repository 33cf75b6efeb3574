// The data the CPU writes for each frame (nodes, bones, morph weights, the view, the lights), in
// one set of host-visible buffers per frame in flight, used in turn: the CPU writes frame N + 1's
// set while the GPU still reads frame N's. Part of GpuScene.
#pragma once

#include <vector>

#include "versor/gpu/buffer.h"
#include "versor/render/resources/scene_geometry.h"

namespace versor::render {

// One skin's bones for a frame: spatials (dual-quaternion pass) and matrices (linear blend).
struct GpuSkinBones {
  gpu::Buffer spatials;  // GpuSpatial[joints]
  gpu::Buffer matrices;  // mat4[joints], made with GLM from the same spatials
  uint32_t count = 0;
};

// The most sets of per-frame buffers a GpuScene keeps (GpuSceneOptions::frames_in_flight).
inline constexpr uint32_t kMaxFramesInFlight = 4;

// The buffers the CPU writes for one frame (GpuScene::update_frame), one set per frame in flight.
struct GpuFrameData {
  gpu::Buffer nodes;          // GpuSpatial per drawn copy
  gpu::Buffer node_matrices;  // GpuNodeMatrices per drawn copy (the reference pipeline's)
  std::vector<GpuSkinBones> skin_bones;
  std::vector<gpu::Buffer> morph_weights;  // float per target, per morphed instance
  gpu::Buffer view;
  gpu::Buffer lights;
  gpu::Buffer light_spheres;
};

class FrameDataRing {
 public:
  // `sets` sets (1 to kMaxFramesInFlight) for `geometry`'s node slots, skins and morphed
  // instances. Throws versor::Error naming the scene for a count out of range or a device whose
  // uniform buffers cannot hold the light list.
  FrameDataRing(gpu::Context& context, const Scene& scene, const SceneGeometry& geometry,
                uint32_t sets);

  // Moves on to the next set (GpuScene::begin_frame).
  void advance() { slot_ = (slot_ + 1) % uint32_t(frames_.size()); }
  GpuFrameData& current() { return frames_[slot_]; }
  const GpuFrameData& current() const { return frames_[slot_]; }
  uint32_t slot() const { return slot_; }
  uint32_t size() const { return uint32_t(frames_.size()); }

 private:
  std::vector<GpuFrameData> frames_;
  uint32_t slot_ = 0;
};

}  // namespace versor::render
