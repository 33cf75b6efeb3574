#include "versor/render/gpu_scene.h"

#include <cstring>

#include "versor/error.h"

namespace versor::render {

shader::GpuSpatial to_gpu(const Spatial& s) {
  return shader::GpuSpatial{to_vec4(s.rotation), vec4(s.position, s.scale)};
}

shader::GpuMaterial to_gpu(const Material& m) {
  const float pattern =
      m.pattern == NormalPattern::bumps ? float(VERSOR_PATTERN_BUMPS) : float(VERSOR_PATTERN_NONE);
  return shader::GpuMaterial{vec4(m.base_color, 1.0f),
                             vec4(m.specular, m.shininess, m.normal_strength, 0.0f),
                             vec4(pattern, m.pattern_cells, m.checker_contrast, 0.0f)};
}

GpuScene::GpuScene(gpu::Context& context, const Scene& scene) {
  validate(scene);
  if (scene.instances.empty()) throw Error("scene '" + scene.name + "' has nothing to draw");
  for (const Mesh& mesh : scene.meshes) meshes_.push_back(upload_mesh(context, mesh));

  std::vector<shader::GpuSpatial> nodes;
  for (uint32_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& instance = scene.instances[i];
    nodes.push_back(to_gpu(instance.node_to_world));
    draws_.push_back(GpuDraw{instance.mesh, shader::GpuDrawConstants{i, instance.material, 0, 0}});
  }
  std::vector<shader::GpuMaterial> materials;
  for (const Material& m : scene.materials) materials.push_back(to_gpu(m));
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  nodes_ = gpu::create_buffer_with_data(context, std::span<const shader::GpuSpatial>(nodes),
                                        storage, scene.name + " nodes");
  materials_ = gpu::create_buffer_with_data(
      context, std::span<const shader::GpuMaterial>(materials), storage, scene.name + " materials");
  frame_ = gpu::Buffer(context, sizeof(shader::GpuFrame), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                       gpu::MemoryUsage::upload, scene.name + " frame");
}

void GpuScene::update_frame(const Scene& scene, float aspect) {
  shader::GpuFrame frame{};
  frame.camera.camera_to_world = to_gpu(scene.camera.camera_to_world);
  frame.camera.projection = scene.camera.perspective(aspect).shader_parameters();
  frame.light.direction_to_light = vec4(glm::normalize(scene.light.direction_to_light), 0.0f);
  frame.light.color = vec4(scene.light.color, 0.0f);
  frame.ambient = vec4(scene.ambient, 0.0f);
  std::memcpy(frame_.mapped(), &frame, sizeof(frame));
}

}  // namespace versor::render
