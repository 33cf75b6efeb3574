#include "versor/render/frame/scene_passes.h"

#include "versor/render/resources/transmission_source.h"

#include <string>

#include "versor/error.h"
#include "versor/gpu/commands.h"
#include "versor/math/tone_mapping.h"

namespace versor::render {

namespace {

constexpr VkPipelineStageFlags2 kDepthStages =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkPipelineStageFlags2 kColorOutput = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

// The depth target is reused frame after frame: wait for the previous frame's depth tests and,
// on the deferred path, its lighting pass's reads.
void begin_depth(VkCommandBuffer cmd, VkImage depth) {
  gpu::transition_image(cmd, {depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                              VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kDepthStages | kCompute,
                              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kDepthStages,
                              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
}

VkRenderingAttachmentInfo depth_attachment(VkImageView view, bool keep) {
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = view;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = keep ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {0.0f, 0};  // reverse-Z: 0 is infinitely far
  return depth;
}

VkRenderingAttachmentInfo color_attachment(VkImageView view, VkClearColorValue clear) {
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = view;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = clear;
  return color;
}

void begin_rendering(VkCommandBuffer cmd, VkExtent2D extent,
                     const std::vector<VkRenderingAttachmentInfo>& colors,
                     const VkRenderingAttachmentInfo& depth) {
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = uint32_t(colors.size());
  rendering.pColorAttachments = colors.data();
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &rendering);
}

// The colour target's last transition: to its final layout, visible to a copy or to presentation.
void finish_color(VkCommandBuffer cmd, const FrameTargets& t, VkImageLayout from,
                  VkPipelineStageFlags2 stage, VkAccessFlags2 access) {
  const bool present = t.color_final_layout == VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  gpu::transition_image(
      cmd, {t.color_image, VK_IMAGE_ASPECT_COLOR_BIT, from, t.color_final_layout, stage, access,
            present ? VK_PIPELINE_STAGE_2_NONE : VK_PIPELINE_STAGE_2_COPY_BIT,
            present ? VK_ACCESS_2_NONE : VK_ACCESS_2_TRANSFER_READ_BIT});
}

std::string extent_text(VkExtent2D e) {
  return std::to_string(e.width) + "x" + std::to_string(e.height);
}

}  // namespace

ScenePasses::ScenePasses(gpu::Context& context, VkFormat color_format)
    : morph_(context),
      skinning_(context),
      shadow_(context),
      forward_(context, color_format),
      reference_(context, color_format, kDepthFormat),
      background_(context, color_format, kDepthFormat),
      blend_(context, color_format, kDepthFormat),
      points_lines_(context, color_format, kDepthFormat),
      gbuffer_(context),
      lighting_(context),
      culling_(context),
      pyramid_(context) {}

void ScenePasses::record(VkCommandBuffer cmd, const GpuScene& scene, const FrameTargets& t,
                         TangentPath tangents, LightingPath path, const Overlay& overlay,
                         gpu::Timestamps* timestamps) const {
  const auto mark = [&](const char* name) {
    if (timestamps) timestamps->mark(cmd, name);
  };
  const auto prepare = [&] {
    morph_.record(cmd, scene);
    if (!scene.morphed().empty()) mark("morph targets");
    skinning_.record(cmd, scene, tangents);
    if (!scene.skinned().empty()) mark("skinning");
    shadow_.record(cmd, scene, tangents, overlay.cast);
    if (!scene.shadows().plan().views.empty()) mark("shadows");
    record_camera_culling(cmd, scene, t);
    if (scene.culling()) mark("culling");
  };
  if (scene.has_transmission() && !t.transmission)
    throw Error("scene '" + scene.name() +
                "' has transmissive materials (KHR_materials_transmission), which read the opaque "
                "scene back from the target, and this target cannot be read (it needs "
                "TRANSFER_SRC usage: TargetImage::readable)");
  // The camera's visibility is written in this frame for the next (VERSOR_CULL_FIRST or _LATE).
  const auto note_visibility = [&] {
    if (occlusion_wanted(scene, t)) scene.batches().note_camera_visibility();
  };
  if (path == LightingPath::forward) {
    prepare();
    record_forward(cmd, scene, t, tangents, overlay, timestamps);
    return note_visibility();
  }
  if (!t.gbuffer) throw Error("the deferred path needs a G-buffer, and this target has none");
  if (t.gbuffer->extent().width != t.extent.width ||
      t.gbuffer->extent().height != t.extent.height) {
    throw Error("the G-buffer is " + extent_text(t.gbuffer->extent()) + " but the target is " +
                extent_text(t.extent));
  }
  if (scene.shading_pair_count() > VERSOR_MAX_SHADING_SLOTS) {
    throw Error("scene '" + scene.name() + "' has " + std::to_string(scene.shading_pair_count()) +
                " distinct (specular, shininess, iridescence ior) triples; the deferred G-buffer names at most " +
                std::to_string(VERSOR_MAX_SHADING_SLOTS));
  }
  prepare();
  record_deferred(cmd, scene, t, tangents, overlay, timestamps);
  note_visibility();
}

bool ScenePasses::occludes(const GpuScene& scene, const FrameTargets& t) {
  return occlusion_wanted(scene, t) && scene.batches().camera_visibility_known();
}

bool ScenePasses::occlusion_wanted(const GpuScene& scene, const FrameTargets& t) {
  return scene.culling() && scene.view_options().occlusion &&
         scene.batches().candidates() >= scene.view_options().occlusion_min_copies && t.pyramid &&
         t.pyramid->extent().width == t.extent.width &&
         t.pyramid->extent().height == t.extent.height;
}

void ScenePasses::record_camera_culling(VkCommandBuffer cmd, const GpuScene& scene,
                                        const FrameTargets& t) const {
  if (!scene.culling()) return;
  const bool occlusion = occludes(scene, t);
  // A first frame has no earlier depth to test against: it costs what frustum culling costs,
  // and what it keeps is what the next frame's early phase draws.
  const bool first = !occlusion && occlusion_wanted(scene, t);
  culling_.record(cmd, scene, DrawBatches::kCameraView, scene.camera_to_world(),
                  scene.camera_projection(), t.extent.height,
                  occlusion ? VERSOR_CULL_EARLY
                  : first   ? VERSOR_CULL_FIRST
                            : VERSOR_CULL_FRUSTUM,
                  occlusion ? t.pyramid : nullptr);
  if (!occlusion) culling_.clear(cmd, scene, DrawBatches::kCameraLateView);
}

void ScenePasses::record_transparent_and_overlay(VkCommandBuffer cmd, const GpuScene& scene,
                                                 const FrameTargets& t, TangentPath tangents,
                                                 const Overlay& overlay,
                                                 gpu::Timestamps* timestamps) const {
  const auto mark = [&](const char* name) {
    if (timestamps) timestamps->mark(cmd, name);
  };
  if (scene.has_transmission() && !scene.blended_order().empty()) {
    // The opaque scene's picture as the transmissive surfaces see through them.
    vkCmdEndRendering(cmd);
    t.transmission->record_copy(cmd, t.color_image);
    mark("transmission copy");
    VkRenderingAttachmentInfo color = color_attachment(t.color, {});
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    VkRenderingAttachmentInfo depth = depth_attachment(t.depth, false);
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    begin_rendering(cmd, t.extent, {color}, depth);
  }
  blend_.record(cmd, scene, t.extent, tangents, t.transmission);
  mark("transparent");
  for (const OverlayLayer& layer : overlay.layers) {
    layer.draw(cmd, t.extent);
    mark(layer.name.c_str());
  }
  vkCmdEndRendering(cmd);
  finish_color(cmd, t, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kColorOutput,
               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
}

void ScenePasses::record_late_culling(VkCommandBuffer cmd, const GpuScene& scene,
                                      const FrameTargets& t) const {
  gpu::transition_image(
      cmd, {t.depth_image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kDepthStages,
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kCompute,
            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
  pyramid_.record(cmd, t.depth, *t.pyramid);
  culling_.record(cmd, scene, DrawBatches::kCameraLateView, scene.camera_to_world(),
                  scene.camera_projection(), t.extent.height, VERSOR_CULL_LATE, t.pyramid);
  gpu::transition_image(
      cmd, {t.depth_image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
            VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kCompute, VK_ACCESS_2_NONE, kDepthStages,
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
  // The late draws load what the early ones wrote into the colour targets.
  gpu::memory_barrier(
      cmd, kColorOutput, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kColorOutput,
      VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
}

void ScenePasses::record_forward(VkCommandBuffer cmd, const GpuScene& scene, const FrameTargets& t,
                                 TangentPath tangents, const Overlay& overlay,
                                 gpu::Timestamps* timestamps) const {
  const auto mark = [&](const char* name) {
    if (timestamps) timestamps->mark(cmd, name);
  };
  gpu::transition_image(
      cmd, {t.color_image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
            VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kColorOutput, VK_ACCESS_2_NONE, kColorOutput,
            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
  begin_depth(cmd, t.depth_image);
  const bool occlusion = occludes(scene, t);
  // The flat background is the clear colour, tone mapped here as the shaders map what they draw.
  const ViewOptions& options = scene.view_options();
  const vec3 clear = tone_map(options.background, options.exposure_ev, options.tone_mapping);
  VkRenderingAttachmentInfo color = color_attachment(t.color, {{clear.r, clear.g, clear.b, 1.0f}});
  begin_rendering(cmd, t.extent, {color}, depth_attachment(t.depth, occlusion));
  const auto opaque = [&](uint32_t view) {
    if (tangents == TangentPath::quat)
      forward_.record(cmd, scene, t.extent, view);
    else
      reference_.record(cmd, scene, t.extent, view);
  };
  opaque(DrawBatches::kCameraView);
  mark("forward");
  if (occlusion) {
    // What the camera saw last frame is drawn; the rest is tested against its depth.
    vkCmdEndRendering(cmd);
    record_late_culling(cmd, scene, t);
    mark("occlusion culling");
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    VkRenderingAttachmentInfo depth = depth_attachment(t.depth, false);
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    begin_rendering(cmd, t.extent, {color}, depth);
    opaque(DrawBatches::kCameraLateView);
    mark("forward, late");
  }
  points_lines_.record(cmd, scene, t.extent);
  // A flat background is the clear colour; the environment needs the background pass.
  if (scene.view_options().environment_background) background_.record(cmd, scene, t.extent);
  mark("points, lines, background");
  record_transparent_and_overlay(cmd, scene, t, tangents, overlay, timestamps);
}

void ScenePasses::record_deferred(VkCommandBuffer cmd, const GpuScene& scene, const FrameTargets& t,
                                  TangentPath tangents, const Overlay& overlay,
                                  gpu::Timestamps* timestamps) const {
  const auto mark = [&](const char* name) {
    if (timestamps) timestamps->mark(cmd, name);
  };
  const GBuffer& g = *t.gbuffer;
  const std::vector<const gpu::Image*> targets = g.targets(tangents);
  // G-buffer targets: the previous frame's lighting pass read them (and its blit the lit one).
  std::vector<VkRenderingAttachmentInfo> colors;
  for (const gpu::Image* target : targets) {
    gpu::transition_image(
        cmd, {target->handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kCompute | VK_PIPELINE_STAGE_2_BLIT_BIT,
              VK_ACCESS_2_NONE, kColorOutput, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    colors.push_back(color_attachment(target->view(), {}));
  }
  begin_depth(cmd, t.depth_image);
  begin_rendering(cmd, t.extent, colors, depth_attachment(t.depth, true));
  gbuffer_.record(cmd, scene, t.extent, tangents, DrawBatches::kCameraView);
  vkCmdEndRendering(cmd);
  mark("G-buffer");
  if (occludes(scene, t)) {
    // What the camera saw last frame is in the G-buffer; the rest is tested against its depth.
    record_late_culling(cmd, scene, t);
    mark("occlusion culling");
    for (VkRenderingAttachmentInfo& c : colors) c.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    VkRenderingAttachmentInfo depth = depth_attachment(t.depth, true);
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    begin_rendering(cmd, t.extent, colors, depth);
    gbuffer_.record(cmd, scene, t.extent, tangents, DrawBatches::kCameraLateView);
    vkCmdEndRendering(cmd);
    mark("G-buffer, late");
  }

  // G-buffer and depth to the lighting pass, which reads the lit target's emissive light and
  // writes the lit colour over it.
  for (const gpu::Image* target : targets) {
    const bool lit = target == &g.lit();
    gpu::transition_image(
        cmd, {target->handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
              lit ? VK_IMAGE_LAYOUT_GENERAL : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
              kColorOutput, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kCompute,
              lit ? VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT
                  : VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
  }
  gpu::transition_image(
      cmd, {t.depth_image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kDepthStages,
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kCompute,
            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
  lighting_.record(cmd, scene, g, t.depth, tangents);
  mark("lighting");

  // The lit image onto the colour target: the blit converts to the target's format (sRGB).
  gpu::transition_image(
      cmd, {g.lit().handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL,
            VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
            VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
  // Chained to a swapchain acquire semaphore waited on at COLOR_ATTACHMENT_OUTPUT.
  gpu::transition_image(cmd, {t.color_image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                              VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kColorOutput, VK_ACCESS_2_NONE,
                              VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
  VkImageBlit region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstSubresource = region.srcSubresource;
  region.srcOffsets[1] = {int32_t(t.extent.width), int32_t(t.extent.height), 1};
  region.dstOffsets[1] = region.srcOffsets[1];
  vkCmdBlitImage(cmd, g.lit().handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, t.color_image,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);
  mark("lit picture to the target");
  if (!overlay && scene.blended_order().empty() && scene.points_and_lines().empty()) {
    finish_color(cmd, t, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT);
    return;
  }
  // Points and lines, blended surfaces, then the overlay, draw onto the lit picture, depth-tested
  // against the G-buffer pass's depth.
  gpu::transition_image(
      cmd, {t.color_image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
            VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
            VK_ACCESS_2_TRANSFER_WRITE_BIT, kColorOutput,
            VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
  gpu::transition_image(
      cmd, {t.depth_image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
            VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kCompute, VK_ACCESS_2_NONE, kDepthStages,
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
  VkRenderingAttachmentInfo color = color_attachment(t.color, {});
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  VkRenderingAttachmentInfo depth = depth_attachment(t.depth, false);
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  begin_rendering(cmd, t.extent, {color}, depth);
  points_lines_.record(cmd, scene, t.extent);  // unlit, so not in the G-buffer
  mark("points, lines");
  record_transparent_and_overlay(cmd, scene, t, tangents, overlay, timestamps);
}

}  // namespace versor::render
