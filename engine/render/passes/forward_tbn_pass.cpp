#include "versor/render/passes/forward_tbn_pass.h"

#include "versor/gpu/context.h"
#include "versor/render/passes/draw_bindings.h"
#include "versor/render/passes/draw_loop.h"

namespace versor::render {

ForwardTbnPass::ForwardTbnPass(gpu::Context& context, VkFormat color_format, VkFormat depth_format)
    : program_(tbn_draw_program(context, {"forward_tbn.vert", "forward_tbn.frag"})),
      culled_(program_, mesh_pipeline_desc(program_.shader("forward_tbn.vert"),
                                           program_.shader("forward_tbn.frag"), {color_format},
                                           depth_format, false, "forward reference")),
      double_sided_(program_,
                    mesh_pipeline_desc(program_.shader("forward_tbn.vert"),
                                       program_.shader("forward_tbn.frag"), {color_format},
                                       depth_format, true, "forward reference")) {}

void ForwardTbnPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent,
                            uint32_t view) const {
  record_draws(cmd, program_, scene, extent, view, culled_.handle(scene),
               double_sided_.handle(scene),
               [&](const GpuDraw& draw, const GpuMesh&, VkDescriptorSet textures) {
                 return tbn_draw_descriptors(scene, draw, textures);
               });
}

}  // namespace versor::render
