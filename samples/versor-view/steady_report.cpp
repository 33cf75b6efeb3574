#include "steady_report.h"

#include <algorithm>
#include <cstdio>

#include "process_memory.h"
#include "versor/gpu/driver_compiles.h"

namespace versor::view {

SteadyReport::SteadyReport(uint64_t frames)
    : frames_(frames), warm_frame_(std::max<uint64_t>(1, frames / 6)) {}

SteadyReport::Checkpoint SteadyReport::take(uint64_t frame) const {
  return {frame, cli::resident_bytes(), gpu::driver_shader_compiles()};
}

void SteadyReport::frame_done(uint64_t frame_count) {
  if (frames_ == 0) return;
  if (frame_count == warm_frame_) warm_ = take(frame_count);
  if (frame_count == frames_) last_ = take(frame_count);
}

void SteadyReport::print() const {
  if (!warm_ || !last_ || last_->frame == warm_->frame) return;
  std::printf("resident memory: %.1f MiB after frame %llu, %.1f MiB after frame %llu (%+.1f MiB)\n",
              cli::mebibytes(warm_->resident), static_cast<unsigned long long>(warm_->frame),
              cli::mebibytes(last_->resident), static_cast<unsigned long long>(last_->frame),
              cli::mebibytes(last_->resident) - cli::mebibytes(warm_->resident));
  if (warm_->compiles && last_->compiles)
    std::printf("driver shader compiles: %llu by frame %llu, %llu by frame %llu\n",
                static_cast<unsigned long long>(*warm_->compiles),
                static_cast<unsigned long long>(warm_->frame),
                static_cast<unsigned long long>(*last_->compiles),
                static_cast<unsigned long long>(last_->frame));
}

}  // namespace versor::view
