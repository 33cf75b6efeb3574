// A VkPipelineCache kept on disk, so that a second start does not compile the pipelines again
// (on lavapipe every pipeline is an LLVM compile). One file per device
// (pipelines-<vendor>-<device>-<cache UUID>.bin) in a directory; a file another driver or device
// wrote, or one that is damaged, is left unread and replaced. Written whole to a temporary file
// and renamed over the old one, so that processes sharing the directory never read half a file.
#pragma once

#include <vulkan/vulkan.h>

#include <filesystem>

namespace versor::gpu {

// The cache directory when none is asked for: $VERSOR_PIPELINE_CACHE if set ("off": none), else
// $XDG_CACHE_HOME/versor, else $HOME/.cache/versor; empty when there is nowhere to keep it.
std::filesystem::path default_pipeline_cache_directory();

class PipelineCache {
 public:
  // Reads the device's file from `directory` if it holds one this device can use. An empty
  // directory: a cache in memory only. Throws versor::Error when Vulkan cannot make the cache.
  PipelineCache(VkDevice device, const VkPhysicalDeviceProperties& properties,
                std::filesystem::path directory);
  // Writes the cache back (when it has a directory); failures to write are not errors: the next
  // start compiles again.
  ~PipelineCache();
  PipelineCache(const PipelineCache&) = delete;
  PipelineCache& operator=(const PipelineCache&) = delete;

  VkPipelineCache handle() const { return cache_; }
  const std::filesystem::path& file() const { return file_; }  // empty: not kept on disk
  size_t loaded_bytes() const { return loaded_bytes_; }        // what the start found on disk

  // Writes the cache to its file now. Returns false when it could not.
  bool save() const;

 private:
  VkDevice device_;
  VkPipelineCache cache_ = VK_NULL_HANDLE;
  std::filesystem::path file_;
  size_t loaded_bytes_ = 0;
};

}  // namespace versor::gpu
