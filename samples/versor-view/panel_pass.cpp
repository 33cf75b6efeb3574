#include "panel_pass.h"

#include <algorithm>
#include <cstring>

#include "shared/panel.h"
#include "versor/gpu/binding_list.h"
#include "versor/render/passes/forward_pass.h"

namespace {

constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

static_assert(sizeof(ImDrawVert) == VERSOR_PANEL_VERTEX_WORDS * 4, "ImGui's vertex layout");
static_assert(sizeof(ImDrawIdx) == 2, "16-bit ImGui indices");

versor::gpu::GraphicsPipelineDesc panel_desc(const versor::gpu::ShaderModule& vertex,
                                             const versor::gpu::ShaderModule& fragment,
                                             VkFormat color_format) {
  versor::gpu::GraphicsPipelineDesc d;
  d.vertex = &vertex;
  d.fragment = &fragment;
  d.color_formats = {color_format};
  d.depth_format = versor::render::ForwardPass::kDepthFormat;
  d.cull_mode = VK_CULL_MODE_NONE;
  d.depth_compare = VK_COMPARE_OP_ALWAYS;  // over everything
  d.depth_write = false;
  d.blend = true;
  d.name = "panel";
  return d;
}

versor::gpu::Image font_atlas(versor::gpu::Context& context) {
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  versor::gpu::TextureUpload upload;
  upload.width = uint32_t(width);
  upload.height = uint32_t(height);
  upload.rgba = pixels;
  upload.srgb = false;  // white with coverage in alpha
  upload.mipmaps = false;
  upload.name = "panel font";
  return versor::gpu::upload_texture(context, upload);
}

versor::gpu::SamplerDesc font_sampler() {
  versor::gpu::SamplerDesc d;
  d.mipmaps = false;
  d.wrap_u = d.wrap_v = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  return d;
}

}  // namespace

PanelPass::PanelPass(versor::gpu::Context& context, VkFormat color_format,
                     uint32_t frames_in_flight)
    : context_(context),
      vertex_(context, "panel.vert"),
      fragment_(context, "panel.frag"),
      layout_(context, VERSOR_GPU_BINDINGS(VERSOR_PANEL_BINDINGS),
              sizeof(versor::shader::GpuPanelDraw), kStages),
      pipeline_(context, layout_, panel_desc(vertex_, fragment_, color_format)),
      font_(font_atlas(context)),
      sampler_(context, font_sampler()),
      frames_(std::max(frames_in_flight, 1u)) {}

void PanelPass::record(VkCommandBuffer cmd, const ImDrawData& data, VkExtent2D extent,
                       uint32_t slot) {
  if (data.TotalVtxCount == 0) return;
  FrameBuffers& frame = frames_[slot % frames_.size()];
  const VkDeviceSize vertex_bytes = VkDeviceSize(data.TotalVtxCount) * sizeof(ImDrawVert);
  const VkDeviceSize index_bytes = VkDeviceSize(data.TotalIdxCount) * sizeof(ImDrawIdx);
  // Grown by half again, so that a panel that grows a little does not make a buffer each frame.
  if (frame.vertices.size() < vertex_bytes)
    frame.vertices =
        versor::gpu::Buffer(context_, vertex_bytes * 3 / 2, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                            versor::gpu::MemoryUsage::upload, "panel vertices");
  if (frame.indices.size() < index_bytes)
    frame.indices =
        versor::gpu::Buffer(context_, index_bytes * 3 / 2, VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                            versor::gpu::MemoryUsage::upload, "panel indices");
  auto* vertices = static_cast<ImDrawVert*>(frame.vertices.mapped());
  auto* indices = static_cast<ImDrawIdx*>(frame.indices.mapped());
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList& list = *data.CmdLists[n];
    std::memcpy(vertices, list.VtxBuffer.Data, size_t(list.VtxBuffer.Size) * sizeof(ImDrawVert));
    std::memcpy(indices, list.IdxBuffer.Data, size_t(list.IdxBuffer.Size) * sizeof(ImDrawIdx));
    vertices += list.VtxBuffer.Size;
    indices += list.IdxBuffer.Size;
  }

  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
  versor::gpu::DescriptorPush push;
  push.buffer(VERSOR_PANEL_BINDING_VERTICES, frame.vertices.handle())
      .image(VERSOR_PANEL_BINDING_FONT, font_.view(), sampler_.handle());
  push.push(context_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
  vkCmdBindIndexBuffer(cmd, frame.indices.handle(), 0, VK_INDEX_TYPE_UINT16);
  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  const ImVec2 scale(2.0f / data.DisplaySize.x, 2.0f / data.DisplaySize.y);
  versor::shader::GpuPanelDraw constants{
      versor::vec4(scale.x, scale.y, -1.0f - data.DisplayPos.x * scale.x,
                   -1.0f - data.DisplayPos.y * scale.y),
      glm::uvec4(0u)};
  // ImGui's pixels may differ from the framebuffer's (a scaled display): clip rects scale too.
  const ImVec2 to_pixels(float(extent.width) / data.DisplaySize.x,
                         float(extent.height) / data.DisplaySize.y);
  uint32_t first_vertex = 0, first_index = 0;
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList& list = *data.CmdLists[n];
    constants.first.x = first_vertex;
    vkCmdPushConstants(cmd, layout_.handle(), kStages, 0, sizeof(constants), &constants);
    for (const ImDrawCmd& c : list.CmdBuffer) {
      if (c.UserCallback) continue;  // the viewer's panel adds none
      const float x0 = std::max((c.ClipRect.x - data.DisplayPos.x) * to_pixels.x, 0.0f);
      const float y0 = std::max((c.ClipRect.y - data.DisplayPos.y) * to_pixels.y, 0.0f);
      const float x1 =
          std::min((c.ClipRect.z - data.DisplayPos.x) * to_pixels.x, float(extent.width));
      const float y1 =
          std::min((c.ClipRect.w - data.DisplayPos.y) * to_pixels.y, float(extent.height));
      if (x1 <= x0 || y1 <= y0) continue;
      const VkRect2D scissor{{int32_t(x0), int32_t(y0)}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
      vkCmdSetScissor(cmd, 0, 1, &scissor);
      // Indices count from the list's first vertex (the push constant), not from 0.
      vkCmdDrawIndexed(cmd, c.ElemCount, 1, first_index + c.IdxOffset, int32_t(c.VtxOffset), 0);
    }
    first_vertex += uint32_t(list.VtxBuffer.Size);
    first_index += uint32_t(list.IdxBuffer.Size);
  }
}
