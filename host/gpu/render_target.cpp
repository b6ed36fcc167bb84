#include "gpu/render_target.h"

#include "vk/check.h"
#include "vk/srgb.h"

#include <span>
#include <stdexcept>
#include <string>

namespace lookout::gpu {

namespace {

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

bool targetFillable(const Context& ctx) {
  return supports(ctx, kTargetColorFormat, VK_FORMAT_FEATURE_TRANSFER_DST_BIT) &&
         supports(ctx, targetDepthFormat(ctx), VK_FORMAT_FEATURE_TRANSFER_DST_BIT);
}

RenderTarget::RenderTarget(const Context& ctx, uint32_t width, uint32_t height) {
  const uint32_t maxDim = ctx.properties.limits.maxImageDimension2D;
  if (width == 0 || height == 0 || width > maxDim || height > maxDim)
    throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(maxDim) + " on this device");
  if (!supports(ctx, kTargetColorFormat,
                VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
    throw std::runtime_error("device cannot render to R8G8B8A8_UNORM");
  const VkFormat depthFormat = targetDepthFormat(ctx);
  const VkImageUsageFlags fill = targetFillable(ctx) ? VK_IMAGE_USAGE_TRANSFER_DST_BIT : 0;
  color_ = Image(ctx, width, height, kTargetColorFormat,
                 VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | fill,
                 VK_IMAGE_ASPECT_COLOR_BIT);
  // Also a copy source where the format allows: the depth read back (gpu/pixel_readback.h).
  const VkImageUsageFlags readable = supports(ctx, depthFormat, VK_FORMAT_FEATURE_TRANSFER_SRC_BIT)
                                         ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT
                                         : 0;
  depth_ = Image(ctx, width, height, depthFormat,
                 VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | fill | readable,
                 VK_IMAGE_ASPECT_DEPTH_BIT);
  readback_ = Buffer(ctx, VkDeviceSize(width) * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                     MemoryUse::Readback);
}

namespace {

constexpr VkPipelineStageFlags2 kFragmentTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kColorAccess =
    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
constexpr VkAccessFlags2 kDepthAccess =
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;

void copyIn(VkCommandBuffer cmd, const Buffer& from, const Image& to, VkImageAspectFlags aspect) {
  VkBufferImageCopy region = {};
  region.imageSubresource = {aspect, 0, 0, 1};
  region.imageExtent = {to.width, to.height, 1};
  vkCmdCopyBufferToImage(cmd, from.handle, to.handle, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                         &region);
}

VkRenderingAttachmentInfo attachment(const Image& image, VkImageLayout layout, bool load) {
  VkRenderingAttachmentInfo a = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  a.imageView = image.view;
  a.imageLayout = layout;
  a.loadOp = load ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
  // Depth too is stored: the next frame may draw over this one (a streamed file).
  a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  return a;
}

}  // namespace

void RenderTarget::prepare(VkCommandBuffer cmd, const TargetFill& fill, bool keep) const {
  const bool colorFilled = fill.color != nullptr;
  const bool depthFilled = colorFilled && fill.depth != nullptr;
  const VkImageMemoryBarrier2 before[2] = {
      // Previous frame's copy read of the colour image -> this frame's clear, load or copy (WAR).
      imageBarrier(
          color_.handle, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, 0,
          keep && !colorFilled ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL : VK_IMAGE_LAYOUT_UNDEFINED,
          colorFilled ? VK_PIPELINE_STAGE_2_COPY_BIT
                      : VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
          colorFilled ? VK_ACCESS_2_TRANSFER_WRITE_BIT : kColorAccess,
          colorFilled ? VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL
                      : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
      // Previous frame's depth test/writes -> this frame's depth clear or copy (WAW).
      imageBarrier(depth_.handle, VK_IMAGE_ASPECT_DEPTH_BIT,
                   VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                   keep && !depthFilled ? VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL
                                        : VK_IMAGE_LAYOUT_UNDEFINED,
                   depthFilled ? VK_PIPELINE_STAGE_2_COPY_BIT : kFragmentTests,
                   depthFilled ? VK_ACCESS_2_TRANSFER_WRITE_BIT : kDepthAccess,
                   depthFilled ? VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL
                               : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL)};
  pipelineBarrier(cmd, before);
  if (!colorFilled) return;
  copyIn(cmd, *fill.color, color_, VK_IMAGE_ASPECT_COLOR_BIT);
  if (depthFilled) copyIn(cmd, *fill.depth, depth_, VK_IMAGE_ASPECT_DEPTH_BIT);
  // The copies' writes -> the attachments' loads, tests and writes.
  const VkImageMemoryBarrier2 after[2] = {
      imageBarrier(color_.handle, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, kColorAccess,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
      imageBarrier(depth_.handle, VK_IMAGE_ASPECT_DEPTH_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   kFragmentTests, kDepthAccess, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL)};
  pipelineBarrier(cmd, std::span(after, depthFilled ? 2 : 1));
}

void RenderTarget::begin(VkCommandBuffer cmd, const vec4& background,
                         const TargetFill& fill) const {
  // The last frame's images are kept only when asked and there is a last frame; else old
  // contents are discarded (UNDEFINED).
  const bool keep = fill.keepLast && drawn_;
  drawn_ = true;
  prepare(cmd, fill, keep);
  const bool colorFilled = fill.color != nullptr;
  const bool depthFilled = colorFilled && fill.depth != nullptr;
  const vec4 clear = unpackUnorm8(packSrgb(background));
  VkRenderingAttachmentInfo colorAttachment =
      attachment(color_, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, colorFilled || keep);
  colorAttachment.clearValue.color = {{clear.r, clear.g, clear.b, clear.a}};
  VkRenderingAttachmentInfo depthAttachment =
      attachment(depth_, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, depthFilled || keep);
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
  const VkImageMemoryBarrier2 toCopy = imageBarrier(
      color_.handle, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
      VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  pipelineBarrier(cmd, {&toCopy, 1});
  VkBufferImageCopy region = {};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {color_.width, color_.height, 1};
  vkCmdCopyImageToBuffer(cmd, color_.handle, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.handle,
                         1, &region);
  // The copy's buffer write -> the host's read after the fence.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

std::span<const uint8_t> RenderTarget::pixels() const {
  return {static_cast<const uint8_t*>(readback_.mapped), size_t(readback_.size)};
}

}  // namespace lookout::gpu
