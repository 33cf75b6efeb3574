#include "versor/gpu/pipeline_cache.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "versor/gpu/vk_check.h"

namespace versor::gpu {

namespace {

std::string hex(const uint8_t* bytes, size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (size_t i = 0; i < n; ++i) out += {digits[bytes[i] >> 4], digits[bytes[i] & 15]};
  return out;
}

// Whether `data` is a cache this device wrote: Vulkan's header (VkPipelineCacheHeaderVersionOne)
// with this device's vendor, device and cache UUID.
bool usable(const std::vector<char>& data, const VkPhysicalDeviceProperties& p) {
  VkPipelineCacheHeaderVersionOne header{};
  if (data.size() < sizeof(header)) return false;
  std::memcpy(&header, data.data(), sizeof(header));
  return header.headerSize >= sizeof(header) && header.headerSize <= data.size() &&
         header.headerVersion == VK_PIPELINE_CACHE_HEADER_VERSION_ONE &&
         header.vendorID == p.vendorID && header.deviceID == p.deviceID &&
         std::memcmp(header.pipelineCacheUUID, p.pipelineCacheUUID, VK_UUID_SIZE) == 0;
}

}  // namespace

std::filesystem::path default_pipeline_cache_directory() {
  if (const char* chosen = std::getenv("VERSOR_PIPELINE_CACHE")) {
    if (std::string(chosen) == "off") return {};
    return chosen;
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::filesystem::path(xdg) / "versor";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".cache" / "versor";
  return {};
}

PipelineCache::PipelineCache(VkDevice device, const VkPhysicalDeviceProperties& properties,
                             std::filesystem::path directory)
    : device_(device) {
  std::vector<char> data;
  if (!directory.empty()) {
    file_ = directory / ("pipelines-" + std::to_string(properties.vendorID) + "-" +
                         std::to_string(properties.deviceID) + "-" +
                         hex(properties.pipelineCacheUUID, VK_UUID_SIZE) + ".bin");
    std::ifstream in(file_, std::ios::binary);
    if (in) data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (!usable(data, properties)) data.clear();  // another driver's, or damaged: start afresh
  }
  loaded_bytes_ = data.size();
  VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  info.initialDataSize = data.size();
  info.pInitialData = data.empty() ? nullptr : data.data();
  VK_CHECK(vkCreatePipelineCache(device_, &info, nullptr, &cache_), "creating the pipeline cache");
}

PipelineCache::~PipelineCache() {
  save();
  vkDestroyPipelineCache(device_, cache_, nullptr);
}

bool PipelineCache::save() const {
  if (file_.empty()) return false;
  size_t size = 0;
  if (vkGetPipelineCacheData(device_, cache_, &size, nullptr) != VK_SUCCESS || size == 0)
    return false;
  std::vector<char> data(size);
  if (vkGetPipelineCacheData(device_, cache_, &size, data.data()) != VK_SUCCESS) return false;
  std::error_code error;
  std::filesystem::create_directories(file_.parent_path(), error);
  if (error) return false;
  // A temporary file of this process, then one rename: readers see the old file or the new.
  const std::filesystem::path temporary =
      file_.string() + ".tmp" + std::to_string(long(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out.write(data.data(), std::streamsize(size))) return false;
  }
  std::filesystem::rename(temporary, file_, error);
  if (!error) return true;
  std::error_code ignored;
  std::filesystem::remove(temporary, ignored);
  return false;
}

}  // namespace versor::gpu
