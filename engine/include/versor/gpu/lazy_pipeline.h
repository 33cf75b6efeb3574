// A pipeline made the first time it is bound: passes keep variants a frame may never need (the
// reference kind, one light against many, shadows on or off), and each build costs a CPU driver
// such as lavapipe tens of milliseconds.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "versor/gpu/pipeline.h"
#include "versor/gpu/program.h"

namespace versor::gpu {

class LazyPipeline {
 public:
  LazyPipeline(Context& context, const PipelineLayout& layout, GraphicsPipelineDesc desc);
  LazyPipeline(Context& context, const PipelineLayout& layout, const ShaderModule& compute,
               std::string name, std::vector<uint32_t> constants = {});
  // With `program`'s layout (and for compute, its shader `compute`); the program must outlive
  // this object.
  LazyPipeline(const Program& program, GraphicsPipelineDesc desc);
  LazyPipeline(const Program& program, std::string_view compute, std::string name,
               std::vector<uint32_t> constants = {});

  // Builds the pipeline on the first call; the shader modules must outlive this object.
  VkPipeline handle() const;

 private:
  Context& context_;
  const PipelineLayout& layout_;
  std::optional<GraphicsPipelineDesc> graphics_;
  const ShaderModule* compute_ = nullptr;
  std::string name_;
  std::vector<uint32_t> constants_;
  mutable std::optional<Pipeline> pipeline_;
};

}  // namespace versor::gpu
