#include "versor/render/passes/shadowed_pipeline.h"

#include "shared/shadow.h"

namespace versor::render {

namespace {

gpu::GraphicsPipelineDesc with_lookups(gpu::GraphicsPipelineDesc desc, bool lookups) {
  desc.constants = {lookups ? 1u : 0u};  // VERSOR_SHADOW_LOOKUPS_CONSTANT is constant 0
  if (!lookups) desc.name += " (no shadows)";
  return desc;
}

}  // namespace

ShadowedPipeline::ShadowedPipeline(gpu::Context& context, const gpu::PipelineLayout& layout,
                                   const gpu::GraphicsPipelineDesc& desc)
    : with_(context, layout, with_lookups(desc, true)),
      without_(context, layout, with_lookups(desc, false)) {}

ShadowedPipeline::ShadowedPipeline(gpu::Context& context, const gpu::PipelineLayout& layout,
                                   const gpu::ShaderModule& compute, const std::string& name)
    : with_(context, layout, compute, name, {1u}),
      without_(context, layout, compute, name + " (no shadows)", {0u}) {}

VkPipeline ShadowedPipeline::handle(const GpuScene& scene) const {
  return (scene.shadows().plan().views.empty() ? without_ : with_).handle();
}

}  // namespace versor::render
