// A Scene on the device: meshes, textures and samplers, the node spatials and materials as
// storage buffers, and the per-frame data (camera, lights) as a host-visible uniform buffer.
#pragma once

#include <map>
#include <memory>
#include <vector>

#include "shared/deferred.h"
#include "shared/forward.h"
#include "shared/forward_tbn.h"
#include "versor/gpu/buffer.h"
#include "versor/gpu/texture.h"
#include "versor/render/gpu_mesh.h"
#include "versor/scene/scene.h"

namespace versor::render {

// Linear colour of the pixels no surface covers, in every pass.
inline const vec3 kBackground{0.16f, 0.19f, 0.24f};

struct GpuDraw {
  uint32_t mesh;
  shader::GpuDrawConstants constants;
  bool double_sided;
  int32_t skinned = -1;  // index into GpuScene::skinned() when the instance is skinned
};

// A skinned instance's per-frame vertices, written by the skinning pass and read by the draws in
// place of the mesh's bind-pose buffers: the dual-quaternion outputs for the quaternion pipeline,
// the linear-blend ones for the reference pipeline. Bones: the skin's, this frame.
struct GpuSkinnedInstance {
  uint32_t mesh;
  uint32_t skin;
  gpu::Buffer positions;      // vec4: world position, w handedness (dual quaternion)
  gpu::Buffer frames;         // vec4: world-to-tangent quaternion (dual quaternion)
  gpu::Buffer lbs_positions;  // vec4 (linear blend)
  gpu::Buffer lbs_normals;    // vec4
  gpu::Buffer lbs_tangents;   // vec4, w handedness
};

// One skin's bones for this frame: spatials (dual-quaternion pass) and matrices (linear blend).
struct GpuSkinBones {
  gpu::Buffer spatials;  // GpuSpatial[joints]
  gpu::Buffer matrices;  // mat4[joints], made with GLM from the same spatials
  uint32_t count = 0;
};

// The textures a material samples, with their samplers; defaults (white, flat normal) where the
// material has none.
struct GpuMaterialTextures {
  VkImageView base_color;
  VkSampler base_color_sampler;
  VkImageView normal;
  VkSampler normal_sampler;
};

class GpuScene {
 public:
  // Validates and uploads the scene, decoding images that are still encoded. Throws
  // versor::Error naming the scene and the problem.
  GpuScene(gpu::Context& context, const Scene& scene);

  // Writes the node spatials and matrices, the skins' bones (from the scene's current pose, see
  // pose_scene), the camera and the lighting for a target of `extent`. Throws versor::Error,
  // writing nothing, when `scene` no longer has the shape that was uploaded (other instances,
  // meshes, materials, skins or joints): upload such a scene again. The scene's punctual lights
  // are used when it has any, otherwise its default directional light; the first VERSOR_MAX_LIGHTS
  // go into the light list, the first VERSOR_FORWARD_MAX_LIGHTS also into the frame uniform.
  void update_frame(const Scene& scene, VkExtent2D extent);

  const std::vector<GpuMesh>& meshes() const { return meshes_; }
  const std::vector<GpuDraw>& draws() const { return draws_; }
  const std::vector<GpuSkinnedInstance>& skinned() const { return skinned_; }
  const std::vector<GpuSkinBones>& skin_bones() const { return skin_bones_; }
  const std::vector<GpuMaterialTextures>& material_textures() const { return material_textures_; }
  const gpu::Buffer& nodes() const { return nodes_; }
  const gpu::Buffer& materials() const { return materials_; }
  const gpu::Buffer& frame() const { return frame_; }
  // The reference pipeline's node matrices and frame data (made with GLM, see forward_tbn.h).
  const gpu::Buffer& node_matrices() const { return node_matrices_; }
  const gpu::Buffer& tbn_frame() const { return tbn_frame_; }
  // Lights in the light list after the last update_frame (1 to VERSOR_MAX_LIGHTS), and the
  // scene's lights beyond VERSOR_MAX_LIGHTS, left out.
  uint32_t light_count() const { return light_count_; }
  size_t lights_left_out() const { return lights_left_out_; }

  // The light list (uniform GpuLight[VERSOR_MAX_LIGHTS]); for the deferred passes also the lights'
  // camera-space spheres of influence (vec4[]), the shading slots the G-buffer names (vec4[]) and
  // the per-frame uniform.
  const gpu::Buffer& lights() const { return lights_; }
  const gpu::Buffer& light_spheres() const { return light_spheres_; }
  const gpu::Buffer& shading_slots() const { return shading_slots_; }
  const gpu::Buffer& deferred_frame() const { return deferred_frame_; }
  // Distinct (specular strength, Phong exponent) pairs of the scene's materials; the deferred
  // passes refuse scenes with more than VERSOR_MAX_SHADING_SLOTS.
  size_t shading_pair_count() const { return shading_pair_count_; }
  const std::string& name() const { return name_; }

 private:
  // The instances' spatials and matrices and the skins' bones from the scene's current pose.
  void write_pose(const Scene& scene);
  // Throws unless `scene` has the instances, skins and joints this GpuScene was made from.
  void check_shape(const Scene& scene) const;

  std::vector<GpuMesh> meshes_;
  std::vector<GpuDraw> draws_;
  std::vector<GpuSkinnedInstance> skinned_;
  std::vector<GpuSkinBones> skin_bones_;
  std::vector<gpu::Image> images_;
  std::vector<gpu::Sampler> samplers_;  // the scene's, then the default one
  std::vector<GpuMaterialTextures> material_textures_;
  gpu::Buffer nodes_;
  gpu::Buffer materials_;
  gpu::Buffer frame_;
  gpu::Buffer node_matrices_;
  gpu::Buffer tbn_frame_;
  size_t lights_left_out_ = 0;
  uint32_t light_count_ = 0;
  gpu::Buffer lights_;
  gpu::Buffer light_spheres_;
  gpu::Buffer shading_slots_;
  gpu::Buffer deferred_frame_;
  size_t shading_pair_count_ = 0;
  std::string name_;
};

// The light the scene uses when it has no punctual light: its default directional light.
PunctualLight default_light(const Scene& scene);

// The sphere of influence of a light in camera space (xyz centre, w radius), for tiled culling;
// w < 0 for lights that reach everywhere (directional lights, lights without a range).
vec4 light_sphere(const PunctualLight& light, const Spatial& camera_to_world);

// GPU forms of the scene types, shared with tests.
shader::GpuSpatial to_gpu(const Spatial& spatial);
shader::GpuMaterial to_gpu(const Material& material);
shader::GpuLight to_gpu(const PunctualLight& light);

}  // namespace versor::render
