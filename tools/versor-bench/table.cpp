#include "table.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cpu_math.h"
#include "measurements.h"
#include "shared/bench_transforms.h"
#include "versor/error.h"
#include "versor/geometry/compact_vertices.h"
#include "versor/gpu/binding_list.h"
#include "versor/gpu/buffer.h"
#include "versor/gpu/pipeline.h"
#include "versor/gpu/shader.h"
#include "versor/math/quaternion.h"
#include "versor/math/spatial.h"
#include "versor/math/tangent_frame.h"
#include "versor/render/resources/gbuffer.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/scene/animation.h"
#include "versor/scene/default_scene.h"

namespace versor::bench {

namespace {

// Random unit spatials for the GPU chains (scale 1: the shader's chains do not reset it).
std::vector<Spatial> random_spatials(size_t count) {
  std::mt19937 random(5);
  std::normal_distribution<float> n(0.0f, 1.0f);
  std::vector<Spatial> spatials;
  for (size_t i = 0; i < count; ++i) {
    const quat q = glm::normalize(quat(n(random), n(random), n(random), n(random)));
    spatials.push_back(Spatial{q, vec3(n(random), n(random), n(random)), 1.0f});
  }
  return spatials;
}

// ---- GPU: chains of dependent operations in a compute shader, timed by timestamps ----

std::map<int, double> run_gpu(gpu::Context& context, bool short_run) {
  const uint32_t count = short_run ? 4096 : 65536, iterations = 64;
  std::vector<shader::GpuSpatial> spatials;
  std::vector<glm::mat4> matrices;
  const std::vector<Spatial> random = random_spatials(1024);
  for (uint32_t i = 0; i < 2 * count; ++i) {
    const Spatial& s = random[i & 1023];
    spatials.push_back(render::to_gpu(s));
    matrices.push_back(to_mat4(s));
  }
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  const gpu::Buffer spatial_buffer = gpu::create_buffer_with_data(
      context, std::span<const shader::GpuSpatial>(spatials), storage, "bench spatials");
  const gpu::Buffer matrix_buffer = gpu::create_buffer_with_data(
      context, std::span<const glm::mat4>(matrices), storage, "bench matrices");
  const gpu::Buffer output(context, VkDeviceSize(count) * sizeof(vec4), storage,
                           gpu::MemoryUsage::device_local, "bench output");
  const gpu::ShaderModule shader(context, "bench_transforms.comp");
  constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
  const gpu::PipelineLayout layout(context, VERSOR_GPU_BINDINGS(VERSOR_BENCH_BINDINGS),
                                   sizeof(shader::GpuBenchConstants), kCompute);
  const gpu::Pipeline pipeline(context, layout, shader, "bench transforms");
  GpuTimer timer(context);
  std::map<int, std::vector<double>> samples;
  for (int run = -1; run < (short_run ? 2 : 9); ++run) {
    for (int mode = 0; mode < 4; ++mode) {
      const double ms = timer.measure_ms("benchmarking transforms", [&](VkCommandBuffer cmd) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
        gpu::DescriptorPush push;
        push.buffer(VERSOR_BENCH_BINDING_SPATIALS, spatial_buffer.handle())
            .buffer(VERSOR_BENCH_BINDING_MATRICES, matrix_buffer.handle())
            .buffer(VERSOR_BENCH_BINDING_OUTPUT, output.handle());
        push.push(context, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout);
        const shader::GpuBenchConstants constants{uint32_t(mode), iterations, count, 0};
        vkCmdPushConstants(cmd, layout.handle(), kCompute, 0, sizeof(constants), &constants);
        vkCmdDispatch(cmd, (count + VERSOR_BENCH_WORKGROUP_SIZE - 1) / VERSOR_BENCH_WORKGROUP_SIZE,
                      1, 1);
      });
      if (run >= 0) samples[mode].push_back(ms);
    }
  }
  std::map<int, double> ns;  // per operation
  for (auto& [mode, ms] : samples) ns[mode] = median(ms) * 1e6 / (double(count) * iterations);
  return ns;
}

// Largest rotation angle between nlerp and slerp of two keys `apart` degrees apart, over t.
double nlerp_error_degrees(float apart) {
  const quat a(1, 0, 0, 0), b = glm::angleAxis(glm::radians(apart), vec3(0, 0, 1));
  double worst = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const float t = float(i) / 1000.0f;
    worst = std::max(worst,
                     double(glm::degrees(rotation_angle_between(nlerp(a, b, t), slerp(a, b, t)))));
  }
  return worst;
}

