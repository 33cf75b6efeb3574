#include "versor/gpu/fault_injection.h"

#include <cstdlib>
#include <mutex>
#include <string>

#include "versor/error.h"

namespace versor::gpu {

namespace {

struct Pending {
  uint64_t countdown = 0;  // 0: none
  VkResult result = VK_SUCCESS;
};

struct Faults {
  std::mutex mutex;
  Pending sites[2];
  bool environment_read = false;
};

Faults& faults() {
  static Faults f;
  return f;
}

VkResult result_named(const std::string& name, FaultSite site) {
  if (name.empty())
    return site == FaultSite::allocation ? VK_ERROR_OUT_OF_DEVICE_MEMORY : VK_ERROR_DEVICE_LOST;
  if (name == "out_of_device_memory") return VK_ERROR_OUT_OF_DEVICE_MEMORY;
  if (name == "out_of_host_memory") return VK_ERROR_OUT_OF_HOST_MEMORY;
  if (name == "device_lost") return VK_ERROR_DEVICE_LOST;
  throw Error("VERSOR_INJECT_FAULT: unknown result '" + name +
              "' (out_of_device_memory, out_of_host_memory or device_lost)");
}

// VERSOR_INJECT_FAULT=site:N[:result], read at the first allocation or submission. A malformed
// value throws at every call until it is mended: a test that asked for a fault must not run
// without one.
void read_environment(Faults& f) {
  const char* value = std::getenv("VERSOR_INJECT_FAULT");
  if (!value || !*value) {
    f.environment_read = true;
    return;
  }
  const std::string text = value;
  const size_t colon = text.find(':');
  const std::string site_name = text.substr(0, colon);
  if (colon == std::string::npos || (site_name != "allocation" && site_name != "submission"))
    throw Error("VERSOR_INJECT_FAULT='" + text + "': expected allocation:N or submission:N");
  const FaultSite site = site_name == "allocation" ? FaultSite::allocation : FaultSite::submission;
  const size_t second = text.find(':', colon + 1);
  const std::string count = text.substr(colon + 1, second - colon - 1);
  char* end = nullptr;
  const unsigned long long n = std::strtoull(count.c_str(), &end, 10);
  if (count.empty() || count[0] < '0' || count[0] > '9' || *end || n == 0)
    throw Error("VERSOR_INJECT_FAULT='" + text + "': N must be a positive whole number");
  f.sites[int(site)] =
      Pending{n, result_named(second == std::string::npos ? "" : text.substr(second + 1), site)};
  f.environment_read = true;
}

}  // namespace

void inject_fault(FaultSite site, uint64_t nth, VkResult result) {
  Faults& f = faults();
  std::lock_guard lock(f.mutex);
  f.environment_read = true;  // an explicit fault replaces the environment's
  f.sites[int(site)] = Pending{nth, result};
}

void clear_faults() {
  Faults& f = faults();
  std::lock_guard lock(f.mutex);
  f.environment_read = true;
  f.sites[0] = f.sites[1] = Pending{};
}

VkResult take_injected_fault(FaultSite site) {
  Faults& f = faults();
  std::lock_guard lock(f.mutex);
  if (!f.environment_read) read_environment(f);
  Pending& p = f.sites[int(site)];
  if (p.countdown == 0 || --p.countdown > 0) return VK_SUCCESS;
  return p.result;
}

}  // namespace versor::gpu
