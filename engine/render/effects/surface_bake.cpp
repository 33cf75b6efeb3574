#include "versor/render/effects/surface_bake.h"

#include <cstring>
#include <string>

#include "shared/surface_bake.h"
#include "versor/error.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/readback.h"
#include "versor/render/passes/draw_bindings.h"

namespace versor::render {

namespace {

gpu::Image bake_target(gpu::Context& context, VkExtent2D extent, const char* name,
                       VkFormat format = SurfaceBaker::kFormat) {
  return gpu::Image(
      context, gpu::ImageDesc{extent, format,
                              VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                  VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                              VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_1_BIT, name});
}

gpu::GraphicsPipelineDesc bake_desc(const gpu::ShaderModule& vertex,
                                    const gpu::ShaderModule& fragment) {
  // Every triangle, whichever way it winds in UV space (mirrored islands wind the other way);
  // no depth: UV space has none.
  gpu::GraphicsPipelineDesc desc = mesh_pipeline_desc(
      vertex, fragment, {SurfaceBaker::kFormat, SurfaceBaker::kFormat, SurfaceBaker::kAreaFormat},
      VK_FORMAT_UNDEFINED,
      /*double_sided=*/true, "surface bake");
  return desc;
}

constexpr VkPipelineStageFlags2 kColorOutput = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkPipelineStageFlags2 kReaders = VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT |
                                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                                           VK_PIPELINE_STAGE_2_COPY_BIT;

}  // namespace

SurfaceBaker::SurfaceBaker(gpu::Context& context)
    : context_(context),
      vertex_(context, "surface_bake.vert"),
      fragment_(context, "surface_bake.frag"),
      layout_(make_quat_draw_layout(context, sizeof(shader::GpuBakeConstants))),
      pipeline_(context, layout_, bake_desc(vertex_, fragment_)) {}

UvRect uv_bounds(const Mesh& mesh) {
  const std::vector<vec2>& uvs = mesh.uv_sets[0];
  if (uvs.empty()) return {};
  UvRect r{uvs[0], uvs[0]};
  for (const vec2& uv : uvs) {
    r.min = glm::min(r.min, uv);
    r.max = glm::max(r.max, uv);
  }
  return r;
}

BakedSurface SurfaceBaker::bake(const GpuScene& scene, uint32_t instance, VkExtent2D extent,
                                UvRect uv) const {
  if (!(uv.max.x > uv.min.x && uv.max.y > uv.min.y)) {
    throw Error("baking scene '" + scene.name() + "': the UV rectangle to bake is empty");
  }
  if (instance >= scene.draws().size()) {
    throw Error("scene '" + scene.name() + "' has " + std::to_string(scene.draws().size()) +
                " instances; there is no instance " + std::to_string(instance) + " to bake");
  }
  BakedSurface baked{bake_target(context_, extent, "baked position"),
                     bake_target(context_, extent, "baked orientation"),
                     bake_target(context_, extent, "baked texel area", kAreaFormat), extent, uv};
  gpu::submit_and_wait(
      context_, "baking instance " + std::to_string(instance) + " of scene '" + scene.name() + "'",
      [&](VkCommandBuffer cmd) { record(cmd, scene, instance, baked); });
  return baked;
}

void SurfaceBaker::record(VkCommandBuffer cmd, const GpuScene& scene, uint32_t instance,
                          const BakedSurface& baked) const {
  const VkExtent2D extent = baked.extent;
  const UvRect uv = baked.uv;
  const GpuDraw& draw = scene.draws()[instance];
  const GpuMesh& mesh = scene.meshes()[draw.mesh];
  std::vector<VkRenderingAttachmentInfo> colors;
  for (const gpu::Image* image : {&baked.position, &baked.orientation, &baked.area}) {
    // The contents are not kept; earlier reads (fragment, compute, copy) come first.
    gpu::transition_image(
        cmd, {image->handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kReaders, VK_ACCESS_2_NONE, kColorOutput,
              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = image->view();
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;  // zero: no surface
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    colors.push_back(color);
  }
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = uint32_t(colors.size());
  rendering.pColorAttachments = colors.data();
  vkCmdBeginRendering(cmd, &rendering);
  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
  quat_draw_descriptors(scene, draw, scene.material_textures(draw.constants.material_index))
      .push(context_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
  const shader::GpuBakeConstants constants{draw.constants, vec4(uv.min, uv.max)};
  vkCmdPushConstants(cmd, layout_.handle(),
                     VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                     sizeof(constants), &constants);
  vkCmdBindIndexBuffer(cmd, mesh.indices.handle(), 0, mesh.index_type);
  vkCmdDrawIndexed(cmd, mesh.index_count, 1, 0, 0, 0);
  vkCmdEndRendering(cmd);
  for (const gpu::Image* target : {&baked.position, &baked.orientation, &baked.area}) {
    gpu::transition_image(
        cmd, {target->handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kColorOutput,
              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
              VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
  }
}

BakedTexels SurfaceBaker::read_back(const BakedSurface& baked) const {
  const gpu::Buffer position = gpu::create_readback_buffer(context_, baked.position, 16);
  const gpu::Buffer orientation = gpu::create_readback_buffer(context_, baked.orientation, 16);
  const gpu::Buffer area = gpu::create_readback_buffer(context_, baked.area, 4);
  gpu::submit_and_wait(context_, "reading back a surface bake", [&](VkCommandBuffer cmd) {
    for (const gpu::Image* image : {&baked.position, &baked.orientation, &baked.area}) {
      gpu::transition_image(
          cmd, {image->handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    }
    gpu::record_readback(cmd, baked.position, position);
    gpu::record_readback(cmd, baked.orientation, orientation);
    gpu::record_readback(cmd, baked.area, area);
    for (const gpu::Image* image : {&baked.position, &baked.orientation, &baked.area}) {
      gpu::transition_image(
          cmd,
          {image->handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
           VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
           VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    }
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  std::vector<float> areas(size_t(baked.extent.width) * baked.extent.height);
  std::memcpy(areas.data(), area.mapped(), areas.size() * sizeof(float));
  return BakedTexels{gpu::vec4_pixels_from_readback(position, baked.extent),
                     gpu::vec4_pixels_from_readback(orientation, baked.extent), std::move(areas),
                     baked.extent};
}

}  // namespace versor::render
