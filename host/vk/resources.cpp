#include "vk/resources.h"

#include "vk/check.h"
#include "vk/vk_objects.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace lookout::gpu {

namespace {

uint32_t findMemoryType(const Context& ctx, uint32_t typeBits, MemoryUse use) {
  VkMemoryPropertyFlags need = 0, prefer = 0;
  switch (use) {
    case MemoryUse::DeviceLocal:
      prefer = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
      break;
    case MemoryUse::Upload:
      need = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      break;
    case MemoryUse::Readback:
      need = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      prefer = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
      break;
  }
  int fallback = -1;
  for (uint32_t i = 0; i < ctx.memory.memoryTypeCount; ++i) {
    if (!(typeBits & (1u << i))) continue;
    VkMemoryPropertyFlags f = ctx.memory.memoryTypes[i].propertyFlags;
    if ((f & need) != need) continue;
    if ((f & prefer) == prefer) return i;
    if (fallback < 0) fallback = int(i);
  }
  if (fallback < 0)
    throw std::runtime_error("no Vulkan memory type fits (type bits " + std::to_string(typeBits) +
                             ", needed flags " + std::to_string(need) + ")");
  return uint32_t(fallback);
}

DeviceAllocation allocate(const Context& ctx, const VkMemoryRequirements& req, MemoryUse use,
                          bool image) {
  const uint32_t type = findMemoryType(ctx, req.memoryTypeBits, use);
  const bool hostVisible =
      ctx.memory.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
  return ctx.memoryBlocks->allocate(req, type, hostVisible, image);
}

// Memory for `handle`, bound to it: what a buffer and an image do alike, each with its own calls
// (`bindCall` names the bind in an error).
template <typename H>
DeviceAllocation bindMemory(const Context& ctx, H handle, MemoryUse use,
                            void (*requirements)(VkDevice, H, VkMemoryRequirements*),
                            VkResult (*bind)(VkDevice, H, VkDeviceMemory, VkDeviceSize),
                            const char* bindCall) {
  VkMemoryRequirements req;
  requirements(ctx.device, handle, &req);
  DeviceAllocation memory = allocate(ctx, req, use, std::is_same_v<H, VkImage>);
  check(bind(ctx.device, handle, memory.memory(), memory.offset()), bindCall);
  return memory;
}

}  // namespace

