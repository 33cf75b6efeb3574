#include "versor/render/effects/live_surface.h"

#include "versor/error.h"
#include "versor/gpu/commands.h"

namespace versor::render {

namespace {

std::string describe(const std::string& what, const Scene& scene, uint32_t instance) {
  return what + " on instance " + std::to_string(instance) + " of scene '" + scene.name + "'";
}

bool deforms(const GpuScene& scene, uint32_t instance) {
  return instance < scene.draws().size() &&
         (scene.draws()[instance].skinned >= 0 || scene.draws()[instance].morphed >= 0);
}

}  // namespace

BakedSurface LiveSurface::first_bake(const Scene& source, VkExtent2D extent) const {
  if (instance_ >= source.instances.size() || instance_ >= scene_.draws().size())
    throw Error(name_ + ": the scene has " + std::to_string(source.instances.size()) +
                " instances");
  const Mesh& mesh = source.meshes[source.instances[instance_].mesh];
  if (mesh.uv_sets[0].empty())
    throw Error(name_ + ": mesh '" + mesh.name +
                "' has no TEXCOORD_0, so it has no surface bake to grow from");
  BakedSurface baked = baker_.bake(scene_, instance_, extent, uv_bounds(mesh));
  if (deforming_) {
    gpu::submit_and_wait(context_, "baking the pose of " + name_,
                         [&](VkCommandBuffer cmd) { record_pose_into(cmd, baked); });
  }
  return baked;
}

LiveSurface::LiveSurface(gpu::Context& context, const GpuScene& scene, const Scene& source,
                         uint32_t instance, const std::string& what, VkExtent2D extent)
    : context_(context),
      scene_(scene),
      instance_(instance),
      name_(describe(what, source, instance)),
      deforming_(deforms(scene, instance)),
      baker_(context),
      morph_(context),
      skinning_(context),
      baked_(first_bake(source, extent)),
      distribution_(area_distribution(baker_.read_back(baked_).area)),
      tables_(upload_surface_distribution(context, distribution_, name_)),
      texel_sampler_(context, gpu::texel_sampler_desc()) {}

void LiveSurface::record_pose_into(VkCommandBuffer cmd, const BakedSurface& target) const {
  morph_.record(cmd, scene_);
  skinning_.record(cmd, scene_, TangentPath::quat);
  baker_.record(cmd, scene_, instance_, target);
}

void LiveSurface::record_pose(VkCommandBuffer cmd) const {
  if (deforming_) record_pose_into(cmd, baked_);
}

gpu::DescriptorPush& LiveSurface::push_sampling(gpu::DescriptorPush& push) const {
  return push_surface_sampling(push, baked_, tables_, texel_sampler_.handle());
}

}  // namespace versor::render
