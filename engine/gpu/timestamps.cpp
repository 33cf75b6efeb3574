#include "versor/gpu/timestamps.h"

#include <algorithm>

#include "versor/gpu/context.h"
#include "versor/gpu/vk_check.h"

namespace versor::gpu {

Timestamps::Timestamps(Context& context, uint32_t frames)
    : context_(context), slots_(std::max(frames, 1u)) {
  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(context.physical_device(), &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(context.physical_device(), &family_count,
                                           families.data());
  if (families[context.queue_family()].timestampValidBits == 0) return;
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = uint32_t(slots_.size()) * kMaxMarks;
  VK_CHECK(vkCreateQueryPool(context.device(), &info, nullptr, &pool_),
           "creating the pass timestamps' query pool");
  ms_per_tick_ = double(context.properties().limits.timestampPeriod) * 1e-6;
}

Timestamps::~Timestamps() {
  if (pool_) vkDestroyQueryPool(context_.device(), pool_, nullptr);
}

void Timestamps::begin(VkCommandBuffer cmd, uint32_t slot) {
  if (!pool_) return;
  current_ = slot % uint32_t(slots_.size());
  read(current_);
  slots_[current_].names.clear();
  vkCmdResetQueryPool(cmd, pool_, current_ * kMaxMarks, kMaxMarks);
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, current_ * kMaxMarks);
}

void Timestamps::mark(VkCommandBuffer cmd, const char* name) {
  if (!pool_) return;
  Slot& s = slots_[current_];
  if (s.names.size() + 1 >= kMaxMarks) return;
  s.names.push_back(name);
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_,
                       current_ * kMaxMarks + uint32_t(s.names.size()));
}

void Timestamps::read(uint32_t slot) {
  if (!pool_) return;
  const Slot& s = slots_[slot % slots_.size()];
  if (s.names.empty()) return;
  std::vector<uint64_t> ticks(s.names.size() + 1);
  const VkResult result =
      vkGetQueryPoolResults(context_.device(), pool_, (slot % uint32_t(slots_.size())) * kMaxMarks,
                            uint32_t(ticks.size()), ticks.size() * sizeof(uint64_t), ticks.data(),
                            sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
  if (result != VK_SUCCESS) return;  // not ready: keep the last spans read
  last_.clear();
  for (size_t i = 0; i < s.names.size(); ++i)
    last_.push_back({s.names[i], double(ticks[i + 1] - ticks[i]) * ms_per_tick_});
}

double Timestamps::last_total_ms() const {
  double total = 0.0;
  for (const TimedSpan& span : last_) total += span.ms;
  return total;
}

}  // namespace versor::gpu
