#include "versor/render/resources/gpu_scene.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>

#include "versor/error.h"
#include "versor/gpu/context.h"
#include "versor/render/resources/material_upload.h"

namespace versor::render {

GpuScene::GpuScene(gpu::Context& context, const Scene& scene,
                   std::shared_ptr<const Environment> environment, const GpuSceneOptions& options)
    // The scene is validated before any part is made from it (the comma operator's left side).
    : geometry_((validate(scene), context), scene, options.vertex_format,
                options.reference_streams),
      environment_(std::move(environment)),
      vertex_format_(options.vertex_format) {
  if (scene.instances.empty() && scene.points_and_lines.empty())
    throw Error("scene '" + scene.name + "' has nothing to draw");
  if (!environment_) environment_ = Environment::sky(context);
  textures_ = std::make_unique<SceneTextures>(context, scene);
  batches_ =
      std::make_unique<DrawBatches>(context, scene, geometry_.draws, geometry_.meshes, scene.name);
  indirect_draws_ = context.indirect_draws();
  ring_ = std::make_unique<FrameDataRing>(context, scene, geometry_, options.frames_in_flight);
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  const MaterialTable table = material_table(scene);
  shading_pair_count_ = table.shading_slots.size();
  materials_ =
      gpu::create_buffer_with_data(context, std::span<const shader::GpuMaterial>(table.materials),
                                   storage, scene.name + " materials");
  shading_slots_ = gpu::create_buffer_with_data(context, std::span<const vec4>(table.shading_slots),
                                                storage, scene.name + " shading slots");
  shadows_ =
      std::make_unique<ShadowMaps>(context, options.shadows, scene.name, options.frames_in_flight);
  for (const Instance& instance : scene.instances)
    transmission_ = transmission_ || scene.materials[instance.material].transmission.factor > 0.0f;
  write_pose(scene);  // so that passes run before the first update_frame (a bake) see the nodes
}

std::vector<GpuMesh> GpuScene::prepare(gpu::Context& context, const Scene& scene,
                                       TangentPath tangents) {
  if (tangents != TangentPath::tbn) return {};
  geometry_.check_shape(scene);
  return geometry_.add_reference_streams(context, scene);
}

VkDeviceSize GpuScene::vertex_bytes() const {
  return geometry_.vertex_bytes();
}
VkDeviceSize GpuScene::index_bytes() const {
  return geometry_.index_bytes();
}

void GpuScene::write_pose(const Scene& scene) {
  geometry_.check_shape(scene);
  GpuFrameData& frame = ring_->current();
  auto* nodes = static_cast<shader::GpuSpatial*>(frame.nodes.mapped());
  auto* matrices = static_cast<shader::GpuNodeMatrices*>(frame.node_matrices.mapped());
  // Copy k of something placed `first_slot` onwards: its spatial, and the reference pipeline's
  // model and normal matrices.
  const auto write_copy = [&](size_t first_slot, uint32_t k, const Spatial& s) {
    nodes[first_slot + k] = to_gpu(s);
    const glm::mat4 model = model_matrix(s);
    matrices[first_slot + k] =
        shader::GpuNodeMatrices{model, glm::mat4(glm::transpose(glm::inverse(glm::mat3(model))))};
  };
  for (size_t i = 0; i < geometry_.draws.size(); ++i)
    for (uint32_t k = 0; k < geometry_.draws[i].instance_count; ++k)
      write_copy(geometry_.draws[i].constants.node_index, k, scene.instances[i].copy_to_world(k));
  for (size_t i = 0; i < geometry_.points_and_lines.size(); ++i)
    for (uint32_t k = 0; k < geometry_.points_and_lines[i].instance_count; ++k)
      write_copy(geometry_.points_and_lines[i].constants.node_index, k,
                 scene.points_and_lines[i].copy_to_world(k));
  for (size_t i = 0; i < geometry_.draws.size(); ++i) {
    if (geometry_.draws[i].morphed < 0) continue;
    const Instance& instance = scene.instances[i];
    const std::vector<float>& weights = versor::morph_weights(scene, instance);
    const GpuMorphedInstance& m = geometry_.morphed[size_t(geometry_.draws[i].morphed)];
    if (weights.size() != geometry_.meshes[m.mesh].target_count)
      throw Error("scene '" + scene.name + "' instance '" + instance.name +
                  "': " + std::to_string(weights.size()) + " morph weights for " +
                  std::to_string(geometry_.meshes[m.mesh].target_count) + " targets");
    std::memcpy(frame.morph_weights[size_t(geometry_.draws[i].morphed)].mapped(), weights.data(),
                weights.size() * sizeof(float));
  }
  for (size_t k = 0; k < frame.skin_bones.size(); ++k) {
    const std::vector<Spatial> bones = bone_spatials(scene, scene.skins[k]);
    auto* spatials = static_cast<shader::GpuSpatial*>(frame.skin_bones[k].spatials.mapped());
    auto* bone_matrices = static_cast<glm::mat4*>(frame.skin_bones[k].matrices.mapped());
    for (size_t j = 0; j < bones.size(); ++j) {
      spatials[j] = to_gpu(bones[j]);
      bone_matrices[j] = model_matrix(bones[j]);  // the reference pipeline's matrices, made by GLM
    }
  }
}

Bounds GpuScene::caster_bounds(const Scene& scene) const {
  Bounds out{vec3(std::numeric_limits<float>::max()), vec3(-std::numeric_limits<float>::max())};
  bool any = false;
  for (uint32_t i = 0; i < geometry_.draws.size(); ++i) {
    if (geometry_.draws[i].after_opaque) continue;  // blended surfaces cast no shadow
    const Bounds b =
        posed_bounds(geometry_.mesh_bounds[geometry_.draws[i].mesh], scene, scene.instances[i]);
    const float reach = i < caster_reach_.size() ? caster_reach_[i] : 0.0f;
    out.min = glm::min(out.min, b.min - vec3(reach));
    out.max = glm::max(out.max, b.max + vec3(reach));
    any = true;
  }
  return any ? out : Bounds{};
}

void GpuScene::reach_casters(uint32_t instance, float distance) {
  assert(instance < geometry_.draws.size() && std::isfinite(distance));
  if (caster_reach_.size() < geometry_.draws.size())
    caster_reach_.resize(geometry_.draws.size(), 0.0f);
  caster_reach_[instance] = std::max(caster_reach_[instance], distance);
}

void GpuScene::begin_frame() {
  ring_->advance();
}

void GpuScene::update_frame(const Scene& scene, VkExtent2D extent, const ViewOptions& options) {
  write_pose(scene);
  // Lights that cast shadows first: the lit passes run the shadow lookups only for the lights
  // before the last one with views (shadowed_light_end in shaders/shadows.glsl).
  std::vector<PunctualLight> all_lights = view_lights(scene);
  std::stable_partition(all_lights.begin(), all_lights.end(),
                        [](const PunctualLight& light) { return light.casts_shadows; });
  light_count_ = uint32_t(std::min<size_t>(all_lights.size(), VERSOR_MAX_LIGHTS));
  lights_left_out_ = all_lights.size() - light_count_;
  GpuFrameData& frame = ring_->current();
  auto* gpu_lights = static_cast<shader::GpuLight*>(frame.lights.mapped());
  auto* spheres = static_cast<vec4*>(frame.light_spheres.mapped());
  for (uint32_t i = 0; i < light_count_; ++i) {
    gpu_lights[i] = to_gpu(all_lights[i]);
    spheres[i] = light_sphere(all_lights[i], scene.camera.camera_to_world);
  }
  shadows_->update(ring_->slot(), std::span<const PunctualLight>(all_lights.data(), light_count_),
                   gpu_lights, scene.camera, float(extent.width) / float(extent.height),
                   caster_bounds(scene), options.shadows);
  const shader::GpuView view = view_uniform(scene, extent, options, gpu_lights, light_count_);
  std::memcpy(frame.view.mapped(), &view, sizeof(view));
  view_options_ = options;
  culling_ = options.culling && indirect_draws_ && batches_->candidates() > 0;
  camera_to_world_ = scene.camera.camera_to_world;
  camera_projection_ =
      scene.camera.projection_parameters(float(extent.width) / float(extent.height));

  // Blended draws back to front. Skinned instances' vertices are in world space already, but
  // their instance spatial still places their bind-pose bounds near where they are drawn.
  blended_order_.clear();
  std::vector<float> distance(geometry_.draws.size(), 0.0f);
  const vec3 eye = scene.camera.camera_to_world.position;
  for (uint32_t i = 0; i < geometry_.draws.size(); ++i) {
    if (!geometry_.draws[i].after_opaque) continue;
    // (Instanced copies are sorted as one, by the first copy.)
    const vec3 centre = scene.instances[i].copy_to_world(0).apply_point(
        geometry_.mesh_centres[geometry_.draws[i].mesh]);
    distance[i] = glm::dot(centre - eye, centre - eye);
    blended_order_.push_back(i);
  }
  std::stable_sort(blended_order_.begin(), blended_order_.end(),
                   [&](uint32_t a, uint32_t b) { return distance[a] > distance[b]; });
}

}  // namespace versor::render
