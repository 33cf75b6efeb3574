#include "versor/gpu/lazy_pipeline.h"

namespace versor::gpu {

LazyPipeline::LazyPipeline(Context& context, const PipelineLayout& layout,
                           GraphicsPipelineDesc desc)
    : context_(context), layout_(layout), graphics_(std::move(desc)) {}

LazyPipeline::LazyPipeline(Context& context, const PipelineLayout& layout,
                           const ShaderModule& compute, std::string name,
                           std::vector<uint32_t> constants)
    : context_(context),
      layout_(layout),
      compute_(&compute),
      name_(std::move(name)),
      constants_(std::move(constants)) {}

LazyPipeline::LazyPipeline(const Program& program, GraphicsPipelineDesc desc)
    : LazyPipeline(program.context(), program.layout(), std::move(desc)) {}

LazyPipeline::LazyPipeline(const Program& program, std::string_view compute, std::string name,
                           std::vector<uint32_t> constants)
    : LazyPipeline(program.context(), program.layout(), program.shader(compute), std::move(name),
                   std::move(constants)) {}

VkPipeline LazyPipeline::handle() const {
  if (!pipeline_) {
    if (graphics_)
      pipeline_.emplace(context_, layout_, *graphics_);
    else
      pipeline_.emplace(context_, layout_, *compute_, name_, constants_);
  }
  return pipeline_->handle();
}

}  // namespace versor::gpu
