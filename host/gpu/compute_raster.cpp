#include "gpu/compute_raster.h"

#include "gpu/cull_pass.h"
#include "vk/check.h"
#include "vk/embedded_shaders.h"
#include "vk/graphics_pipeline.h"
#include "vk/srgb.h"
#include "vk/vk_objects.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lookout::gpu {

namespace {

constexpr VkDeviceSize kWordBytes = sizeof(glm::uvec2);

// The resolve handles pixels in fours (raster_resolve.comp): the buffers hold whole quads.
uint64_t quadsOf(uint32_t width, uint32_t height) {
  return (uint64_t(width) * height + 3) / 4;
}

// A CPU device runs one workgroup per thread at a time and pays a start-up cost per group; this
// many groups keep its threads busy and leave each invocation a run of quads (docs/performance.md).
constexpr uint64_t kResolveGroupsOnCpu = 1024;

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

}  // namespace

float ComputeRaster::subpixels(const Context& ctx) {
  return float(1u << std::min(ctx.properties.limits.subPixelPrecisionBits, 16u));
}

bool ComputeRaster::fits(const Context& ctx, uint32_t width, uint32_t height) {
  return quadsOf(width, height) * 4 * kWordBytes <= ctx.properties.limits.maxStorageBufferRange;
}

ComputeRaster::ComputeRaster(const Context& ctx, bool packed, RasterSplit split)
    : ctx_(ctx),
      packed_(packed),
      splatBindings_(ctx, VK_PIPELINE_BIND_POINT_COMPUTE, VK_SHADER_STAGE_COMPUTE_BIT,
                     {{kBindingRasterSurvivors, kStorage},
                      {kBindingRasterDrawCmds, kStorage},
                      {kBindingRasterPixels, kStorage},
                      {kBindingSurvivorInputIndex, kStorage},
                      {kBindingPointColors, kStorage}},
                     sizeof(RasterParams)),
      resolveBindings_(ctx, VK_PIPELINE_BIND_POINT_COMPUTE, VK_SHADER_STAGE_COMPUTE_BIT,
                       {{kBindingRasterPixels, kStorage},
                        {kBindingRasterColors, kStorage},
                        {kBindingRasterDepths, kStorage}},
                       sizeof(RasterParams)) {
  if (packed && !ctx.features.int64Atomics)
    throw std::runtime_error("device '" + ctx.info().name +
                             "' has no 64-bit storage-buffer atomics (shaderBufferInt64Atomics); "
                             "the compute rasterizer's 32-bit fallback works without them");
  if (!targetFillable(ctx))
    throw std::runtime_error("device '" + ctx.info().name +
                             "' cannot copy into its colour or depth attachments (transfer dst), "
                             "which the compute rasterizer fills");
  const VkFormat depthFormat = targetDepthFormat(ctx);
  if (depthFormat != VK_FORMAT_D32_SFLOAT && depthFormat != VK_FORMAT_X8_D24_UNORM_PACK32)
    throw std::runtime_error(
        "the compute rasterizer writes D32_SFLOAT or X8_D24 depth, not the "
        "depth format of '" +
        ctx.info().name + "'");
  maxPointSize_ = ctx.features.largePoints ? ctx.properties.limits.pointSizeRange[1] : 1.0f;
  cpuDevice_ = ctx.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  // The work split by the kind of device, as the cull's (stableKernelFor), unless forced.
  segmentPerInvocation_ = split == RasterSplit::Device
                              ? stableKernelFor(ctx) == CullKernel::StableLanes
                              : split == RasterSplit::SegmentPerInvocation;
  const VkBool32 perSegment = segmentPerInvocation_;
  const VkSpecializationMapEntry entry = {0, 0, sizeof(VkBool32)};
  const VkSpecializationInfo spec = {1, &entry, sizeof(perSegment), &perSegment};
  splat_ = makeComputePipeline(ctx, splatBindings_.layout(),
                               packed ? spirv::rasterPoints64Comp() : spirv::rasterPoints32Comp(),
                               &spec);
  const uint32_t depthTexel =
      depthFormat == VK_FORMAT_D32_SFLOAT ? kRasterDepthFloat : kRasterDepthUnorm24;
  const VkSpecializationMapEntry texelEntry = {0, 0, sizeof(uint32_t)};
  const VkSpecializationInfo texelSpec = {1, &texelEntry, sizeof(depthTexel), &depthTexel};
  resolve_ =
      makeComputePipeline(ctx, resolveBindings_.layout(), spirv::rasterResolveComp(), &texelSpec);
}

