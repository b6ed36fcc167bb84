// Buffers, images, shader modules and one-shot submission. Each owner is move-only and destroys
// what it made; nothing is sub-allocated yet (one VkDeviceMemory per resource).
#pragma once

#include "gpu/context.h"

#include <cstdint>
#include <span>

namespace lookout::gpu {

// Memory kinds, chosen from the device's memory types (never assumed, as lavapipe's one
// host-visible device-local heap would make easy).
enum class MemoryUse {
  DeviceLocal,  // GPU-only; uploads go through a staging buffer unless it is also host-visible
  Upload,       // host-visible and coherent, written by the CPU
  Readback,     // host-visible and coherent, preferably cached, read by the CPU
};

class Buffer {
 public:
  Buffer() = default;
  Buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use);
  ~Buffer();
  Buffer(Buffer&& o) noexcept;
  Buffer& operator=(Buffer&& o) noexcept;

  VkBuffer handle = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // set when the memory is host-visible (persistently mapped)

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
};

class Image {
 public:
  Image() = default;
  Image(const Context& ctx, uint32_t width, uint32_t height, VkFormat format,
        VkImageUsageFlags usage, VkImageAspectFlags aspect);
  ~Image();
  Image(Image&& o) noexcept;
  Image& operator=(Image&& o) noexcept;

  VkImage handle = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0, height = 0;

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
};

// A primary command buffer and a fence, reused for each submission.
class Submitter {
 public:
  explicit Submitter(const Context& ctx);
  ~Submitter();
  Submitter(const Submitter&) = delete;
  Submitter& operator=(const Submitter&) = delete;

  VkCommandBuffer begin();  // resets and begins the command buffer
  // Ends, submits and waits at most `timeoutSeconds` (a hung GPU is an error, not a hang).
  void submitAndWait(double timeoutSeconds = 60.0);

 private:
  const Context& ctx_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
};

// Writes `bytes` into `dst` at offset 0: directly when it is mapped, else through a staging
// buffer copied on the GPU (and waited for).
void upload(const Context& ctx, Submitter& submitter, Buffer& dst,
            std::span<const std::byte> bytes);

VkShaderModule createShaderModule(VkDevice device, std::span<const uint32_t> spirv);

// One global memory barrier (synchronization2): `src` writes made available and visible to `dst`.
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

}  // namespace lookout::gpu
