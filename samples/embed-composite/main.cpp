// Compositing: an application draws its own frame (a backdrop and panels) and places into it two
// pictures Versor recorded into images the application owns: the scene through the quaternion
// pipeline and through the reference pipeline, side by side. Headless; writes a PNG.
//   versor-embed-composite [MODEL.gltf] [--out F.png] [--validation]
#include <cstdio>
#include <cstring>
#include <string>

#include "command_line.h"
#include "validation_status.h"
#include "versor/error.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/readback.h"
#include "versor/renderer.h"

namespace {

constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_SRGB;
constexpr VkExtent2D kFrame{960, 400}, kView{440, 330};

versor::gpu::Image make_image(versor::gpu::Context& context, VkExtent2D extent, const char* name) {
  return versor::gpu::Image(
      context,
      versor::gpu::ImageDesc{extent, kFormat,
                             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                 VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                             VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_1_BIT, name});
}

// The application's own draw: its backdrop and two panel frames, with dynamic rendering.
void draw_backdrop(VkCommandBuffer cmd, const versor::gpu::Image& frame) {
  versor::gpu::transition_image(
      cmd,
      {frame.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
       VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
       VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = frame.view();
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{0.02f, 0.02f, 0.03f, 1.0f}};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, kFrame};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  vkCmdBeginRendering(cmd, &rendering);
  const VkClearAttachment panel{VK_IMAGE_ASPECT_COLOR_BIT, 0, {{{0.9f, 0.55f, 0.1f, 1.0f}}}};
  const VkClearRect rects[] = {{{{20, 25}, {kView.width + 20, kView.height + 20}}, 0, 1},
                               {{{490, 25}, {kView.width + 20, kView.height + 20}}, 0, 1}};
  vkCmdClearAttachments(cmd, 1, &panel, 2, rects);
  vkCmdEndRendering(cmd);
  versor::gpu::transition_image(
      cmd, {frame.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
            VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
            VK_ACCESS_2_TRANSFER_WRITE_BIT});
}

// Versor's picture (TRANSFER_SRC_OPTIMAL, as Renderer::record left it) into the frame at x, y.
void place(VkCommandBuffer cmd, const versor::gpu::Image& view, const versor::gpu::Image& frame,
           int32_t x, int32_t y) {
  VkImageCopy region{};
  region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstOffset = {x, y, 0};
  region.extent = {kView.width, kView.height, 1};
  vkCmdCopyImage(cmd, view.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, frame.handle(),
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

}  // namespace

int main(int argc, char** argv) {
  std::string model, out = "composite.png";
  versor::RendererOptions options;
  constexpr const char* kProgram = "versor-embed-composite";
  versor::cli::for_each_argument(
      argc, argv, kProgram,
      "usage: versor-embed-composite [MODEL.gltf|.glb|.vsr] [--out F.png] [--validation]\n", 1,
      [&](const std::string& arg, auto value) {
        if (arg == "--out") {
          out = value();
        } else if (arg == "--validation") {
          options.validation = true;
        } else if (arg == "--headless") {  // always headless; accepted as versor-view accepts it
        } else if (!arg.empty() && arg[0] != '-' && model.empty()) {
          model = arg;
        } else {
          versor::cli::usage_error(kProgram, "unknown argument '" + arg + "'", 1);
        }
      });
  return versor::cli::run_reporting_errors(kProgram, [&] {
    versor::Renderer renderer(options);
    if (!model.empty()) renderer.load_scene(model);
    versor::gpu::Context& context = renderer.context();
    const versor::gpu::Image frame = make_image(context, kFrame, "application frame");
    const versor::gpu::Image quat = make_image(context, kView, "quaternion view");
    const versor::gpu::Image tbn = make_image(context, kView, "reference view");
    const versor::gpu::Buffer pixels = versor::gpu::create_readback_buffer(context, frame);
    versor::gpu::submit_and_wait(context, "compositing", [&](VkCommandBuffer cmd) {
      for (const auto& [image, kind] : {std::pair{&quat, versor::render::TangentPath::quat},
                                        std::pair{&tbn, versor::render::TangentPath::tbn}}) {
        renderer.options().tangents = kind;
        renderer.record(cmd, versor::TargetImage{image->handle(), image->view(), kFormat, kView,
                                                 VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, true});
        // record() writes per-frame data when called: submit before recording the next frame
        // of a scene whose camera or lights change. Both views here share them.
      }
      draw_backdrop(cmd, frame);
      place(cmd, quat, frame, 30, 35);
      place(cmd, tbn, frame, 500, 35);
      versor::gpu::transition_image(
          cmd, {frame.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_TRANSFER_READ_BIT});
      versor::gpu::record_readback(cmd, frame, pixels);
      versor::gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    versor::gpu::write_png(out, versor::gpu::rgba_image_from_readback(pixels, kFrame));
    std::printf("wrote %s: Versor %s, quaternion (left) and reference (right) pipelines\n",
                out.c_str(), versor::version());
    return versor::cli::validation_exit_status(context);
  });
}
