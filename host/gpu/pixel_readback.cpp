#include "gpu/pixel_readback.h"

#include "gpu/compute_raster.h"
#include "gpu/cull_pass.h"
#include "vk/embedded_shaders.h"
#include "vk/vk_objects.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lookout::gpu {

namespace {

constexpr VkPipelineStageFlags2 kFragmentTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

}  // namespace

PixelReadback::PixelReadback(const Context& ctx) : ctx_(ctx), depthFormat_(targetDepthFormat(ctx)) {
  VkFormatProperties p;
  vkGetPhysicalDeviceFormatProperties(ctx.physical, depthFormat_, &p);
  if (!(p.optimalTilingFeatures & VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
    throw std::runtime_error("device '" + ctx.info().name +
                             "' cannot copy from its depth format, which --depth-out, --index-out "
                             "and --shade read");
}

void PixelReadback::bindCull(const RasterBindings& bindings) {
  cull_ = bindings;
}

void PixelReadback::makeIndexPass() {
  const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  bindings_ = std::make_unique<PipelineBindings>(
      ctx_, VK_PIPELINE_BIND_POINT_COMPUTE, VK_SHADER_STAGE_COMPUTE_BIT,
      std::initializer_list<Binding>{{kBindingRasterSurvivors, storage},
                                     {kBindingRasterDrawCmds, storage},
                                     {kBindingRasterDepths, storage},
                                     {kBindingSurvivorInputIndex, storage},
                                     {kBindingPointColors, storage},
                                     {kBindingRasterIndices, storage}},
      uint32_t(sizeof(RasterParams)));
  // The compute rasterizer's work split for the kind of device (compute_raster.cpp).
  segmentPerInvocation_ = stableKernelFor(ctx_) == CullKernel::StableLanes;
  const uint32_t spec[2] = {segmentPerInvocation_ ? 1u : 0u, depthFormat_ == VK_FORMAT_D32_SFLOAT
                                                                 ? kRasterDepthFloat
                                                                 : kRasterDepthUnorm24};
  const VkSpecializationMapEntry entries[2] = {{0, 0, sizeof(VkBool32)},
                                               {1, sizeof(uint32_t), sizeof(uint32_t)}};
  const VkSpecializationInfo info = {2, entries, sizeof(spec), spec};
  pipeline_ = makeComputePipeline(ctx_, bindings_->layout(), spirv::rasterIndexComp(), &info);
}

void PixelReadback::set(const CameraPass& camera, const PointDraw& draw, ReadbackRequest request) {
  camera_ = &camera;
  draw_ = draw;
  request_ = request;
  if (request.index && !pipeline_) makeIndexPass();
  const VkDeviceSize bytes = VkDeviceSize(camera.width()) * camera.height() * 4;
  const VkBufferUsageFlags usage =
      VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  if (depths_.size != bytes) depths_ = Buffer(ctx_, bytes, usage, MemoryUse::Readback);
  if (request.index && indices_.size != 2 * bytes)
    indices_ = Buffer(ctx_, 2 * bytes, usage, MemoryUse::Readback);
  width_ = camera.width();
  height_ = camera.height();
}

RasterParams PixelReadback::params(const Chunk& chunk, uint32_t pass) const {
  RasterParams p{};
  p.projection = draw_.params.projection;
  p.depthRange = draw_.params.depthRange;
  const float maxSize = ctx_.features.largePoints ? ctx_.properties.limits.pointSizeRange[1] : 1.0f;
  p.pointSize = std::min(draw_.params.pointSize, maxSize);
  p.width = width_;
  p.height = height_;
  p.segments = chunk.segments;
  p.firstSegment = chunk.firstSegment;
  p.firstPoint = chunk.firstPoint;
  p.pass = pass;
  p.subpixels = ComputeRaster::subpixels(ctx_);
  p.clipXY = ctx_.pointsClippedAtSides ? 1u : 0u;
  return p;
}

void PixelReadback::recordIndexPass(VkCommandBuffer cmd, uint32_t pass) {
  for (const Chunk& chunk : cull_.chunks) {
    const RasterParams p = params(chunk, pass);
    const VkDeviceSize first = VkDeviceSize(chunk.firstPoint) * 4;
    const VkDeviceSize count = VkDeviceSize(chunk.count) * 4;
    bindings_->bind(
        cmd, {bufferRange(*cull_.survivors, VkDeviceSize(chunk.firstPoint) * sizeof(vec4),
                          VkDeviceSize(chunk.count) * sizeof(vec4)),
              bufferRange(*cull_.drawCmds, VkDeviceSize(chunk.firstSegment) * sizeof(DrawCmd),
                          VkDeviceSize(chunk.segments) * sizeof(DrawCmd)),
              bufferRange(depths_), bufferRange(*cull_.survivorIndex, first, count),
              bufferRange(*cull_.survivorIndex, first, count),  // colours: declared, never read
              bufferRange(indices_)});
    bindings_->pushConstants(cmd, &p, sizeof(p));
    const uint64_t items =
        uint64_t(chunk.segments) * (segmentPerInvocation_ ? 1 : kPointsPerSegment);
    const uint64_t groups = (items + kRasterWorkgroupSize - 1) / kRasterWorkgroupSize;
    vkCmdDispatch(cmd, uint32_t(std::clamp<uint64_t>(groups, 1, cull_.maxGroups)), 1, 1);
  }
}

void PixelReadback::record(VkCommandBuffer cmd) {
  if (!request_.any()) return;
  const Image& depth = camera_->target().depthImage();
  // The previous frame's index pass and copies -> this frame's copy and fill (WAW).
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  // The frame's depth writes (the fill's load, the draws' tests) -> the copy's read.
  const VkImageMemoryBarrier2 toCopy =
      imageBarrier(depth.handle, VK_IMAGE_ASPECT_DEPTH_BIT, kFragmentTests,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                   VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  pipelineBarrier(cmd, {&toCopy, 1});
  VkBufferImageCopy region = {};
  region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
  region.imageExtent = {width_, height_, 1};
  vkCmdCopyImageToBuffer(cmd, depth.handle, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, depths_.handle, 1,
                         &region);
  // The copy's read -> the next frame's depth clear, load or tests, in the layout they expect.
  const VkImageMemoryBarrier2 toTests =
      imageBarrier(depth.handle, VK_IMAGE_ASPECT_DEPTH_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kFragmentTests,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                   VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  pipelineBarrier(cmd, {&toTests, 1});
  if (request_.index) {
    vkCmdFillBuffer(cmd, indices_.handle, 0, indices_.size, kRasterEmpty);
    // The depth copy and the fill (transfer writes) and the cull's survivors, DrawCmds and
    // indices (compute writes) -> the index pass's reads and atomics.
    memoryBarrier(cmd,
                  VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    for (const uint32_t pass : {kRasterPassDepth, kRasterPassPayload}) {
      if (pass == kRasterPassPayload)
        // The distance pass's atomics -> the index pass's reads of them and its atomics.
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
      recordIndexPass(cmd, pass);
    }
  }
  // The copy's and the index pass's writes -> the host's reads after the fence.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

std::span<const uint32_t> PixelReadback::depthTexels() const {
  if (!request_.any() || !depths_.mapped) return {};
  return {static_cast<const uint32_t*>(depths_.mapped), size_t(depths_.size / 4)};
}

void PixelReadback::collect() {
  if (!request_.index) return;
  const auto* matches = static_cast<const glm::uvec2*>(indices_.mapped);
  indexCopy_.resize(size_t(width_) * height_);
  for (size_t i = 0; i < indexCopy_.size(); ++i) indexCopy_[i] = matches[i].x;
}

std::span<const uint32_t> PixelReadback::indices() const {
  if (!request_.index) return {};
  return indexCopy_;
}

}  // namespace lookout::gpu
