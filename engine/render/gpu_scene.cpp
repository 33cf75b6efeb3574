#include "versor/render/gpu_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include "versor/error.h"
#include "versor/gpu/context.h"

namespace versor::render {

namespace {

VkSamplerAddressMode address_mode(Wrap wrap) {
  switch (wrap) {
    case Wrap::clamp_to_edge:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case Wrap::mirrored_repeat:
      return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    default:
      return VK_SAMPLER_ADDRESS_MODE_REPEAT;
  }
}

gpu::SamplerDesc sampler_desc(const Sampler& s) {
  gpu::SamplerDesc d;
  d.mag = s.mag == Filter::nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  d.min = s.min == Filter::nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  d.mipmaps = s.mipmaps;
  d.wrap_u = address_mode(s.wrap_u);
  d.wrap_v = address_mode(s.wrap_v);
  return d;
}

// The reference pipeline's matrices, built with GLM from the spatial's parts as a conventional
// engine would from a node's TRS (glm::mat4_cast, not the quaternion code of engine/math).
glm::mat4 model_matrix(const Spatial& s) {
  return glm::translate(glm::mat4(1.0f), s.position) * glm::mat4_cast(s.rotation) *
         glm::scale(glm::mat4(1.0f), vec3(s.scale));
}

// Reverse-Z, infinite far plane, Vulkan clip space (y down): the same projection as the
// quaternion path's project_perspective(), written as the usual matrix.
glm::mat4 projection_matrix(float fov_y, float aspect, float near_plane) {
  const float f = 1.0f / std::tan(0.5f * fov_y);
  glm::mat4 m(0.0f);
  m[0][0] = f / aspect;
  m[1][1] = -f;
  m[2][3] = -1.0f;
  m[3][2] = near_plane;
  return m;
}

}  // namespace

PunctualLight default_light(const Scene& scene) {
  PunctualLight rig;
  rig.type = LightType::directional;
  rig.direction = -glm::normalize(scene.light.direction_to_light);
  rig.color = scene.light.color;
  return rig;
}

vec4 light_sphere(const PunctualLight& light, const Spatial& camera_to_world) {
  if (light.type == LightType::directional || !(light.range > 0.0f))
    return vec4(0.0f, 0.0f, 0.0f, -1.0f);
  return vec4(camera_to_world.apply_inverse_point(light.position),
              light.range / camera_to_world.scale);
}

shader::GpuSpatial to_gpu(const Spatial& s) {
  return shader::GpuSpatial{to_vec4(s.rotation), vec4(s.position, s.scale)};
}

shader::GpuMaterial to_gpu(const Material& m) {
  const float pattern =
      m.pattern == NormalPattern::bumps ? float(VERSOR_PATTERN_BUMPS) : float(VERSOR_PATTERN_NONE);
  int flags = 0;
  if (m.base_color_texture.texture >= 0) flags |= VERSOR_MATERIAL_BASE_COLOR_TEXTURE;
  if (m.normal_texture.texture >= 0) flags |= VERSOR_MATERIAL_NORMAL_TEXTURE;
  return shader::GpuMaterial{vec4(m.base_color, m.opacity),
                             vec4(m.specular, m.shininess, m.normal_strength, 0.0f),
                             vec4(pattern, m.pattern_cells, m.checker_contrast, 0.0f),
                             vec4(float(m.base_color_texture.uv_set),
                                  float(m.normal_texture.uv_set), m.normal_scale, float(flags))};
}

shader::GpuLight to_gpu(const PunctualLight& l) {
  const float type = l.type == LightType::directional ? float(VERSOR_LIGHT_DIRECTIONAL)
                     : l.type == LightType::spot      ? float(VERSOR_LIGHT_SPOT)
                                                      : float(VERSOR_LIGHT_POINT);
  return shader::GpuLight{vec4(l.position, type), vec4(glm::normalize(l.direction), l.range),
                          vec4(l.color * l.intensity, 0.0f),
                          vec4(std::cos(l.inner_cone), std::cos(l.outer_cone), 0.0f, 0.0f)};
}

GpuScene::GpuScene(gpu::Context& context, const Scene& scene) {
  validate(scene);
  if (scene.instances.empty()) throw Error("scene '" + scene.name + "' has nothing to draw");
  for (const Mesh& mesh : scene.meshes) meshes_.push_back(upload_mesh(context, mesh));

  // Textures: one image per (texture, colour space) that a material uses.
  for (const Sampler& s : scene.samplers) samplers_.emplace_back(context, sampler_desc(s));
  samplers_.emplace_back(context, sampler_desc(Sampler{}));
  const VkSampler default_sampler = samplers_.back().handle();
  const uint8_t white[4] = {255, 255, 255, 255}, flat[4] = {128, 128, 255, 255};
  images_.push_back(gpu::upload_texture(context, {1, 1, white, true, false, "default white"}));
  images_.push_back(
      gpu::upload_texture(context, {1, 1, flat, false, false, "default flat normal"}));
  std::vector<ImageData> decoded(scene.images.size());
  std::map<std::pair<int32_t, bool>, size_t> uploaded;
  const auto view_of = [&](int32_t texture, bool srgb,
                           size_t fallback) -> std::pair<VkImageView, VkSampler> {
    if (texture < 0) return {images_[fallback].view(), default_sampler};
    const Texture& t = scene.textures[size_t(texture)];
    auto [it, inserted] = uploaded.try_emplace({texture, srgb}, 0);
    if (inserted) {
      ImageData& image = decoded[t.image];
      if (image.rgba.empty()) {
        image = scene.images[t.image];
        if (image.rgba.empty()) decode(image);
      }
      images_.push_back(gpu::upload_texture(context, {image.width, image.height, image.rgba.data(),
                                                      srgb, true, scene.name + " " + image.name}));
      it->second = images_.size() - 1;
    }
    return {images_[it->second].view(),
            t.sampler >= 0 ? samplers_[size_t(t.sampler)].handle() : default_sampler};
  };
  for (const Material& m : scene.materials) {
    const auto base = view_of(m.base_color_texture.texture, true, 0);
    const auto normal = view_of(m.normal_texture.texture, false, 1);
    material_textures_.push_back(
        GpuMaterialTextures{base.first, base.second, normal.first, normal.second});
  }

  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  for (uint32_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& instance = scene.instances[i];
    GpuDraw draw{instance.mesh, shader::GpuDrawConstants{i, instance.material, 0, 0},
                 scene.materials[instance.material].double_sided};
    if (instance.skin >= 0) {
      // Skinned vertices are in world space: the draw's node spatial is the identity.
      const uint32_t n = meshes_[instance.mesh].vertex_count;
      const auto out = [&](const char* what) {
        return gpu::Buffer(context, VkDeviceSize(n) * sizeof(vec4),
                           storage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,  // for tests and tools
                           gpu::MemoryUsage::device_local,
                           scene.name + " " + instance.name + " skinned " + what);
      };
      draw.skinned = int32_t(skinned_.size());
      skinned_.push_back(GpuSkinnedInstance{instance.mesh, uint32_t(instance.skin),
                                            out("positions"), out("frames"), out("lbs positions"),
                                            out("lbs normals"), out("lbs tangents")});
    }
    draws_.push_back(draw);
  }
  for (const Skin& skin : scene.skins) {
    const uint32_t count = uint32_t(skin.joints.size());
    skin_bones_.push_back(GpuSkinBones{
        gpu::Buffer(context, VkDeviceSize(count) * sizeof(shader::GpuSpatial), storage,
                    gpu::MemoryUsage::upload, scene.name + " " + skin.name + " bone spatials"),
        gpu::Buffer(context, VkDeviceSize(count) * sizeof(glm::mat4), storage,
                    gpu::MemoryUsage::upload, scene.name + " " + skin.name + " bone matrices"),
        count});
  }
  // Per-frame: the instances' spatials and matrices follow the scene's pose (update_frame).
  const VkDeviceSize instance_count = std::max<size_t>(scene.instances.size(), 1);
  nodes_ = gpu::Buffer(context, instance_count * sizeof(shader::GpuSpatial), storage,
                       gpu::MemoryUsage::upload, scene.name + " nodes");
  node_matrices_ = gpu::Buffer(context, instance_count * sizeof(shader::GpuNodeMatrices), storage,
                               gpu::MemoryUsage::upload, scene.name + " node matrices");
  tbn_frame_ = gpu::Buffer(context, sizeof(shader::GpuTbnFrame), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                           gpu::MemoryUsage::upload, scene.name + " reference frame");
  // Shading slots: the G-buffer names a material's (specular, exponent) pair in 8 bits.
  std::map<std::pair<float, float>, uint32_t> slots;
  std::vector<vec4> slot_terms;
  std::vector<shader::GpuMaterial> materials;
  for (const Material& m : scene.materials) {
    auto [it, inserted] = slots.try_emplace({m.specular, m.shininess}, uint32_t(slots.size()));
    if (inserted) slot_terms.emplace_back(m.specular, m.shininess, 0.0f, 0.0f);
    materials.push_back(to_gpu(m));
    materials.back().shading.w =
        float(std::min<uint32_t>(it->second, VERSOR_MAX_SHADING_SLOTS - 1));
  }
  shading_pair_count_ = slot_terms.size();
  name_ = scene.name;
  materials_ = gpu::create_buffer_with_data(
      context, std::span<const shader::GpuMaterial>(materials), storage, scene.name + " materials");
  frame_ = gpu::Buffer(context, sizeof(shader::GpuFrame), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                       gpu::MemoryUsage::upload, scene.name + " frame");
  shading_slots_ = gpu::create_buffer_with_data(context, std::span<const vec4>(slot_terms), storage,
                                                scene.name + " shading slots");
  // The light list is one uniform buffer: the device must allow one that large.
  const uint32_t list_bytes = uint32_t(sizeof(shader::GpuLight)) * VERSOR_MAX_LIGHTS;
  if (context.properties().limits.maxUniformBufferRange < list_bytes) {
    throw Error("the light list is a uniform buffer of " + std::to_string(list_bytes) +
                " bytes, but " + context.device_name() + " allows " +
                std::to_string(context.properties().limits.maxUniformBufferRange));
  }
  lights_ = gpu::Buffer(context, sizeof(shader::GpuLight) * VERSOR_MAX_LIGHTS,
                        storage | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, gpu::MemoryUsage::upload,
                        scene.name + " lights");
  light_spheres_ = gpu::Buffer(context, sizeof(vec4) * VERSOR_MAX_LIGHTS, storage,
                               gpu::MemoryUsage::upload, scene.name + " light spheres");
  deferred_frame_ =
      gpu::Buffer(context, sizeof(shader::GpuDeferredFrame), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                  gpu::MemoryUsage::upload, scene.name + " deferred frame");
  write_pose(scene);  // so that passes run before the first update_frame (a bake) see the nodes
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
  if (scene.skins.size() != skin_bones_.size())
    changed(std::to_string(scene.skins.size()) + " skins, " + std::to_string(skin_bones_.size()) +
            " uploaded");
  for (size_t i = 0; i < draws_.size(); ++i) {
    const Instance& instance = scene.instances[i];
    const int32_t skinned = draws_[i].skinned;
    const int32_t skin = skinned >= 0 ? int32_t(skinned_[size_t(skinned)].skin) : -1;
    if (instance.mesh != draws_[i].mesh ||
        instance.material != draws_[i].constants.material_index || instance.skin != skin)
      changed("instance " + std::to_string(i) + " has another mesh, material or skin");
    const Spatial& s = instance.node_to_world;
    if (!(s.scale > 0.0f) || !std::isfinite(s.scale))
      throw Error(where + "instance '" + instance.name + "': scale " + std::to_string(s.scale) +
                  " is not positive and finite");
  }
  for (size_t k = 0; k < skin_bones_.size(); ++k) {
    const Skin& skin = scene.skins[k];
    if (skin.joints.size() != skin_bones_[k].count ||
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
  auto* nodes = static_cast<shader::GpuSpatial*>(nodes_.mapped());
  auto* matrices = static_cast<shader::GpuNodeMatrices*>(node_matrices_.mapped());
  for (size_t i = 0; i < draws_.size(); ++i) {
    const Spatial& s = scene.instances[i].node_to_world;
    nodes[i] = to_gpu(s);
    const glm::mat4 model = model_matrix(s);
    matrices[i] =
        shader::GpuNodeMatrices{model, glm::mat4(glm::transpose(glm::inverse(glm::mat3(model))))};
  }
  for (size_t k = 0; k < skin_bones_.size(); ++k) {
    const std::vector<Spatial> bones = bone_spatials(scene, scene.skins[k]);
    auto* spatials = static_cast<shader::GpuSpatial*>(skin_bones_[k].spatials.mapped());
    auto* bone_matrices = static_cast<glm::mat4*>(skin_bones_[k].matrices.mapped());
    for (size_t j = 0; j < bones.size(); ++j) {
      spatials[j] = to_gpu(bones[j]);
      bone_matrices[j] = model_matrix(bones[j]);  // the reference pipeline's matrices, made by GLM
    }
  }
}

void GpuScene::update_frame(const Scene& scene, VkExtent2D extent) {
  write_pose(scene);
  const float aspect = float(extent.width) / float(extent.height);
  shader::GpuFrame frame{};
  frame.camera.camera_to_world = to_gpu(scene.camera.camera_to_world);
  frame.camera.projection = scene.camera.perspective(aspect).shader_parameters();
  const std::vector<PunctualLight> rig{default_light(scene)};
  const std::vector<PunctualLight>& all_lights = scene.lights.empty() ? rig : scene.lights;
  light_count_ = uint32_t(std::min<size_t>(all_lights.size(), VERSOR_MAX_LIGHTS));
  lights_left_out_ = all_lights.size() - light_count_;
  const uint32_t per_vertex = std::min<uint32_t>(light_count_, VERSOR_FORWARD_MAX_LIGHTS);
  auto* gpu_lights = static_cast<shader::GpuLight*>(lights_.mapped());
  auto* spheres = static_cast<vec4*>(light_spheres_.mapped());
  for (uint32_t i = 0; i < light_count_; ++i) {
    gpu_lights[i] = to_gpu(all_lights[i]);
    spheres[i] = light_sphere(all_lights[i], scene.camera.camera_to_world);
    if (i < per_vertex) frame.lights[i] = gpu_lights[i];
  }
  frame.ambient = vec4(scene.ambient, 0.0f);
  frame.counts = glm::uvec4(per_vertex, light_count_, 0, 0);
  std::memcpy(frame_.mapped(), &frame, sizeof(frame));

  shader::GpuTbnFrame tbn{};
  const glm::mat4 view = glm::inverse(model_matrix(scene.camera.camera_to_world));
  tbn.view_projection =
      projection_matrix(scene.camera.fov_y, aspect, scene.camera.near_plane) * view;
  tbn.eye = vec4(scene.camera.camera_to_world.position, 1.0f);
  tbn.ambient = frame.ambient;
  tbn.counts = glm::uvec4(light_count_, 0, 0, 0);
  std::memcpy(tbn_frame_.mapped(), &tbn, sizeof(tbn));

  shader::GpuDeferredFrame deferred{};
  deferred.camera = frame.camera;
  deferred.inverse_view_projection = glm::inverse(tbn.view_projection);
  deferred.eye = tbn.eye;
  deferred.ambient = frame.ambient;
  deferred.background = vec4(kBackground, 1.0f);
  deferred.counts = glm::uvec4(light_count_, extent.width, extent.height, 0);
  std::memcpy(deferred_frame_.mapped(), &deferred, sizeof(deferred));
}

}  // namespace versor::render
