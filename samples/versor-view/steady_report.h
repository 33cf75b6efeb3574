// What a fixed run of window frames (versor-view --window --frames N) says about steadiness:
// resident memory and the driver's shader compiles after a warm-up frame and after the last,
// so that a user, a script (tools/window-fps.sh) or a test sees growth at a glance.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

namespace versor::view {

class SteadyReport {
 public:
  // `frames`: the run's length; the warm-up ends at frame max(1, frames / 6) (40 of 240).
  explicit SteadyReport(uint64_t frames);

  // Called once a frame has been submitted, with the count of frames so far.
  void frame_done(uint64_t frame_count);

  // Prints the two resident sizes and, when the compile counter is loaded, the compiles.
  void print() const;

 private:
  struct Checkpoint {
    uint64_t frame = 0;
    size_t resident = 0;
    std::optional<uint64_t> compiles;
  };
  Checkpoint take(uint64_t frame) const;

  uint64_t frames_ = 0;
  uint64_t warm_frame_ = 0;
  std::optional<Checkpoint> warm_, last_;
};

}  // namespace versor::view
