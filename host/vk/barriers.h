// Every barrier lookout records (synchronization2), as niagara's resources.h: an image barrier
// is built by imageBarrier() and recorded by pipelineBarrier(); buffers are covered by one global
// memory barrier (memoryBarrier), which orders the same accesses as a buffer barrier would with
// less to say (the Khronos synchronization examples prefer it). Each call site says in a comment
// which write it orders before which read.
#pragma once

#include <vulkan/vulkan.h>

#include <span>

namespace lookout::gpu {

// One global memory barrier: `src` writes made available and visible to `dst`.
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// A layout transition of a whole one-level, one-layer image with its access scopes.
VkImageMemoryBarrier2 imageBarrier(VkImage image, VkImageAspectFlags aspect,
                                   VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                                   VkImageLayout oldLayout, VkPipelineStageFlags2 dstStage,
                                   VkAccessFlags2 dstAccess, VkImageLayout newLayout);

// Records `images` in one vkCmdPipelineBarrier2.
void pipelineBarrier(VkCommandBuffer cmd, std::span<const VkImageMemoryBarrier2> images);

}  // namespace lookout::gpu
