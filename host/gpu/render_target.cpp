#include "gpu/render_target.h"

#include "gpu/check.h"

#include <stdexcept>
#include <string>

namespace lookout::gpu {

namespace {

const VkImageSubresourceRange kColorRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
const VkImageSubresourceRange kDepthRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};

bool supports(const Context& ctx, VkFormat format, VkFormatFeatureFlags need) {
  VkFormatProperties p;
  vkGetPhysicalDeviceFormatProperties(ctx.physical, format, &p);
  return (p.optimalTilingFeatures & need) == need;
}

}  // namespace

VkFormat targetDepthFormat(const Context& ctx) {
  // The spec requires one of these two as a depth attachment; prefer the float one.
  for (VkFormat f : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_X8_D24_UNORM_PACK32, VK_FORMAT_D16_UNORM})
    if (supports(ctx, f, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT)) return f;
  throw std::runtime_error("device has no depth attachment format");
}

RenderTarget::RenderTarget(const Context& ctx, uint32_t width, uint32_t height) {
  const uint32_t maxDim = ctx.properties.limits.maxImageDimension2D;
  if (width == 0 || height == 0 || width > maxDim || height > maxDim)
    throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(maxDim) + " on this device");
  if (!supports(ctx, kTargetColorFormat,
                VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
    throw std::runtime_error("device cannot render to R8G8B8A8_SRGB");
  const VkFormat depthFormat = targetDepthFormat(ctx);
  color_ = Image(ctx, width, height, kTargetColorFormat,
                 VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                 VK_IMAGE_ASPECT_COLOR_BIT);
  depth_ = Image(ctx, width, height, depthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                 VK_IMAGE_ASPECT_DEPTH_BIT);
  readback_ = Buffer(ctx, VkDeviceSize(width) * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                     MemoryUse::Readback);
}

void RenderTarget::begin(VkCommandBuffer cmd, const vec4& background) const {
  VkImageMemoryBarrier2 toAttachment[2] = {{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2},
                                           {VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2}};
  // Previous frame's copy read of the colour image -> this frame's clear/write (WAR); old
  // contents are discarded (UNDEFINED).
  toAttachment[0].srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  toAttachment[0].srcAccessMask = 0;
  toAttachment[0].dstStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  toAttachment[0].dstAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  toAttachment[0].oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  toAttachment[0].newLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  toAttachment[0].image = color_.handle;
  toAttachment[0].subresourceRange = kColorRange;
  // Previous frame's depth test/writes -> this frame's depth clear (WAW).
  toAttachment[1].srcStageMask = VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  toAttachment[1].srcAccessMask = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  toAttachment[1].dstStageMask =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  toAttachment[1].dstAccessMask = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  toAttachment[1].oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  toAttachment[1].newLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  toAttachment[1].image = depth_.handle;
  toAttachment[1].subresourceRange = kDepthRange;
  VkDependencyInfo dep = {VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 2;
  dep.pImageMemoryBarriers = toAttachment;
  vkCmdPipelineBarrier2(cmd, &dep);

  VkRenderingAttachmentInfo colorAttachment = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  colorAttachment.imageView = color_.view;
  colorAttachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  colorAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  colorAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  colorAttachment.clearValue.color = {{background.r, background.g, background.b, background.a}};
  VkRenderingAttachmentInfo depthAttachment = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depthAttachment.imageView = depth_.view;
  depthAttachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depthAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depthAttachment.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering = {VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {color_.width, color_.height}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &colorAttachment;
  rendering.pDepthAttachment = &depthAttachment;
  vkCmdBeginRendering(cmd, &rendering);

  VkViewport viewport = {0, 0, float(color_.width), float(color_.height), 0.0f, 1.0f};
  VkRect2D scissor = {{0, 0}, {color_.width, color_.height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void RenderTarget::end(VkCommandBuffer cmd) const {
  vkCmdEndRendering(cmd);

  // Colour attachment writes -> the copy's read of the image.
  VkImageMemoryBarrier2 toCopy = {VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  toCopy.srcStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  toCopy.srcAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  toCopy.dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  toCopy.dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
  toCopy.oldLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  toCopy.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  toCopy.image = color_.handle;
  toCopy.subresourceRange = kColorRange;
  VkDependencyInfo dep = {VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &toCopy;
  vkCmdPipelineBarrier2(cmd, &dep);

  VkBufferImageCopy region = {};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {color_.width, color_.height, 1};
  vkCmdCopyImageToBuffer(cmd, color_.handle, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.handle,
                         1, &region);

  // The copy's buffer write -> the host's read after the fence.
  VkBufferMemoryBarrier2 toHost = {VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
  toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  toHost.buffer = readback_.handle;
  toHost.size = VK_WHOLE_SIZE;
  dep = {VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.bufferMemoryBarrierCount = 1;
  dep.pBufferMemoryBarriers = &toHost;
  vkCmdPipelineBarrier2(cmd, &dep);
}

std::span<const uint8_t> RenderTarget::pixels() const {
  return {static_cast<const uint8_t*>(readback_.mapped), size_t(readback_.size)};
}

}  // namespace lookout::gpu