// How far a linear blend of two rotation matrices 90 degrees apart is from a rotation, at t = 0.5:
// the length its axes shrink to (1 for a rotation).
double matrix_lerp_axis_length() {
  const glm::mat3 a(1.0f), b = glm::mat3_cast(glm::angleAxis(glm::radians(90.0f), vec3(0, 0, 1)));
  return double(glm::length((0.5f * (a + b))[0]));
}

}  // namespace

int run_table(Renderer& renderer, bool short_run) {
  gpu::Context& context = renderer.context();
  const std::vector<CpuRow> cpu_rows = measure_cpu_math(short_run);
  const auto cpu = [&](const char* operation) -> const CpuRow& {
    for (const CpuRow& r : cpu_rows)
      if (r.operation == operation) return r;
    throw Error(std::string("no CPU row named ") + operation);
  };
  const CpuRow& combine_row = cpu("combine two transforms (chain)");
  const CpuRow& apply_row = cpu("apply to a point (chain)");
  const CpuRow& tangent_row = cpu("vector into tangent space (chain)");
  const std::map<int, double> gpu_ns = run_gpu(context, short_run);
  const int frames = short_run ? 1 : 9;
  const VkExtent2D size = short_run ? VkExtent2D{320, 180} : VkExtent2D{1280, 720};
  const FrameTimes frame = measure_frames(renderer, size, make_default_scene(), frames);
  const LightTimes lights = measure_lights(renderer, size, short_run ? 16u : 256u, frames);
  GpuTimer timer(context);
  Scene tube = make_skinned_tube_scene(short_run ? 63 : 1023, 64, 32);
  pose_scene(tube, 0, 1.5f);
  const SkinTimes skin = measure_skinning(context, timer, tube, short_run ? 2 : 15);

  const auto ratio = [](double q, double m) { return q / m; };
  std::printf("## Table 2.1, measured%s\n\n", short_run ? " (short run: noisy)" : "");
  std::printf(
      "on %s, %u hardware threads; CPU rows by Google Benchmark (one thread), GPU rows by\n"
      "timestamps around a compute dispatch of dependent chains; frame rows at %ux%u.\n\n",
      context.device_description().c_str(), std::thread::hardware_concurrency(), size.width,
      size.height);
  std::printf(
      "| row | matrix (chapter) | quaternion (chapter) | measured: matrix | measured: "
      "quaternion | quaternion / matrix |\n|---|---|---|---|---|---|\n");
  std::printf(
      "| struct Spatial | mat3 rotation_scale; vec3 position | quaternion rotation; vec3 "
      "position; float scale | 48 bytes (3 x vec4, as a 3x4 affine matrix) | %zu bytes "
      "(GpuSpatial) | %.2f |\n",
      sizeof(shader::GpuSpatial), double(sizeof(shader::GpuSpatial)) / 48.0);
  std::printf("| vectors to store (four-component) | three | two | 3 | 2 | 0.67 |\n");
  std::printf(
      "| per-vertex tangent frame | - | - | 32 bytes (NORMAL vec4 + TANGENT vec4; 28 "
      "packed) | %d bytes (compact: smallest three with its sign, handedness and sign bits in "
      "the position's spare 16 bits; 16 as a float quaternion) | %.3f |\n",
      int(sizeof(CompactVertex::frame)), double(sizeof(CompactVertex::frame)) / 32.0);
  std::printf(
      "| per vertex, with TEXCOORD_0 | - | - | 56 bytes (position vec4, NORMAL vec4, TANGENT "
      "vec4, UV vec2) | %d bytes (the compact vertex; 40 in float) | %.3f |\n",
      VERSOR_COMPACT_VERTEX_BYTES, double(VERSOR_COMPACT_VERTEX_BYTES) / 56.0);
  std::printf("| understanding difficulty | easy | medium | - | - | - |\n");
  std::printf(
      "| interpolation flexibility | low | high | lerp of two rotations 90 degrees apart "
      "shrinks the axes to %.3f (not a rotation) | nlerp within %.2f degrees of slerp for "
      "keys 90 degrees apart, %.2f for 180; slerp exact | - |\n",
      matrix_lerp_axis_length(), nlerp_error_degrees(90.0f), nlerp_error_degrees(179.9f));
  std::printf(
      "| combining transforms cost | high | medium | CPU %.2f ns, GPU %.2f ns (mat4 * "
      "mat4) | CPU %.2f ns, GPU %.2f ns (combine) | CPU %.2f, GPU %.2f |\n",
      combine_row.matrix_ns, gpu_ns.at(VERSOR_BENCH_COMBINE_MATRICES), combine_row.quaternion_ns,
      gpu_ns.at(VERSOR_BENCH_COMBINE_SPATIALS),
      ratio(combine_row.quaternion_ns, combine_row.matrix_ns),
      ratio(gpu_ns.at(VERSOR_BENCH_COMBINE_SPATIALS), gpu_ns.at(VERSOR_BENCH_COMBINE_MATRICES)));
  std::printf(
      "| applying transforms cost | low | medium | CPU %.2f ns, GPU %.2f ns (mat4 * "
      "vec4) | CPU %.2f ns, GPU %.2f ns (trans_for) | CPU %.2f, GPU %.2f |\n",
      apply_row.matrix_ns, gpu_ns.at(VERSOR_BENCH_APPLY_MATRIX), apply_row.quaternion_ns,
      gpu_ns.at(VERSOR_BENCH_APPLY_SPATIAL), ratio(apply_row.quaternion_ns, apply_row.matrix_ns),
      ratio(gpu_ns.at(VERSOR_BENCH_APPLY_SPATIAL), gpu_ns.at(VERSOR_BENCH_APPLY_MATRIX)));
  std::printf(
      "| vector into tangent space (CPU) | - | - | %.2f ns (mat3 * vec3) | %.2f ns "
      "(rotate, then x * H) | %.2f |\n",
      tangent_row.matrix_ns, tangent_row.quaternion_ns,
      ratio(tangent_row.quaternion_ns, tangent_row.matrix_ns));
  for (const char* batch :
       {"1024 points by one transform (bounds)", "1024 transforms by 1024 parents (posing)",
        "skin 1024 vertices, 4 bones (CPU skinning)",
        "skin 1024 vertices, 4 bones, normals kept perpendicular"}) {
    const CpuRow& r = cpu(batch);
    std::printf("| %s, per item (CPU) | - | - | %.2f ns (%s) | %.2f ns (%s) | %.2f |\n",
                r.operation.c_str(), r.matrix_ns, r.matrix.c_str(), r.quaternion_ns,
                r.quaternion.c_str(), ratio(r.quaternion_ns, r.matrix_ns));
  }
  std::printf(
      "| hardware support | high | medium | built-in mat * vec | quat.glsl from cross "
      "and dot | - |\n");
  std::printf(
      "| non-uniform scale support | yes | no | yes | no: reported and approximated "
      "(or refused) by the importer | - |\n");
  std::printf(
      "| perspective transform | can be added easily, resulting in mat4 | manual only | "
      "mat4, 64 bytes | project_perspective, 4 numbers (16 bytes) | 0.25 |\n");
  std::printf(
      "| bones in 64 KiB of uniform storage | - | - | %d (3x4 matrices) | %d (spatials) "
      "| %.2f |\n",
      65536 / 48, 65536 / int(sizeof(shader::GpuSpatial)),
      double(65536 / sizeof(shader::GpuSpatial)) / double(65536 / 48));
  std::printf(
      "| forward frame, default scene, 1 light | - | - | %.2f ms (TBN reference) | %.2f ms "
      "| %.2f |\n",
      frame.tbn, frame.quat, ratio(frame.quat, frame.tbn));
  std::printf(
      "| deferred frame, %u lights | - | - | %.2f ms (TBN G-buffer, %u B/pixel) | %.2f ms "
      "(%u B/pixel) | %.2f |\n",
      short_run ? 17u : 257u, lights.deferred_tbn,
      render::GBuffer::bytes_per_pixel(render::TangentPath::tbn), lights.deferred,
      render::GBuffer::bytes_per_pixel(render::TangentPath::quat),
      ratio(lights.deferred, lights.deferred_tbn));
  std::printf(
      "| deferred against forward, %u lights | - | - | forward %.2f ms | deferred %.2f ms "
      "| %.2f |\n",
      short_run ? 17u : 257u, lights.forward, lights.deferred,
      ratio(lights.deferred, lights.forward));
  std::printf(
      "| compute skinning, %zu vertices, 32 bones | - | - | %.3f ms (linear blend) | %.3f "
      "ms (dual quaternion) | %.2f |\n",
      skin.vertices, skin.gpu_lbs, skin.gpu_dq, ratio(skin.gpu_dq, skin.gpu_lbs));
  return 0;
}

}  // namespace versor::bench