Buffer::Buffer(const Context& ctx, VkDeviceSize bytes, VkBufferUsageFlags usage, MemoryUse use,
               std::source_location where)
    : size(bytes) {
  VkBufferCreateInfo info = {VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = bytes;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  handle = makeObject<vk::Buffer>(ctx, vkCreateBuffer, "vkCreateBuffer", info,
                                  VK_OBJECT_TYPE_BUFFER, siteName("buffer", where));
  memory = bindMemory(ctx, handle.get(), use, vkGetBufferMemoryRequirements, vkBindBufferMemory,
                      "vkBindBufferMemory");
  mapped = memory.mapped();
}

Image::Image(const Context& ctx, uint32_t w, uint32_t h, VkFormat fmt, VkImageUsageFlags usage,
             VkImageAspectFlags aspect, std::source_location where)
    : format(fmt), width(w), height(h) {
  VkImageCreateInfo info = {VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = fmt;
  info.extent = {w, h, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  handle = makeObject<vk::Image>(ctx, vkCreateImage, "vkCreateImage", info, VK_OBJECT_TYPE_IMAGE,
                                 siteName("image", where));
  memory = bindMemory(ctx, handle.get(), MemoryUse::DeviceLocal, vkGetImageMemoryRequirements,
                      vkBindImageMemory, "vkBindImageMemory");
  VkImageViewCreateInfo viewInfo = {VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  viewInfo.image = handle;
  viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
  viewInfo.format = fmt;
  viewInfo.subresourceRange = {aspect, 0, 1, 0, 1};
  view = makeObject<vk::ImageView>(ctx, vkCreateImageView, "vkCreateImageView", viewInfo,
                                   VK_OBJECT_TYPE_IMAGE_VIEW, siteName("image view", where));
}

Submitter::Submitter(const Context& ctx) : ctx_(ctx) {
  // The pool holds this one command buffer and is reset whole before each recording, so it
  // needs no per-buffer reset flag (best practices: resetting a pool is the cheaper way).
  VkCommandPoolCreateInfo poolInfo = {VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.queueFamilyIndex = ctx.queueFamily;
  pool_ = makeObject<vk::CommandPool>(ctx, vkCreateCommandPool, "vkCreateCommandPool", poolInfo,
                                      VK_OBJECT_TYPE_COMMAND_POOL, "submitter's command pool");
  VkCommandBufferAllocateInfo info = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = pool_;
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(ctx.device, &info, &cmd_));
  VkFenceCreateInfo fenceInfo = {VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  nameObject(ctx, VK_OBJECT_TYPE_COMMAND_BUFFER, cmd_, "submitter's command buffer");
  fence_ = makeObject<vk::Fence>(ctx, vkCreateFence, "vkCreateFence", fenceInfo,
                                 VK_OBJECT_TYPE_FENCE, "submitter's fence");
}

VkCommandBuffer Submitter::begin() {
  ctx_.recordings.fetch_add(1, std::memory_order_relaxed);
  VK_CHECK(vkResetCommandPool(ctx_.device, pool_, 0));
  VkCommandBufferBeginInfo info = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd_, &info));
  return cmd_;
}

void Submitter::submitAndWait(double timeoutSeconds) {
  VK_CHECK(vkEndCommandBuffer(cmd_));
  VkCommandBufferSubmitInfo cmdInfo = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = cmd_;
  VkSubmitInfo2 submit = {VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmdInfo;
  VK_CHECK(vkResetFences(ctx_.device, 1, fence_.ptr()));
  VK_CHECK(vkQueueSubmit2(ctx_.queue, 1, &submit, fence_));
  VkResult r =
      vkWaitForFences(ctx_.device, 1, fence_.ptr(), VK_TRUE, uint64_t(timeoutSeconds * 1e9));
  if (r == VK_TIMEOUT)
    throw VulkanError(
        "vkWaitForFences: the GPU did not finish within " + std::to_string(timeoutSeconds) + " s",
        r);
  VK_CHECK(r);
}

namespace {

// Copy write -> any later read: the barrier's second scope covers every command submitted after
// it, so the frames that read an uploaded buffer need no barrier of their own for it. Every stage
// that reads an uploaded buffer, named (best practices: not ALL_COMMANDS).
void uploadBarrier(VkCommandBuffer cmd) {
  constexpr VkPipelineStageFlags2 kReaders =
      VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
      VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, kReaders,
                VK_ACCESS_2_MEMORY_READ_BIT);
}

void checkFits(uint64_t size, const Buffer& dst) {
  if (size > dst.size)
    throw std::runtime_error("upload of " + std::to_string(size) + " bytes into a buffer of " +
                             std::to_string(dst.size));
}

}  // namespace

void upload(const Context& ctx, Submitter& submitter, Buffer& dst,
            std::span<const std::byte> bytes) {
  uploadFilled(ctx, submitter, dst, bytes.size(), 1,
               [&](uint64_t offset, std::span<std::byte> out) {
                 std::memcpy(out.data(), bytes.data() + offset, out.size());
               });
}

void uploadFilled(const Context& ctx, Submitter& submitter, Buffer& dst, uint64_t size,
                  uint64_t align, const UploadFill& fill) {
  if (size == 0) return;
  checkFits(size, dst);
  if (dst.mapped) {
    fill(0, {static_cast<std::byte*>(dst.mapped), size_t(size)});
    return;
  }
  const uint64_t pieceBytes = std::max(align, kStagingBytes / align * align);
  Buffer staging(ctx, std::min(size, pieceBytes), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                 MemoryUse::Upload);
  for (uint64_t offset = 0; offset < size; offset += pieceBytes) {
    const uint64_t n = std::min(pieceBytes, size - offset);
    fill(offset, {static_cast<std::byte*>(staging.mapped), size_t(n)});
    VkCommandBuffer cmd = submitter.begin();
    const VkBufferCopy region = {0, offset, n};
    vkCmdCopyBuffer(cmd, staging.handle, dst.handle, 1, &region);
    uploadBarrier(cmd);
    submitter.submitAndWait();  // the staging buffer is written again for the next piece
  }
}

void copyBuffer(VkCommandBuffer cmd, const Buffer& src, const Buffer& dst, VkDeviceSize dstOffset,
                VkDeviceSize size) {
  if (size == 0) return;
  const VkBufferCopy region = {0, dstOffset, size};
  vkCmdCopyBuffer(cmd, src.handle, dst.handle, 1, &region);
}

}  // namespace lookout::gpu
