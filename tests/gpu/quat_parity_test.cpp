// quat.glsl against engine/math: every function of the shader include runs in a compute shader
// on random inputs, and each result is compared with the C++ core computing the same thing.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <map>
#include <vector>

#include "gpu_test.h"
#include "random_math.h"
#include "shared/quat_parity.h"
#include "versor/geometry/compact_vertices.h"
#include "versor/gpu/binding_list.h"
#include "versor/gpu/buffer.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/context.h"
#include "versor/gpu/pipeline.h"
#include "versor/gpu/shader.h"
#include "versor/math/compact_frame.h"
#include "versor/math/dual_quaternion.h"
#include "versor/math/perspective.h"
#include "versor/math/quaternion_packing.h"
#include "versor/math/tangent_frame.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor {
namespace {

using shader::ParityInput;
using shader::ParityOutput;
using QuatParityTest = test::GpuTest;

constexpr uint32_t kCases = 131072;

// Both sides compute in IEEE float32, but the GPU compiler may reorder, fuse (FMA) and use its own
// sqrt and division, so results differ by a few ulp per operation. The error is measured relative
// to (1 + |expected|) because positions reach ~50. The bound, 4e-6 (about 34 ulp at 1.0), leaves
// room over the worst measured case: the dual-quaternion blend, 2.5e-6, whose dual part is divided
// by the blended real part's length after about 40 dependent operations; every other function
// stays below 7e-7. A real mistake (a sign, a swapped product order) gives errors of order 1.
constexpr float kRelativeTolerance = 4e-6f;

// Every other case projects orthographically.
ParityInput make_input(test::RandomMath& random, bool orthographic) {
  ParityInput in{};
  in.quat_a = to_vec4(random.rotation());
  in.quat_b = to_vec4(random.rotation());
  in.vector = vec4(random.vector(10.0f), random.sign());
  const CompactFrame compact = encode_compact_frame(random.rotation());
  in.compact_frame = glm::uvec4(compact.bits, compact.negated ? 1u : 0u, 0u, 0u);
  // A random compact vertex of a random mesh box and UV range.
  CompactVertex v;
  for (uint16_t& code : v.position) code = uint16_t(random.uniform(0.0f, 65535.9f));
  v.flags = uint16_t(random.uniform(0.0f, 3.99f));
  v.frame = compact.bits;
  v.uv[0] = uint16_t(random.uniform(0.0f, 65535.9f));
  v.uv[1] = uint16_t(random.uniform(0.0f, 65535.9f));
  std::memcpy(&in.compact_vertex, &v, sizeof(v));
  in.compact_origin = vec4(random.vector(50.0f), 0.0f);
  in.compact_step = vec4(random.uniform(1e-6f, 1e-3f), random.uniform(1e-6f, 1e-3f),
                         random.uniform(1e-6f, 1e-3f), 0.0f);
  in.compact_uv_range = vec4(random.uniform(-3.0f, 1.0f), random.uniform(-3.0f, 1.0f),
                             random.uniform(1e-6f, 1e-4f), random.uniform(1e-6f, 1e-4f));
  const Spatial a = random.spatial();
  Spatial b = random.spatial();
  // The blend's hemisphere test must not sit on a knife edge where float noise picks the side.
  while (std::abs(glm::dot(a.rotation, b.rotation)) < 1e-3f) b.rotation = random.rotation();
  in.spatial_a = render::to_gpu(a);
  in.spatial_b = render::to_gpu(b);
  const float w = random.uniform(0.05f, 0.95f);
  in.weights = vec4(w, 1.0f - w, 0.0f, 0.0f);
  if (orthographic) {
    const float near_plane = random.uniform(0.0f, 1.0f);
    in.projection = Orthographic{random.uniform(0.1f, 10.0f), random.uniform(0.5f, 2.0f),
                                 near_plane, near_plane + random.uniform(1.0f, 100.0f)}
                        .shader_parameters();
  } else {
    in.projection = Perspective{random.uniform(0.3f, 2.0f), random.uniform(0.5f, 2.0f),
                                random.uniform(0.01f, 1.0f)}
                        .shader_parameters();
  }
  return in;
}

Spatial from_gpu(const shader::GpuSpatial& s) {
  return Spatial{from_vec4(s.rotation), vec3(s.position_scale), s.position_scale.w};
}

TEST_F(QuatParityTest, EveryQuatGlslFunctionMatchesTheCppCore) {
  test::RandomMath random(2024);
  std::vector<ParityInput> inputs(kCases);
  for (uint32_t i = 0; i < kCases; ++i) inputs[i] = make_input(random, i % 2 == 1);

  gpu::Context& ctx = context();
  gpu::Buffer input_buffer =
      gpu::create_buffer_with_data(ctx, std::span<const ParityInput>(inputs),
                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "parity inputs");
  gpu::Buffer output_buffer(ctx, sizeof(ParityOutput) * kCases, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                            gpu::MemoryUsage::readback, "parity outputs");
  // Every output starts as NaN (all bits set), so that a field the shader does not write fails.
  ASSERT_NE(output_buffer.mapped(), nullptr);
  std::memset(output_buffer.mapped(), 0xff, sizeof(ParityOutput) * kCases);
  gpu::ShaderModule shader(ctx, "quat_parity.comp");
  gpu::PipelineLayout layout(ctx, VERSOR_GPU_BINDINGS(VERSOR_PARITY_BINDINGS), 0, 0);
  gpu::Pipeline pipeline(ctx, layout, shader, "quat parity");
  gpu::submit_and_wait(ctx, "the quat.glsl parity dispatch", [&](VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
    gpu::DescriptorPush()
        .buffer(VERSOR_PARITY_BINDING_INPUTS, input_buffer.handle())
        .buffer(VERSOR_PARITY_BINDING_OUTPUTS, output_buffer.handle())
        .push(ctx, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout);
    vkCmdDispatch(cmd, kCases / VERSOR_PARITY_WORKGROUP_SIZE, 1, 1);
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                        VK_ACCESS_2_HOST_READ_BIT);
  });
  const auto* outputs = static_cast<const ParityOutput*>(output_buffer.mapped());

