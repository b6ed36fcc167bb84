// A headless Vulkan context: instance (optionally with the Khronos validation layer, core and
// synchronization validation), one physical device, one queue that does graphics and compute,
// the pipeline cache. No surface, no window.
#pragma once

#include "vk/debug_utils.h"
#include "vk/owned.h"

#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace lookout::gpu {

class MemoryBlocks;

struct ContextOptions {
  // Khronos validation (core + synchronization) with a messenger that counts every warning and
  // error. Default: on when LOOKOUT_VALIDATION=1.
  bool validation = false;
  // VK_KHR_push_descriptor where the device has it; false: the descriptor-set fallback (tests,
  // and LOOKOUT_PUSH_DESCRIPTORS=0 in contextOptionsFromEnvironment).
  bool pushDescriptors = true;
  // Case-insensitive substring of the device name; empty: LOOKOUT_DEVICE, else the best device.
  std::string device;
};
ContextOptions contextOptionsFromEnvironment();

struct DeviceInfo {
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  uint32_t apiVersion = 0;
  std::string driver;     // driver name and info, e.g. "llvmpipe Mesa 22.3.6"
  bool suitable = false;  // Vulkan 1.3, synchronization2, dynamicRendering, graphics+compute queue
  std::string whyNot;     // set when !suitable
};

// The index into `devices` of the one to use: the first whose name contains `wanted`
// (case-insensitive) if given, else the first suitable by type (discrete, integrated, virtual,
// CPU). CPU devices such as lavapipe are accepted. Throws with the list of names when none fits.
size_t chooseDevice(const std::vector<DeviceInfo>& devices, const std::string& wanted);
const char* deviceTypeName(VkPhysicalDeviceType t);

// Features that are used when present and worked around when not.
struct OptionalFeatures {
  bool largePoints = false;
  bool multiDrawIndirect = false;
  bool drawIndirectCount = false;
  // Indirect commands with firstInstance != 0 (VUID-VkDrawIndexedIndirectCommand-
  // firstInstance-00554): the objects draw passes each object's index there.
  bool drawIndirectFirstInstance = false;
  bool pipelineStatisticsQuery = false;
  // 64-bit atomicMin on storage buffers (Vulkan 1.2 shaderBufferInt64Atomics, with shaderInt64):
  // the compute rasterizer's one-pass kernel; without it, its two-pass 32-bit fallback.
  bool int64Atomics = false;
  // VK_KHR_push_descriptor (vk/descriptors.h): bindings pushed, no sets.
  bool pushDescriptors = false;
};

// Validation and performance messages (warning or error) as the messenger received them. Shared,
// so a test can count what the layer reports while the device and instance are destroyed.
struct ValidationLog {
  mutable std::mutex mutex;
  std::vector<std::string> messages;
  uint32_t count() const {
    std::lock_guard lock(mutex);
    return uint32_t(messages.size());
  }
};

class Context {
 public:
  explicit Context(const ContextOptions& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Made in this order, destroyed in the reverse (vk/owned.h); the log outlives the messenger.
 private:
  void readProperties();           // properties, limits
  void checkAddressSpace() const;  // before createDevice: a CPU device's headroom under ulimit -v,
                                   // memory, the queue family
  void createDevice(bool pushDescriptors);  // the features used, the device and its queue
  void createPipelineCache();               // from the user's cache directory
  std::shared_ptr<ValidationLog> log_;

 public:
  vk::Instance instance;

 private:
  vk::DebugMessenger messenger_;

 public:
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  vk::Device device;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;

  std::vector<DeviceInfo> devices;  // every device the instance sees
  size_t chosen = 0;                // index into devices
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memory{};
  OptionalFeatures features;
  uint32_t timestampValidBits = 0;           // of the queue family; 0: no timestamps
  VkDeviceSize maxMemoryAllocationSize = 0;  // Vulkan 1.1 property
  VkDeviceSize maxBufferSize = 0;            // Vulkan 1.3 property
  VkDeviceSize largestDeviceLocalHeap = 0;   // bytes
  uint32_t maxSubgroupSize = 0;              // Vulkan 1.3 subgroup size control
  uint32_t subgroupSize = 0;                 // the default subgroup size
  // pointClippingBehavior ALL_CLIP_PLANES: a point whose vertex is outside the view volume's
  // sides is dropped; USER_CLIP_PLANES_ONLY: drawn where its square covers the image.
  bool pointsClippedAtSides = true;
  // Every pipeline is created through this cache, loaded from and saved to the user's cache
  // directory (vk/pipeline_cache.h).
  vk::PipelineCache pipelineCache;
  std::string pipelineCacheFile;        // "" when not persisted
  size_t pipelineCacheBytesLoaded = 0;  // 0: started cold
  DebugUtils debug;                     // names and labels: on when validating
  uint32_t maxPushDescriptors = 0;      // with pushDescriptors
  PFN_vkCmdPushDescriptorSetWithTemplateKHR cmdPushDescriptorSetWithTemplate = nullptr;
  // Submitter::begin() calls so far: a recording's fallback descriptor sets are reused once the
  // next has begun (vk/descriptors.h).
  mutable std::atomic<uint64_t> recordings{0};
  // Where buffers and images get their memory (vk/memory_blocks.h); last, so it goes first.
  std::unique_ptr<MemoryBlocks> memoryBlocks;

  const DeviceInfo& info() const { return devices[chosen]; }
  bool validationEnabled() const;
  // Validation and performance messages (warning or error) since the context was made.
  uint32_t validationMessages() const;
  std::vector<std::string> validationLog() const;
  std::shared_ptr<const ValidationLog> sharedLog() const { return log_; }

 private:
};

// The devices an instance sees, without creating a device (for `lookout devices`).
std::vector<DeviceInfo> listDevices();

}  // namespace lookout::gpu
