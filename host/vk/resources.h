// Buffers, images and one-shot submission. Each is move-only through its owners (vk/owned.h);
// their memory is a range of a shared block (vk/memory_blocks.h). Whoever records commands on
// them records barriers too, so the barrier helpers (vk/barriers.h) come with this header.
#pragma once

#include "vk/barriers.h"
#include "vk/context.h"
#include "vk/memory_blocks.h"
#include "vk/owned.h"

#include <cstdint>
#include <functional>
#include <source_location>
#include <span>

namespace lookout::gpu {

// Memory kinds, chosen from the device's memory types (never assumed, as lavapipe's one
// host-visible device-local heap would make easy).
enum class MemoryUse {
  DeviceLocal,  // GPU-only; uploads go through a staging buffer unless it is also host-visible
  Upload,       // host-visible and coherent, written by the CPU
  Readback,     // host-visible and coherent, preferably cached, read by the CPU
};

// A buffer and its memory (vk/memory_blocks.h), persistently mapped when host-visible.
// Default: empty.
struct Buffer {
  Buffer() = default;
  // Named, when names are on, for the line that made it (vk/debug_utils.h).
  Buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
         std::source_location where = std::source_location::current());

  DeviceAllocation memory;  // declared first: given back after the buffer bound to it
  vk::Buffer handle;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // set when the memory is host-visible
};

// A 2D image, its memory and a view of all of it.
struct Image {
  Image() = default;
  Image(const Context& ctx, uint32_t width, uint32_t height, VkFormat format,
        VkImageUsageFlags usage, VkImageAspectFlags aspect,
        std::source_location where = std::source_location::current());

  DeviceAllocation memory;
  vk::Image handle;
  vk::ImageView view;
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0, height = 0;
};

// A command buffer, from a pool of its own, and a fence, reused for each submission.
class Submitter {
 public:
  explicit Submitter(const Context& ctx);

  VkCommandBuffer begin();  // resets and begins the command buffer
  const Context& context() const { return ctx_; }
  // Ends, submits and waits at most `timeoutSeconds` (a hung GPU is an error, not a hang).
  void submitAndWait(double timeoutSeconds = 60.0);

 private:
  const Context& ctx_;
  vk::CommandPool pool_;  // frees the command buffer
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  vk::Fence fence_;
};

// Writes `bytes` into `dst` at offset 0: uploadFilled with a copy of them (directly when `dst`
// is mapped, else through a staging buffer of at most kStagingBytes, each piece waited for).
void upload(const Context& ctx, Submitter& submitter, Buffer& dst,
            std::span<const std::byte> bytes);

// Writes `size` bytes into `dst` at offset 0 as `fill(offset, piece)` makes them, piece by
// piece, so the caller converts its data straight into the buffer: directly when it is mapped,
// else through one staging buffer of at most kStagingBytes, reused for each piece. Pieces start
// at multiples of `align` bytes (a whole element each).
inline constexpr uint64_t kStagingBytes = 32u << 20;
using UploadFill = std::function<void(uint64_t offset, std::span<std::byte> piece)>;
void uploadFilled(const Context& ctx, Submitter& submitter, Buffer& dst, uint64_t size,
                  uint64_t align, const UploadFill& fill);

// Copies `size` bytes from the start of `src` to `dstOffset` in `dst`; nothing for 0 bytes (a
// zero-size region is invalid).
void copyBuffer(VkCommandBuffer cmd, const Buffer& src, const Buffer& dst, VkDeviceSize dstOffset,
                VkDeviceSize size);

}  // namespace lookout::gpu
