#include "versor/render/gpu_scene.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>

#include "versor/error.h"
#include "versor/gpu/context.h"
#include "versor/render/material_upload.h"

namespace versor::render {

namespace {

// A pass's per-frame vec4 per vertex, read back by tests and tools.
gpu::Buffer vertex_output(gpu::Context& context, uint32_t vertex_count, const std::string& name) {
  return gpu::Buffer(context, VkDeviceSize(vertex_count) * sizeof(vec4),
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                     gpu::MemoryUsage::device_local, name);
}

}  // namespace

GpuScene::GpuScene(gpu::Context& context, const Scene& scene,
                   std::shared_ptr<const Environment> environment, const GpuSceneOptions& options)
    : vertex_format_(options.vertex_format), environment_(std::move(environment)) {
  validate(scene);
  if (scene.instances.empty() && scene.points_and_lines.empty())
    throw Error("scene '" + scene.name + "' has nothing to draw");
  if (!environment_) environment_ = Environment::sky(context);
  const bool compact = options.vertex_format == VertexFormat::compact;
  const MeshStreams streams{compact, !compact || options.reference_streams,
                            options.reference_streams};
  for (const Mesh& mesh : scene.meshes) {
    meshes_.push_back(upload_mesh(context, mesh, streams));
    mesh_bounds_.push_back(pose_bounds_basis(mesh));
    const Bounds& b = mesh_bounds_.back().rest;
    mesh_centres_.push_back(0.5f * (b.min + b.max));
  }

  textures_ = std::make_unique<SceneTextures>(context, scene);

  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  uint32_t node_slots = 0;  // one per drawn copy
  for (uint32_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& instance = scene.instances[i];
    GpuDraw draw{instance.mesh, shader::GpuDrawConstants{node_slots, instance.material, 0, 0},
                 scene.materials[instance.material].double_sided};
    draw.instance_count = uint32_t(instance.copy_count());
    if (options.vertex_format == VertexFormat::float32)
      draw.constants.float_streams = VERSOR_FLOAT_FRAMES | VERSOR_FLOAT_ATTRIBUTES;
    // The skinning and morph passes write float positions and frames.
    if (instance.skin >= 0 || scene.meshes[instance.mesh].morphed())
      draw.constants.float_streams |= VERSOR_FLOAT_FRAMES;
    node_slots += draw.instance_count;
    if (scene.meshes[instance.mesh].morphed()) {
      const uint32_t n = meshes_[instance.mesh].vertex_count;
      const auto out = [&](const char* what) {
        return vertex_output(context, n, scene.name + " " + instance.name + " morphed " + what);
      };
      draw.morphed = int32_t(morphed_.size());
      GpuMorphedInstance& m =
          morphed_.emplace_back(GpuMorphedInstance{instance.mesh, out("positions"), out("frames")});
      // The morphed reference streams wait, like the mesh's own, for the reference pipeline.
      if (meshes_[instance.mesh].streams.reference) {
        m.normals = out("normals");
        m.tangents = out("tangents");
      }
    }
    draw.blended = scene.materials[instance.material].alpha_mode == AlphaMode::blend;
    draw.masked = scene.materials[instance.material].alpha_mode == AlphaMode::mask;
    if (instance.skin >= 0) {
      // Skinned vertices are in world space: the draw's node spatial is the identity.
      const uint32_t n = meshes_[instance.mesh].vertex_count;
      const auto out = [&](const char* what) {
        return vertex_output(context, n, scene.name + " " + instance.name + " skinned " + what);
      };
      draw.skinned = int32_t(skinned_.size());
      skinned_.push_back(GpuSkinnedInstance{instance.mesh, uint32_t(instance.skin),
                                            out("positions"), out("frames"), out("lbs positions"),
                                            out("lbs normals"), out("lbs tangents"), draw.morphed});
    }
    draws_.push_back(draw);
  }
  batches_ = std::make_unique<DrawBatches>(context, scene, draws_, meshes_, scene.name);
  indirect_draws_ = context.indirect_draws();
  for (const PointsOrLines& p : scene.points_and_lines) {
    std::vector<vec4> positions, colors;
    for (size_t v = 0; v < p.positions.size(); ++v) {
      positions.push_back(vec4(p.positions[v], 1.0f));
      colors.push_back(p.colors.empty() ? vec4(1.0f) : p.colors[v]);
    }
    GpuPointsOrLines g{
        p.kind,
        gpu::create_buffer_with_data(context, std::span<const vec4>(positions), storage,
                                     scene.name + " " + p.name + " positions"),
        gpu::create_buffer_with_data(context, std::span<const vec4>(colors), storage,
                                     scene.name + " " + p.name + " colours"),
        gpu::create_buffer_with_data(context, std::span<const uint32_t>(p.indices),
                                     VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                     scene.name + " " + p.name + " indices"),
        uint32_t(p.indices.size()),
        uint32_t(p.copy_count()),
        shader::GpuPointsConstants{node_slots, p.material,
                                   context.large_points() ? kPointSize : 1.0f, 0}};
    node_slots += g.instance_count;
    points_and_lines_.push_back(std::move(g));
  }
  for (const Skin& skin : scene.skins) skin_joint_counts_.push_back(uint32_t(skin.joints.size()));
  // The light list is one uniform buffer: the device must allow one that large.
  const uint32_t list_bytes = uint32_t(sizeof(shader::GpuLight)) * VERSOR_MAX_LIGHTS;
  if (context.properties().limits.maxUniformBufferRange < list_bytes) {
    throw Error("the light list is a uniform buffer of " + std::to_string(list_bytes) +
                " bytes, but " + context.device_name() + " allows " +
                std::to_string(context.properties().limits.maxUniformBufferRange));
  }
  if (options.frames_in_flight < 1 || options.frames_in_flight > kMaxFramesInFlight)
    throw Error("scene '" + scene.name + "': " + std::to_string(options.frames_in_flight) +
                " frames in flight asked for; 1 to " + std::to_string(kMaxFramesInFlight) +
                " can be");
  // Per frame: what follows the scene's pose, camera and lights (update_frame).
  const VkDeviceSize instance_count = std::max<size_t>(node_slots, 1);
  for (uint32_t f = 0; f < options.frames_in_flight; ++f) {
    const std::string prefix =
        scene.name + (options.frames_in_flight > 1 ? " frame " + std::to_string(f) : "") + " ";
    const auto upload = [&](VkDeviceSize bytes, VkBufferUsageFlags usage, const std::string& what) {
      return gpu::Buffer(context, bytes, usage, gpu::MemoryUsage::upload, prefix + what);
    };
    GpuFrameData& frame = frames_.emplace_back();
    frame.nodes = upload(instance_count * sizeof(shader::GpuSpatial), storage, "nodes");
    frame.node_matrices =
        upload(instance_count * sizeof(shader::GpuNodeMatrices), storage, "node matrices");
    for (size_t k = 0; k < scene.skins.size(); ++k) {
      const uint32_t count = skin_joint_counts_[k];
      const std::string& skin = scene.skins[k].name;
      frame.skin_bones.push_back(GpuSkinBones{
          upload(VkDeviceSize(count) * sizeof(shader::GpuSpatial), storage,
                 skin + " bone spatials"),
          upload(VkDeviceSize(count) * sizeof(glm::mat4), storage, skin + " bone matrices"),
          count});
    }
    for (const GpuMorphedInstance& m : morphed_)
      frame.morph_weights.push_back(
          upload(VkDeviceSize(std::max(meshes_[m.mesh].target_count, 1u)) * sizeof(float), storage,
                 scene.meshes[m.mesh].name + " morph weights"));
    frame.view = upload(sizeof(shader::GpuView), storage, "view");
    frame.lights = upload(list_bytes, storage | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "lights");
    frame.light_spheres = upload(sizeof(vec4) * VERSOR_MAX_LIGHTS, storage, "light spheres");
  }
  const MaterialTable table = material_table(scene);
  shading_pair_count_ = table.shading_slots.size();
  name_ = scene.name;
  materials_ =
      gpu::create_buffer_with_data(context, std::span<const shader::GpuMaterial>(table.materials),
                                   storage, scene.name + " materials");
  shading_slots_ = gpu::create_buffer_with_data(context, std::span<const vec4>(table.shading_slots),
                                                storage, scene.name + " shading slots");
  shadows_ =
      std::make_unique<ShadowMaps>(context, options.shadows, scene.name, options.frames_in_flight);
  write_pose(scene);  // so that passes run before the first update_frame (a bake) see the nodes
}

void GpuScene::prepare(gpu::Context& context, const Scene& scene, TangentPath kind) {
  if (kind != TangentPath::tbn) return;
  check_shape(scene);
  const MeshStreams reference{false, true, true};
  // Upload into copies so that a failure leaves the meshes as they were.
  std::vector<std::pair<size_t, GpuMesh>> added;
  for (size_t i = 0; i < meshes_.size(); ++i) {
    if (meshes_[i].streams.covers(reference)) continue;
    GpuMesh& mesh = added.emplace_back(i, GpuMesh{}).second;
    mesh.streams = meshes_[i].streams;
    add_streams(context, mesh, scene.meshes[i], reference);
  }
  // Frames in flight may still read the buffers replaced below.
  if (!added.empty()) context.wait_idle("before adding the reference streams");
  for (auto& [i, streams] : added) {
    GpuMesh& mesh = meshes_[i];
    if (streams.positions.handle() != VK_NULL_HANDLE) {
      mesh.positions = std::move(streams.positions);
      mesh.frames = std::move(streams.frames);
      mesh.uv_sets = std::move(streams.uv_sets);
      if (mesh.colors.handle() == VK_NULL_HANDLE) mesh.colors = std::move(streams.colors);
      if (streams.joints.handle() != VK_NULL_HANDLE) {
        mesh.joints = std::move(streams.joints);
        mesh.weights = std::move(streams.weights);
      }
    }
    if (streams.normals.handle() != VK_NULL_HANDLE) {
      mesh.normals = std::move(streams.normals);
      mesh.tangents = std::move(streams.tangents);
    }
    mesh.streams.float_vertices = mesh.streams.reference = true;
  }
  for (GpuMorphedInstance& m : morphed_) {
    if (m.normals.handle() != VK_NULL_HANDLE) continue;
    const uint32_t n = meshes_[m.mesh].vertex_count;
    m.normals = vertex_output(context, n, name_ + " morphed normals");
    m.tangents = vertex_output(context, n, name_ + " morphed tangents");
  }
}

VkDeviceSize GpuScene::vertex_bytes() const {
  VkDeviceSize bytes = 0;
  for (const GpuMesh& mesh : meshes_) bytes += mesh.vertex_bytes();
  return bytes;
}

VkDeviceSize GpuScene::index_bytes() const {
  VkDeviceSize bytes = 0;
  for (const GpuMesh& mesh : meshes_) bytes += mesh.index_bytes();
  return bytes;
}

void GpuScene::check_shape(const Scene& scene) const {
  const std::string where = "scene '" + scene.name + "' ";
  const auto changed = [&](const std::string& what) {
    throw Error(where + "changed since it was uploaded (" + what +
                "): after adding or removing meshes, materials, instances or skins, upload it " +
                "again (Renderer::scene_changed)");
  };
  if (scene.instances.size() != draws_.size())
    changed(std::to_string(scene.instances.size()) + " instances, " +
            std::to_string(draws_.size()) + " uploaded");
  if (scene.points_and_lines.size() != points_and_lines_.size())
    changed(std::to_string(scene.points_and_lines.size()) + " points and lines, " +
            std::to_string(points_and_lines_.size()) + " uploaded");
  for (size_t i = 0; i < points_and_lines_.size(); ++i) {
    if (scene.points_and_lines[i].copy_count() != points_and_lines_[i].instance_count)
      changed("points or lines " + std::to_string(i) + " has another number of copies");
  }
  if (scene.skins.size() != skin_joint_counts_.size())
    changed(std::to_string(scene.skins.size()) + " skins, " +
            std::to_string(skin_joint_counts_.size()) + " uploaded");
  for (size_t i = 0; i < draws_.size(); ++i) {
    const Instance& instance = scene.instances[i];
    const int32_t skinned = draws_[i].skinned;
    const int32_t skin = skinned >= 0 ? int32_t(skinned_[size_t(skinned)].skin) : -1;
    if (instance.mesh != draws_[i].mesh ||
        instance.material != draws_[i].constants.material_index || instance.skin != skin ||
        instance.copy_count() != draws_[i].instance_count)
      changed("instance " + std::to_string(i) +
              " has another mesh, material, skin or number of copies");
    const Spatial& s = instance.node_to_world;
    if (!(s.scale > 0.0f) || !std::isfinite(s.scale))
      throw Error(where + "instance '" + instance.name + "': scale " + std::to_string(s.scale) +
                  " is not positive and finite");
  }
  for (size_t k = 0; k < skin_joint_counts_.size(); ++k) {
    const Skin& skin = scene.skins[k];
    if (skin.joints.size() != skin_joint_counts_[k] ||
        skin.inverse_bind.size() != skin.joints.size())
      changed("skin " + std::to_string(k) + " has another number of joints");
    for (int32_t joint : skin.joints) {
      if (joint < 0 || size_t(joint) >= scene.nodes.size())
        changed("skin " + std::to_string(k) + " names node " + std::to_string(joint) +
                ", which does not exist");
    }
  }
}

void GpuScene::write_pose(const Scene& scene) {
  check_shape(scene);
  GpuFrameData& frame = frames_[slot_];
  auto* nodes = static_cast<shader::GpuSpatial*>(frame.nodes.mapped());
  auto* matrices = static_cast<shader::GpuNodeMatrices*>(frame.node_matrices.mapped());
  for (size_t i = 0; i < draws_.size(); ++i) {
    const Instance& instance = scene.instances[i];
    for (uint32_t k = 0; k < draws_[i].instance_count; ++k) {
      const Spatial s = instance.copy_to_world(k);
      const size_t slot = draws_[i].constants.node_index + k;
      nodes[slot] = to_gpu(s);
      const glm::mat4 model = model_matrix(s);
      matrices[slot] =
          shader::GpuNodeMatrices{model, glm::mat4(glm::transpose(glm::inverse(glm::mat3(model))))};
    }
  }
  for (size_t i = 0; i < points_and_lines_.size(); ++i) {
    for (uint32_t k = 0; k < points_and_lines_[i].instance_count; ++k) {
      const Spatial s = scene.points_and_lines[i].copy_to_world(k);
      const size_t slot = points_and_lines_[i].constants.node_index + k;
      nodes[slot] = to_gpu(s);
      const glm::mat4 model = model_matrix(s);
      matrices[slot] =
          shader::GpuNodeMatrices{model, glm::mat4(glm::transpose(glm::inverse(glm::mat3(model))))};
    }
  }
  for (size_t i = 0; i < draws_.size(); ++i) {
    if (draws_[i].morphed < 0) continue;
    const Instance& instance = scene.instances[i];
    const std::vector<float>& weights = versor::morph_weights(scene, instance);
    const GpuMorphedInstance& m = morphed_[size_t(draws_[i].morphed)];
    if (weights.size() != meshes_[m.mesh].target_count)
      throw Error("scene '" + scene.name + "' instance '" + instance.name +
                  "': " + std::to_string(weights.size()) + " morph weights for " +
                  std::to_string(meshes_[m.mesh].target_count) + " targets");
    std::memcpy(frame.morph_weights[size_t(draws_[i].morphed)].mapped(), weights.data(),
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
  for (uint32_t i = 0; i < draws_.size(); ++i) {
    if (draws_[i].blended) continue;  // blended surfaces cast no shadow
    const Bounds b = posed_bounds(mesh_bounds_[draws_[i].mesh], scene, scene.instances[i]);
    const float reach = i < caster_reach_.size() ? caster_reach_[i] : 0.0f;
    out.min = glm::min(out.min, b.min - vec3(reach));
    out.max = glm::max(out.max, b.max + vec3(reach));
    any = true;
  }
  return any ? out : Bounds{};
}

void GpuScene::reach_casters(uint32_t instance, float distance) {
  assert(instance < draws_.size() && std::isfinite(distance));
  if (caster_reach_.size() < draws_.size()) caster_reach_.resize(draws_.size(), 0.0f);
  caster_reach_[instance] = std::max(caster_reach_[instance], distance);
}

void GpuScene::begin_frame() {
  slot_ = (slot_ + 1) % uint32_t(frames_.size());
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
  GpuFrameData& frame = frames_[slot_];
  auto* gpu_lights = static_cast<shader::GpuLight*>(frame.lights.mapped());
  auto* spheres = static_cast<vec4*>(frame.light_spheres.mapped());
  for (uint32_t i = 0; i < light_count_; ++i) {
    gpu_lights[i] = to_gpu(all_lights[i]);
    spheres[i] = light_sphere(all_lights[i], scene.camera.camera_to_world);
  }
  shadows_->update(slot_, std::span<const PunctualLight>(all_lights.data(), light_count_),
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
  std::vector<float> distance(draws_.size(), 0.0f);
  const vec3 eye = scene.camera.camera_to_world.position;
  for (uint32_t i = 0; i < draws_.size(); ++i) {
    if (!draws_[i].blended) continue;
    // (Instanced copies are sorted as one, by the first copy.)
    const vec3 centre =
        scene.instances[i].copy_to_world(0).apply_point(mesh_centres_[draws_[i].mesh]);
    distance[i] = glm::dot(centre - eye, centre - eye);
    blended_order_.push_back(i);
  }
  std::stable_sort(blended_order_.begin(), blended_order_.end(),
                   [&](uint32_t a, uint32_t b) { return distance[a] > distance[b]; });
}

}  // namespace versor::render
