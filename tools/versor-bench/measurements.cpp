#include "measurements.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "versor/geometry/skinning.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/vk_check.h"
#include "versor/render/passes/skinning_pass.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/scene/default_scene.h"

namespace versor::bench {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

GpuTimer::GpuTimer(gpu::Context& context) : context_(context) {
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = 2;
  VK_CHECK(vkCreateQueryPool(context.device(), &info, nullptr, &pool_), "creating a query pool");
}

GpuTimer::~GpuTimer() {
  vkDestroyQueryPool(context_.device(), pool_, nullptr);
}

double GpuTimer::measure_ms(const char* what, const std::function<void(VkCommandBuffer)>& record) {
  gpu::submit_and_wait(context_, what, [&](VkCommandBuffer cmd) {
    vkCmdResetQueryPool(cmd, pool_, 0, 2);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, pool_, 0);
    record(cmd);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 1);
  });
  uint64_t ticks[2] = {0, 0};
  if (vkGetQueryPoolResults(context_.device(), pool_, 0, 2, sizeof(ticks), ticks, sizeof(uint64_t),
                            VK_QUERY_RESULT_64_BIT) != VK_SUCCESS)
    return 0.0;
  return double(ticks[1] - ticks[0]) * context_.properties().limits.timestampPeriod * 1e-6;
}

double span_ms(const render::FrameTiming& timing, const std::string& name) {
  double ms = 0.0;
  for (const gpu::TimedSpan& span : timing.passes)
    if (span.name == name) ms += span.ms;
  return ms;
}

void choose(Renderer& renderer, render::TangentPath tangents, render::LightingPath lighting,
            const render::ViewOptions& view) {
  renderer.options().tangents = tangents;
  renderer.options().lighting = lighting;
  renderer.options().view = view;
}

double frame_time_ms(const render::FrameTiming& t) {
  return t.gpu_ms > 0 ? t.gpu_ms - span_ms(t, Renderer::kSurfaceStepsSpan) : t.cpu_ms;
}

double frame_ms(Renderer& renderer, VkExtent2D size) {
  renderer.render_image(size);
  note_frame(renderer.last_frame_timing());
  return frame_time_ms(renderer.last_frame_timing());
}

double frame_ms(Renderer& renderer, VkExtent2D size, render::TangentPath tangents,
                render::LightingPath lighting, const render::ViewOptions& view) {
  choose(renderer, tangents, lighting, view);
  return frame_ms(renderer, size);
}

MeasuredFrames& measured_frames() {
  static MeasuredFrames frames;
  return frames;
}

void note_frame(const render::FrameTiming& timing) {
  if (timing.gpu_ms <= 0.0) return;  // no timestamps: nothing to set the wall time against
  measured_frames().gpu_ms.push_back(timing.gpu_ms);
  measured_frames().wall_ms.push_back(timing.cpu_ms);
}

void print_wall_against_gpu() {
  const MeasuredFrames& f = measured_frames();
  if (f.gpu_ms.empty()) return;
  std::vector<double> ratios;
  for (size_t i = 0; i < f.gpu_ms.size(); ++i) ratios.push_back(f.wall_ms[i] / f.gpu_ms[i]);
  const double worst = *std::max_element(ratios.begin(), ratios.end());
  std::printf(
      "\nwall time (submit to finish) against GPU time over the %zu frames measured: median "
      "%.2f ms against %.2f ms, wall / GPU median %.3f, largest %.3f\n",
      f.gpu_ms.size(), median(f.wall_ms), median(f.gpu_ms), median(ratios), worst);
}

