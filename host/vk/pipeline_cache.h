// A VkPipelineCache persisted between runs in the user's cache directory
// ($XDG_CACHE_HOME/lookout, else ~/.cache/lookout), one file per device. A file is trusted only
// if its header names this device (vendor, device ID and pipelineCacheUUID, spec "Pipeline
// Cache Header"); a corrupt, truncated or foreign file is ignored and replaced. Saving is
// atomic. LOOKOUT_PIPELINE_CACHE=0 turns it off.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <string>
#include <vector>

namespace lookout::gpu {

// The cache file for this device, or "" when caching is off or no directory can be made.
std::string pipelineCachePath(const VkPhysicalDeviceProperties& device);

// True when `data` starts with a version-one header for exactly this device.
bool pipelineCacheMatches(const std::vector<std::byte>& data,
                          const VkPhysicalDeviceProperties& device);

// The initial data for vkCreatePipelineCache: the file's bytes if they match, else empty.
std::vector<std::byte> loadPipelineCache(const std::string& path,
                                         const VkPhysicalDeviceProperties& device);

// Writes the cache's data to `path` atomically; failures are ignored (a cache is optional).
void savePipelineCache(VkDevice device, VkPipelineCache cache, const std::string& path);

}  // namespace lookout::gpu
