// GPU timestamps around the passes of frames in flight: one query pool with a run of queries per
// frame slot. A frame begins its slot (reading what the slot's previous frame measured, which has
// finished by then), then marks the end of each span; the spans' times are read when the slot
// comes round again (or at once, after waiting for the frame, with read()).
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace versor::gpu {

class Context;

struct TimedSpan {
  std::string name;  // the pass, e.g. "skinning", "shadows", "forward"
  double ms = 0.0;
};

class Timestamps {
 public:
  static constexpr uint32_t kMaxMarks = 32;  // spans per frame, the start included

  // `frames`: the frame slots (frames in flight). Without timestamps on the Context's queue
  // (timestampValidBits 0), every call does nothing and the results stay empty.
  Timestamps(Context& context, uint32_t frames);
  ~Timestamps();
  Timestamps(const Timestamps&) = delete;
  Timestamps& operator=(const Timestamps&) = delete;

  bool available() const { return pool_ != VK_NULL_HANDLE; }
  // Begins slot `slot`'s frame: reads its previous frame's spans into last(), resets its queries
  // and writes the start. Outside rendering. Precondition: the slot's previous frame finished.
  void begin(VkCommandBuffer cmd, uint32_t slot);
  // Ends the span `name` (from the previous mark, or the start) in the current slot, once all
  // earlier commands have run. Inside or outside rendering; marks past kMaxMarks are dropped.
  void mark(VkCommandBuffer cmd, const char* name);
  // Reads slot `slot`'s spans into last() now. Precondition: its frame finished.
  void read(uint32_t slot);
  // The spans of the last frame read, in order, and their sum.
  const std::vector<TimedSpan>& last() const { return last_; }
  double last_total_ms() const;

 private:
  struct Slot {
    std::vector<std::string> names;  // one per mark after the start (copied: names may be built)
  };
  Context& context_;
  VkQueryPool pool_ = VK_NULL_HANDLE;
  double ms_per_tick_ = 0.0;
  std::vector<Slot> slots_;
  uint32_t current_ = 0;
  std::vector<TimedSpan> last_;
};

}  // namespace versor::gpu