void ComputeRaster::bindCull(const RasterBindings& b) {
  cull_ = b;
  maxGroups_ = std::max(b.maxGroups, 1u);
}

// The words for this size (the previous frame has finished).
void ComputeRaster::prepareImage() {
  if (!cull_.survivors) throw std::logic_error("ComputeRaster: bindCull before the first frame");
  const uint32_t w = draw_.width, h = draw_.height;
  if (!fits(ctx_, w, h))
    throw std::runtime_error("a " + std::to_string(w) + "x" + std::to_string(h) +
                             " image's raster words exceed one storage binding on '" +
                             ctx_.info().name + "' (use --raster pipeline)");
  if (w == width_ && h == height_ && (!keepWords_ || pixelsReadback_.size)) return;
  const VkDeviceSize quads = quadsOf(w, h), bytes = quads * 4 * kWordBytes;
  if (pixels_.size != bytes) {
    pixels_ = Buffer(ctx_, bytes,
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                         VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                     MemoryUse::DeviceLocal);
    const VkBufferUsageFlags texels =
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    colors_ = Buffer(ctx_, quads * 16, texels, MemoryUse::DeviceLocal);
    depths_ = Buffer(ctx_, quads * 16, texels, MemoryUse::DeviceLocal);
  }
  if (keepWords_ && pixelsReadback_.size != bytes)
    pixelsReadback_ = Buffer(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
  width_ = w;
  height_ = h;
}

void ComputeRaster::bindSplat(VkCommandBuffer cmd, const Chunk& k) {
  const VkDeviceSize first = VkDeviceSize(k.firstPoint) * 4, bytes = VkDeviceSize(k.count) * 4;
  splatBindings_.bind(
      cmd, {bufferRange(*cull_.survivors, VkDeviceSize(k.firstPoint) * sizeof(vec4),
                        VkDeviceSize(k.count) * sizeof(vec4)),
            bufferRange(*cull_.drawCmds, VkDeviceSize(k.firstSegment) * sizeof(DrawCmd),
                        VkDeviceSize(k.segments) * sizeof(DrawCmd)),
            bufferRange(pixels_, 0, pixels_.size), bufferRange(*cull_.survivorIndex, first, bytes),
            // Without colours the binding is never read; it is bound to something valid.
            bufferRange(cull_.colors ? *cull_.colors : *cull_.survivorIndex, first, bytes)});
}

RasterParams ComputeRaster::params(uint32_t pass, const Chunk* chunk) const {
  RasterParams p{};
  p.projection = draw_.params.projection;
  p.depthRange = draw_.params.depthRange;
  p.pointSize = std::min(draw_.params.pointSize, maxPointSize_);
  p.width = width_;
  p.height = height_;
  if (chunk) {
    p.segments = chunk->segments;
    p.firstSegment = chunk->firstSegment;
    p.firstPoint = chunk->firstPoint;
  }
  p.pass = pass;
  p.subpixels = subpixels(ctx_);
  p.clipXY = ctx_.pointsClippedAtSides ? 1u : 0u;
  p.background = packSrgb(draw_.background);
  p.pointColors = cull_.colors ? 1u : 0u;
  return p;
}

void ComputeRaster::set(const PointDraw& draw) {
  // The fallback's second pass keeps the least payload of this frame's points at the depth its
  // first pass left: a payload left by an earlier frame's farther point would win it.
  if (draw.overLast && !packed_)
    throw std::runtime_error(
        "the 32-bit compute rasterizer cannot draw over the last frame "
        "(a streamed file): use --raster compute or pipeline");
  if (draw.overLast && pixels_.size != quadsOf(draw.width, draw.height) * 4 * kWordBytes)
    throw std::logic_error("ComputeRaster: a frame drawn over the last one has its size");
  draw_ = draw;
  prepareImage();
}

void ComputeRaster::recordBeforeTarget(VkCommandBuffer cmd, TargetFill* fill) {
  if (!fill) throw std::logic_error("ComputeRaster: it fills the target, so it draws first");
  const DebugLabel label(ctx_, cmd, "compute raster");
  // The previous frame's splat writes, resolve reads and copy of the words -> this clear.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT);
  if (!draw_.overLast) vkCmdFillBuffer(cmd, pixels_.handle, 0, pixels_.size, kRasterEmpty);
  // The clear (transfer write) and the cull's survivors and DrawCmds (compute writes) -> the
  // splat's atomics and reads.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, splat_);
  const uint32_t passes[2] = {packed_ ? kRasterPassPacked : kRasterPassDepth, kRasterPassPayload};
  for (uint32_t k = 0; k < (packed_ ? 1u : 2u); ++k) {
    if (k == 1)
      // The depth pass's atomics -> the slot pass's reads of the depths and its atomics.
      memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    for (const Chunk& chunk : cull_.chunks) {
      const RasterParams p = params(passes[k], &chunk);
      bindSplat(cmd, chunk);
      splatBindings_.pushConstants(cmd, &p, sizeof(p));
      const uint64_t items =
          uint64_t(chunk.segments) * (segmentPerInvocation_ ? 1 : kPointsPerSegment);
      const uint64_t groups = (items + kRasterWorkgroupSize - 1) / kRasterWorkgroupSize;
      vkCmdDispatch(cmd, uint32_t(std::min<uint64_t>(groups, maxGroups_)), 1, 1);
    }
  }
  // The splat's words -> the resolve's reads (and the copy back). The previous frame's copies of
  // the texels into the target -> this resolve's writes of them (WAR).
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                    VK_ACCESS_2_TRANSFER_READ_BIT);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, resolve_);
  resolveBindings_.bind(
      cmd, {bufferRange(pixels_, 0, pixels_.size), bufferRange(colors_), bufferRange(depths_)});
  RasterParams p = params(kRasterPassPacked, nullptr);
  p.resolveDepth = fill->depthTestedLater ? 1u : 0u;
  resolveBindings_.pushConstants(cmd, &p, sizeof(p));
  const uint64_t groups =
      (quadsOf(width_, height_) + kRasterWorkgroupSize - 1) / kRasterWorkgroupSize;
  const uint64_t most =
      cpuDevice_ ? std::min<uint64_t>(kResolveGroupsOnCpu, maxGroups_) : maxGroups_;
  vkCmdDispatch(cmd, uint32_t(std::min(groups, most)), 1, 1);
  // The resolve's texels -> the target's copies of them (RenderTarget::begin).
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  fill->color = &colors_;
  fill->depth = fill->depthTestedLater ? &depths_ : nullptr;
  if (keepWords_) {
    const VkBufferCopy region = {0, 0, pixels_.size};
    vkCmdCopyBuffer(cmd, pixels_.handle, pixelsReadback_.handle, 1, &region);
    // The copy's writes -> the host's reads after the fence.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  }
}

void ComputeRaster::recordInTarget(VkCommandBuffer, const RenderTarget& target) {
  // Everything was drawn by the fill; the size check is all that is left.
  if (target.width() != width_ || target.height() != height_)
    throw std::logic_error("ComputeRaster: the target's size is not the frame's");
}

std::span<const glm::uvec2> ComputeRaster::words() const {
  if (!pixelsReadback_.mapped) return {};
  return {static_cast<const glm::uvec2*>(pixelsReadback_.mapped), size_t(width_) * height_};
}

}  // namespace lookout::gpu
