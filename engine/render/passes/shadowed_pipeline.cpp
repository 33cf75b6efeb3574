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

ShadowedPipeline::ShadowedPipeline(const gpu::Program& program,
                                   const gpu::GraphicsPipelineDesc& desc)
    : with_(program, with_lookups(desc, true)), without_(program, with_lookups(desc, false)) {}

ShadowedPipeline::ShadowedPipeline(const gpu::Program& program, std::string_view compute,
                                   const std::string& name)
    : with_(program, compute, name, {1u}),
      without_(program, compute, name + " (no shadows)", {0u}) {}

VkPipeline ShadowedPipeline::handle(const GpuScene& scene) const {
  return (scene.shadows().plan().views.empty() ? without_ : with_).handle();
}

}  // namespace versor::render
