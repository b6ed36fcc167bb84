// Device memory for buffers and images: a small request is a slice of one of a few large
// blocks, a large one gets an allocation of its own. A render makes some thirty small buffers
// and images (uniforms, counters, readbacks, the observer's lines); as thirty vkAllocateMemory
// calls they were what the best-practices layer warns of (small allocations), and some devices
// limit the count (maxMemoryAllocationCount). Blocks stay until the Context goes, so a path's
// frames make no allocation; slices given back are reused, first fit, neighbours merged.
#pragma once

#include "vk/owned.h"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace lookout::gpu {

class Context;
class MemoryBlocks;

// A piece of device memory (a slice of a block, or its own allocation), mapped when its type is
// host-visible. Move-only; gives the slice back when destroyed.
class DeviceAllocation {
 public:
  DeviceAllocation() = default;
  ~DeviceAllocation();
  DeviceAllocation(DeviceAllocation&& o) noexcept { swap(o); }
  DeviceAllocation& operator=(DeviceAllocation&& o) noexcept {
    swap(o);
    return *this;
  }
  DeviceAllocation(const DeviceAllocation&) = delete;
  DeviceAllocation& operator=(const DeviceAllocation&) = delete;

  VkDeviceMemory memory() const { return memory_; }
  VkDeviceSize offset() const { return offset_; }
  void* mapped() const { return mapped_; }  // null unless host-visible

 private:
  friend class MemoryBlocks;
  void swap(DeviceAllocation& o) noexcept;
  MemoryBlocks* owner_ = nullptr;  // set for a slice
  size_t block_ = 0;
  vk::DeviceMemory own_;  // set for a large request
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize offset_ = 0, size_ = 0;
  void* mapped_ = nullptr;
};

class MemoryBlocks {
 public:
  static constexpr VkDeviceSize kBlockBytes = VkDeviceSize(4) << 20;
  static constexpr VkDeviceSize kLargestSlice = VkDeviceSize(1) << 20;  // larger: its own

  // `touch`: make every page of host-visible memory resident when it is allocated (faulted in by
  // the kernel, MADV_POPULATE_WRITE; written once where that is missing). On a CPU device
  // (lavapipe) device memory is the process's own memory, whose pages become resident only when
  // first written; buffers sized for the worst case (survivors, indices, readbacks) were otherwise
  // made resident frame by frame as the view swept the scene, which reads as RSS growth along a
  // path (docs/performance.md, the soak). Touched up front, the RSS a run needs is there at
  // frame 1.
  // The context names each allocation (vk/debug_utils.h).
  MemoryBlocks(const Context& ctx, bool touch);
  // `req` as the buffer or image reports it, `type` the memory type chosen for it. Images and
  // buffers never share a block (no bufferImageGranularity to keep between them).
  DeviceAllocation allocate(const VkMemoryRequirements& req, uint32_t type, bool hostVisible,
                            bool image);
  size_t blockCount() const;
  bool touchesMemory() const { return touch_; }

 private:
  friend class DeviceAllocation;
  struct Block {
    vk::DeviceMemory memory;
    uint32_t type = 0;
    bool image = false;
    void* mapped = nullptr;
    std::map<VkDeviceSize, VkDeviceSize> free;  // offset -> size, no two adjacent
  };
  vk::DeviceMemory allocateMemory(VkDeviceSize size, uint32_t type, bool hostVisible, void** mapped,
                                  const std::string& name) const;
  bool carve(Block& b, VkDeviceSize size, VkDeviceSize alignment, VkDeviceSize& offset);
  void release(size_t block, VkDeviceSize offset, VkDeviceSize size);

  const Context& ctx_;
  VkDevice device_;
  bool touch_ = false;
  mutable std::mutex mutex_;
  std::vector<Block> blocks_;  // only grows: a slice names its block by index
};

}  // namespace lookout::gpu
