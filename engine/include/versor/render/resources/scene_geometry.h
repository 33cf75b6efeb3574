// A scene's geometry on the device: each mesh's vertex and index buffers (GpuMesh), one draw per
// instance, the vertices skinned and morphed instances are written into each frame, and the
// points and lines. Part of GpuScene, made once per upload.
#pragma once

#include <vector>

#include "shared/forward.h"
#include "shared/points_lines.h"
#include "versor/gpu/buffer.h"
#include "versor/render/frame/render_paths.h"
#include "versor/render/resources/gpu_mesh.h"
#include "versor/scene/posed_bounds.h"
#include "versor/scene/scene.h"

namespace versor::render {

struct GpuDraw {
  uint32_t mesh;
  shader::GpuDrawConstants constants;
  bool double_sided;
  int32_t skinned = -1;  // index into GpuScene::skinned() when the instance is skinned
  int32_t morphed = -1;  // index into GpuScene::morphed() when the instance's mesh has targets
  bool after_opaque = false;  // alphaMode BLEND or transmissive: drawn after the opaque scene, back to front
  bool masked = false;   // alpha mask: the shadow pass cuts its shadow too
  // Copies drawn by one instanced draw (EXT_mesh_gpu_instancing): their spatials are the nodes
  // buffer's entries constants.node_index onwards, one per gl_InstanceIndex.
  uint32_t instance_count = 1;
};

// A points or lines primitive on the GPU (Scene::points_and_lines, one draw each).
struct GpuPointsOrLines {
  PrimitiveKind kind;
  gpu::Buffer positions;  // vec4
  gpu::Buffer colors;     // vec4, white when the primitive has no COLOR_0
  gpu::Buffer indices;    // uint32
  uint32_t index_count = 0;
  uint32_t instance_count = 1;
  shader::GpuPointsConstants constants;  // node_index: its first slot in the nodes buffer
};

// A morphed instance's per-frame vertices, written by the morph pass: read by its draws, or by its
// skinning in place of the mesh's buffers. Weights (GpuScene::morph_weights): its node's, per
// frame.
struct GpuMorphedInstance {
  uint32_t mesh;
  gpu::Buffer positions, tangent_frames;
  gpu::Buffer normals, tangents;  // the reference pipeline's; empty until it draws (prepare)
};

// A skinned instance's per-frame vertices, written by the skinning pass and read by the draws in
// place of the mesh's bind-pose buffers: the dual-quaternion outputs for the quaternion pipeline,
// the linear-blend ones for the reference pipeline. Bones: the skin's, this frame.
struct GpuSkinnedInstance {
  uint32_t mesh;
  uint32_t skin;
  gpu::Buffer positions;       // vec4: world position, w handedness (dual quaternion)
  gpu::Buffer tangent_frames;  // vec4: world-to-tangent quaternion (dual quaternion)
  gpu::Buffer lbs_positions;   // vec4 (linear blend)
  gpu::Buffer lbs_normals;     // vec4
  gpu::Buffer lbs_tangents;    // vec4, w handedness
  int32_t morphed = -1;  // its morphed vertices (GpuScene::morphed()) are the skinning's input
};

// The stages that read the morphed and skinned instances' vertices: the draws' vertex shaders,
// and compute (skinning reads the morphed ones; the surface bakes read both).
inline constexpr VkPipelineStageFlags2 kInstanceVertexReaders =
    VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

struct SceneGeometry {
  // Uploads the meshes in `format` (and the reference pipeline's streams now when
  // `reference_streams`), a draw per instance, the skinned and morphed instances' outputs and
  // the points and lines. Throws versor::Error naming the scene when an upload fails.
  SceneGeometry(gpu::Context& context, const Scene& scene, VertexFormat format,
                bool reference_streams);

  // Adds what the reference pipeline draws from and is not on the device yet (every mesh's
  // NORMAL/TANGENT and float streams, the morphed instances' reference outputs). Returns the
  // buffers it replaced, which frames in flight may still read: the caller keeps them until
  // those frames have finished. Precondition: check_shape(scene).
  [[nodiscard]] std::vector<GpuMesh> add_reference_streams(gpu::Context& context,
                                                           const Scene& scene);
  // Throws versor::Error unless `scene` has the instances, skins and joints uploaded.
  void check_shape(const Scene& scene) const;
  // The node slots the instances' and points' copies take (GpuDrawConstants::node_index on).
  uint32_t node_slots = 0;
  VkDeviceSize vertex_bytes() const;
  VkDeviceSize index_bytes() const;

  std::string name;
  std::vector<GpuMesh> meshes;
  std::vector<PoseBoundsBasis> mesh_bounds;  // for fitting the shadow views to the casters
  std::vector<vec3> mesh_centres;            // bounds centres, for sorting the blended draws
  std::vector<GpuDraw> draws;
  std::vector<GpuSkinnedInstance> skinned;
  std::vector<GpuMorphedInstance> morphed;
  std::vector<GpuPointsOrLines> points_and_lines;
  std::vector<uint32_t> skin_joint_counts;
};

}  // namespace versor::render
