// For tests only: makes the N-th device memory allocation or queue submission from now on fail
// with a chosen VkResult, so that tests can show what Versor does when the device runs out of
// memory or is lost, on a device that never does either. The failure goes through the same path
// as a real one (VK_CHECK). Also settable for a whole process through the environment, for
// testing programs:
//   VERSOR_INJECT_FAULT=allocation:N[:RESULT]   or   submission:N[:RESULT]
// with RESULT one of out_of_device_memory (the default for allocations), out_of_host_memory,
// device_lost (the default for submissions). Not for production use.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

namespace versor::gpu {

enum class FaultSite { allocation, submission };

// The `nth` (1: the next) call at `site` from now returns `result` instead of running; one fault
// per site at a time. Thread-safe.
void inject_fault(FaultSite site, uint64_t nth, VkResult result);
// Cancels pending faults at every site.
void clear_faults();
// Called by Versor at each allocation or submission: VK_SUCCESS, or the injected result when this
// is the call chosen to fail.
VkResult take_injected_fault(FaultSite site);

}  // namespace versor::gpu