  size_t packed_mismatches = 0, compact_mismatches = 0;
  std::map<std::string, float> worst;
  std::map<std::string, uint32_t> worst_case;
  const auto check = [&](const char* name, uint32_t i, const vec4& gpu, const vec4& cpu) {
    const float error = glm::length(gpu - cpu) / (1.0f + glm::length(cpu));
    if (!(error <= worst[name])) {  // also catches NaN
      worst[name] = std::isnan(error) ? INFINITY : error;
      worst_case[name] = i;
    }
  };
  for (uint32_t i = 0; i < kCases; ++i) {
    const ParityInput& in = inputs[i];
    const ParityOutput& out = outputs[i];
    const quat a = from_vec4(in.quat_a), b = from_vec4(in.quat_b);
    const vec3 v(in.vector);
    const Spatial sa = from_gpu(in.spatial_a), sb = from_gpu(in.spatial_b);
    check("qmul", i, out.qmul_ab, to_vec4(a * b));
    check("qinv", i, out.qinv_a, to_vec4(glm::inverse(a)));
    check("qrot", i, out.qrot_a, vec4(rotate(a, v), 0));
    check("trans_for", i, out.trans_for_a, vec4(sa.apply_point(v), 0));
    check("trans_inv", i, out.trans_inv_a, vec4(sa.apply_inverse_point(v), 0));
    const Spatial combined = combine(sa, sb);
    check("spatial_combine.rotation", i, out.combine_ab.rotation, to_vec4(combined.rotation));
    check("spatial_combine.position_scale", i, out.combine_ab.position_scale,
          vec4(combined.position, combined.scale));
    const DualQuat dqa = dual_quat_from_spatial(sa), dqb = dual_quat_from_spatial(sb);
    check("dq_apply", i, out.dq_apply_a, vec4(apply(dqa, v * sa.scale), 0));
    const std::array transforms{dqa, dqb};
    const std::array weights{in.weights.x, in.weights.y};
    check("dq_blend", i, out.dq_blend_ab, vec4(apply(blend(transforms, weights), v), 0));
    const TangentFrame frame{a, in.vector.w};
    check("qtangent_from_object", i, out.to_tangent, vec4(frame.to_tangent(v), 0));
    check("qtangent_to_object", i, out.from_tangent, vec4(frame.from_tangent(v), 0));
    check("project_view", i, out.projected, project_view(in.projection, v));
    check("qtangent_with_normal", i, out.with_normal,
          to_vec4(with_normal(frame, glm::normalize(v)).rotation));
    const quat compact =
        decode_compact_frame(CompactFrame{in.compact_frame.x, in.compact_frame.y != 0});
    // The same floats: equal values (a zero may come back as -0 on one side and +0 on the other).
    compact_mismatches += out.compact_frame != to_vec4(compact);
    check("decode_compact_frame", i, out.compact_frame, to_vec4(compact));
    CompactVertex vertex;
    std::memcpy(&vertex, &in.compact_vertex, sizeof(vertex));
    shader::GpuCompactRanges ranges{};
    ranges.position_origin = in.compact_origin;
    ranges.position_step = in.compact_step;
    const vec4 position(decode_compact_position(vertex, ranges),
                        (vertex.flags & VERSOR_COMPACT_FLAG_MIRRORED) != 0 ? -1.0f : 1.0f);
    const vec4 quaternion = to_vec4(decode_compact_frame(
        CompactFrame{vertex.frame, (vertex.flags & VERSOR_COMPACT_FLAG_NEGATED) != 0}));
    const vec4 uv(decode_compact_uv(uint32_t(vertex.uv[0]) | uint32_t(vertex.uv[1]) << 16,
                                    in.compact_uv_range),
                  0.0f, 0.0f);
    compact_mismatches += out.compact_position != position;
    compact_mismatches += out.compact_quaternion != quaternion;
    compact_mismatches += out.compact_uv != uv;
    check("decode_compact_position", i, out.compact_position, position);
    check("decode_compact_uv", i, out.compact_uv, uv);
    const uint32_t bits = pack_frame_32(frame);
    packed_mismatches += out.packed_frame.x != bits;
    check("unpack_frame_32", i, out.unpacked_frame,
          to_vec4(unpack_frame_32(out.packed_frame.x).rotation));
  }
  // The packing quantizes: a component that lands within float rounding of a step boundary may
  // round the other way on the GPU. That must stay rare; the unpacked frames are compared above.
  std::printf("pack_frame_32: %zu of %u cases differ in some bit from the C++ packing\n",
              packed_mismatches, kCases);
  EXPECT_LT(packed_mismatches, kCases / 1000);
  // The compact vertex frame's decoder is one multiply and one subtract per component, a sum of
  // squares and a square root, marked precise in GLSL: on this driver it gives the same floats.
  std::printf(
      "compact decoding (frame, vertex position, handedness, quaternion and UV): %zu of %u "
      "cases differ in some value from the C++ decoder\n",
      compact_mismatches, kCases);
  EXPECT_EQ(compact_mismatches, 0u);
  std::printf("quat.glsl vs engine/math on %u random cases, error relative to (1 + |expected|):\n",
              kCases);
  for (const auto& [name, error] : worst) {
    std::printf("  %-32s max %.3g (case %u)\n", name.c_str(), error, worst_case[name]);
    EXPECT_LE(error, kRelativeTolerance) << name << ", case " << worst_case[name];
  }
  // That every output was written is shown by the NaN fill above: an unwritten field is NaN and
  // fails its tolerance.
}

}  // namespace
}  // namespace versor