FrameTimes measure_frames(Renderer& renderer, VkExtent2D size, Scene scene, int frames) {
  using render::LightingPath;
  using render::TangentPath;
  renderer.set_scene(std::move(scene));
  std::vector<double> quat, tbn, quat_wall, tbn_wall, ratios;
  for (int f = -2; f < frames; ++f) {  // two warm-up frames each
    choose(renderer, TangentPath::quat, LightingPath::forward);
    renderer.render_image(size);
    const render::FrameTiming q = renderer.last_frame_timing();
    choose(renderer, TangentPath::tbn, LightingPath::forward);
    renderer.render_image(size);
    const render::FrameTiming t = renderer.last_frame_timing();
    if (f < 0) continue;
    note_frame(q);
    note_frame(t);
    quat.push_back(frame_time_ms(q));
    tbn.push_back(frame_time_ms(t));
    quat_wall.push_back(q.cpu_ms);
    tbn_wall.push_back(t.cpu_ms);
    ratios.push_back(quat.back() / tbn.back());
  }
  return {median(quat), median(tbn), median(quat_wall), median(tbn_wall), median(ratios)};
}

LightTimes measure_lights(Renderer& renderer, VkExtent2D size, uint32_t lights, int frames) {
  using render::LightingPath;
  using render::TangentPath;
  renderer.set_scene(make_light_grid_scene(lights));
  std::vector<double> fwd, def, tbn;
  for (int f = -2; f < frames; ++f) {
    const double a = frame_ms(renderer, size, TangentPath::quat, LightingPath::forward);
    const double b = frame_ms(renderer, size, TangentPath::quat, LightingPath::deferred);
    const double c = frame_ms(renderer, size, TangentPath::tbn, LightingPath::deferred);
    if (f < 0) continue;
    fwd.push_back(a);
    def.push_back(b);
    tbn.push_back(c);
  }
  return {median(fwd), median(def), median(tbn)};
}

SkinTimes measure_skinning(gpu::Context& context, GpuTimer& timer, const Scene& scene, int frames) {
  render::SkinningPass pass(context);
  // Both skinning passes run: the reference streams are needed from the start.
  render::GpuScene gpu_scene(context, scene, nullptr,
                             render::GpuSceneOptions{render::VertexFormat::compact, true});
  gpu_scene.update_frame(scene, {64, 64});
  SkinTimes out;
  for (const auto& s : gpu_scene.skinned()) out.vertices += scene.meshes[s.mesh].vertex_count();
  std::vector<double> gpu_dq, gpu_lbs, cpu_dq, cpu_lbs;
  size_t keep = 0;  // keeps the CPU work observable (see sink)
  for (int f = -2; f < frames; ++f) {
    const double dq = timer.measure_ms(
        "benchmarking dual-quaternion skinning",
        [&](VkCommandBuffer cmd) { pass.record(cmd, gpu_scene, render::TangentPath::quat); });
    const double lbs = timer.measure_ms(
        "benchmarking linear blend skinning",
        [&](VkCommandBuffer cmd) { pass.record(cmd, gpu_scene, render::TangentPath::tbn); });
    double c_dq = 0.0, c_lbs = 0.0;
    for (const auto& s : gpu_scene.skinned()) {
      const Mesh& mesh = scene.meshes[s.mesh];
      const std::vector<Spatial> bones = bone_spatials(scene, scene.skins[s.skin]);
      std::vector<glm::mat4> matrices;
      for (const Spatial& b : bones) matrices.push_back(to_mat4(b));
      const auto t0 = std::chrono::steady_clock::now();
      keep += skin_dual_quaternion(mesh, bones).positions.size();
      const auto t1 = std::chrono::steady_clock::now();
      keep += skin_linear(mesh, matrices).positions.size();
      const auto t2 = std::chrono::steady_clock::now();
      c_dq += std::chrono::duration<double, std::milli>(t1 - t0).count();
      c_lbs += std::chrono::duration<double, std::milli>(t2 - t1).count();
    }
    if (f < 0) continue;
    gpu_dq.push_back(dq);
    gpu_lbs.push_back(lbs);
    cpu_dq.push_back(c_dq);
    cpu_lbs.push_back(c_lbs);
  }
  out.gpu_dq = median(gpu_dq);
  out.gpu_lbs = median(gpu_lbs);
  out.cpu_dq = median(cpu_dq);
  out.cpu_lbs = median(cpu_lbs);
  static volatile size_t sink;
  sink = keep;
  (void)sink;
  return out;
}

}  // namespace versor::bench
