// The viewer's panel drawn by Versor's own pass: Dear ImGui's draw lists (ImDrawData) recorded
// over the frame with one pipeline (shaders/panel.vert.glsl, panel.frag.glsl), vertices pulled
// from a storage buffer in ImGui's own layout (shared/panel.h), one font texture, a scissor per
// command. One vertex and index buffer per frame in flight, grown when a frame needs more.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include <imgui.h>

#include "versor/gpu/buffer.h"
#include "versor/gpu/image.h"
#include "versor/gpu/pipeline.h"
#include "versor/gpu/shader.h"
#include "versor/gpu/texture.h"

class PanelPass {
 public:
  // Uploads ImGui's font atlas (the current context's). Throws versor::Error when a shader is
  // missing or the device cannot make the pipeline or the texture.
  PanelPass(versor::gpu::Context& context, VkFormat color_format, uint32_t frames_in_flight);

  // Records `data` for frame slot `slot` (whose previous use the GPU has finished). Inside
  // dynamic rendering on a colour target of the pass's format and the scene's depth target,
  // which the panel neither tests nor writes.
  void record(VkCommandBuffer cmd, const ImDrawData& data, VkExtent2D extent, uint32_t slot);

 private:
  struct FrameBuffers {
    versor::gpu::Buffer vertices, indices;
  };
  versor::gpu::Context& context_;
  versor::gpu::ShaderModule vertex_, fragment_;
  versor::gpu::PipelineLayout layout_;
  versor::gpu::Pipeline pipeline_;
  versor::gpu::Image font_;
  versor::gpu::Sampler sampler_;
  std::vector<FrameBuffers> frames_;
};
