#include "versor/render/resources/frame_data_ring.h"

#include <algorithm>

#include "shared/deferred.h"
#include "shared/forward_tbn.h"
#include "shared/view.h"
#include "versor/error.h"
#include "versor/gpu/context.h"

namespace versor::render {

FrameDataRing::FrameDataRing(gpu::Context& context, const Scene& scene,
                             const SceneGeometry& geometry, uint32_t sets) {
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  const uint32_t node_slots = geometry.node_slots;
  const std::vector<GpuMesh>& meshes = geometry.meshes;
  const std::vector<uint32_t>& skin_joint_counts = geometry.skin_joint_counts;
  const std::vector<GpuMorphedInstance>& morphed = geometry.morphed;
  // The light list is one uniform buffer: the device must allow one that large.
  const uint32_t list_bytes = uint32_t(sizeof(shader::GpuLight)) * VERSOR_MAX_LIGHTS;
  if (context.properties().limits.maxUniformBufferRange < list_bytes) {
    throw Error("the light list is a uniform buffer of " + std::to_string(list_bytes) +
                " bytes, but " + context.device_name() + " allows " +
                std::to_string(context.properties().limits.maxUniformBufferRange));
  }
  if (sets < 1 || sets > kMaxFramesInFlight)
    throw Error("scene '" + scene.name + "': " + std::to_string(sets) +
                " frames in flight asked for; 1 to " + std::to_string(kMaxFramesInFlight) +
                " can be");
  // Per frame: what follows the scene's pose, camera and lights (update_frame).
  const VkDeviceSize instance_count = std::max<size_t>(node_slots, 1);
  for (uint32_t f = 0; f < sets; ++f) {
    const std::string prefix = scene.name + (sets > 1 ? " frame " + std::to_string(f) : "") + " ";
    const auto upload = [&](VkDeviceSize bytes, VkBufferUsageFlags usage, const std::string& what) {
      return gpu::Buffer(context, bytes, usage, gpu::MemoryUsage::upload, prefix + what);
    };
    GpuFrameData& frame = frames_.emplace_back();
    frame.nodes = upload(instance_count * sizeof(shader::GpuSpatial), storage, "nodes");
    frame.node_matrices =
        upload(instance_count * sizeof(shader::GpuNodeMatrices), storage, "node matrices");
    for (size_t k = 0; k < scene.skins.size(); ++k) {
      const uint32_t count = skin_joint_counts[k];
      const std::string& skin = scene.skins[k].name;
      frame.skin_bones.push_back(GpuSkinBones{
          upload(VkDeviceSize(count) * sizeof(shader::GpuSpatial), storage,
                 skin + " bone spatials"),
          upload(VkDeviceSize(count) * sizeof(glm::mat4), storage, skin + " bone matrices"),
          count});
    }
    for (const GpuMorphedInstance& m : morphed)
      frame.morph_weights.push_back(
          upload(VkDeviceSize(std::max(meshes[m.mesh].target_count, 1u)) * sizeof(float), storage,
                 scene.meshes[m.mesh].name + " morph weights"));
    frame.view = upload(sizeof(shader::GpuView), storage, "view");
    frame.lights = upload(list_bytes, storage | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "lights");
    frame.light_spheres = upload(sizeof(vec4) * VERSOR_MAX_LIGHTS, storage, "light spheres");
  }
}

}  // namespace versor::render
