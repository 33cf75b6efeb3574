// The measurements versor-bench reports, each taken with the variants alternating in one run so
// that the ratios compare like with like: frame times (quaternion vs reference, forward vs
// deferred), drawn through versor::Renderer as an application draws them, and skinning times
// (dual quaternion vs linear blend, GPU vs CPU).
#pragma once

#include <vulkan/vulkan.h>

#include <functional>
#include <string>
#include <vector>

#include "versor/gpu/context.h"
#include "versor/renderer.h"
#include "versor/scene/scene.h"

namespace versor::bench {

double median(std::vector<double> values);

// The GPU time of the span `name` of `timing` (0 when it has none).
double span_ms(const render::FrameTiming& timing, const std::string& name);

// Sets the tangent path, the lighting path and the view options of renderer.options().
void choose(Renderer& renderer, render::TangentPath tangents, render::LightingPath lighting,
            const render::ViewOptions& view = {});

// A frame's GPU time in milliseconds (the CPU's submit-to-finish time where the device has no
// timestamps), the particle and fur steps run before it (Renderer::kSurfaceStepsSpan) left out.
double frame_time_ms(const render::FrameTiming& timing);

// Renders one frame of the renderer's scene at `size` as its options say, notes it (note_frame)
// and returns frame_time_ms of it; its times stay in renderer.last_frame_timing().
double frame_ms(Renderer& renderer, VkExtent2D size);
// The same with the paths and view options chosen first (see choose).
double frame_ms(Renderer& renderer, VkExtent2D size, render::TangentPath tangents,
                render::LightingPath lighting, const render::ViewOptions& view = {});

// Every frame frame_ms and measure_frames measured in this run, as GPU time and wall time from
// submit to finish: each frame benchmark ends with print_wall_against_gpu(), so that work the
// timestamps do not see (driver compiles, submission, waiting) shows beside the GPU time.
struct MeasuredFrames {
  std::vector<double> gpu_ms, wall_ms;
};
MeasuredFrames& measured_frames();
void note_frame(const render::FrameTiming& timing);
// Prints the medians of both and of their ratio over the frames noted (nothing if none).
void print_wall_against_gpu();

// GPU time of one recording, by timestamps (0 when the queue has none).
class GpuTimer {
 public:
  explicit GpuTimer(gpu::Context& context);
  ~GpuTimer();
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;
  double measure_ms(const char* what, const std::function<void(VkCommandBuffer)>& record);

 private:
  gpu::Context& context_;
  VkQueryPool pool_ = VK_NULL_HANDLE;
};

// Median GPU frame time (CPU time where the queue has no timestamps) of `scene` at `size`
// through the quaternion and the reference forward pipelines, frames alternating, after two
// warm-up frames; the scene is set in `renderer` and stays there.
// With each the median wall time from submit to finish (what the CPU waits for), beside the GPU
// time the timestamps give: a gap between them is work the timestamps do not see.
// `ratio` is the median over the frame pairs of quat / tbn: each pair is drawn back to back, so
// that a machine that speeds up or slows down during the run moves both alike.
struct FrameTimes {
  double quat = 0.0, tbn = 0.0;
  double quat_wall = 0.0, tbn_wall = 0.0;
  double ratio = 0.0;
};
FrameTimes measure_frames(Renderer& renderer, VkExtent2D size, Scene scene, int frames);

// Forward, deferred and deferred-TBN on the many-lights scene with `lights` lights, at `size`
// (the scene set in `renderer`).
struct LightTimes {
  double forward = 0.0, deferred = 0.0, deferred_tbn = 0.0;
};
LightTimes measure_lights(Renderer& renderer, VkExtent2D size, uint32_t lights, int frames);

// Compute skinning (dual quaternion, linear blend) and the CPU reference on every skinned
// instance of `scene` in its current pose.
struct SkinTimes {
  double gpu_dq = 0.0, gpu_lbs = 0.0, cpu_dq = 0.0, cpu_lbs = 0.0;
  size_t vertices = 0;
};
SkinTimes measure_skinning(gpu::Context& context, GpuTimer& timer, const Scene& scene, int frames);

}  // namespace versor::bench
