#include "gpu/point_renderer.h"

#include "gpu/check.h"
#include "gpu/object_renderer.h"
#include "gpu/observer_pass.h"

#include <glm/ext/matrix_clip_space.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>

namespace lookout::gpu {

namespace {

void copyBuffer(VkCommandBuffer cmd, const Buffer& src, const Buffer& dst, VkDeviceSize dstOffset,
                VkDeviceSize size) {
  if (size == 0) return;
  VkBufferCopy region = {0, dstOffset, size};
  vkCmdCopyBuffer(cmd, src.handle, dst.handle, 1, &region);
}

std::string mib(uint64_t bytes) {
  return std::to_string((bytes + (1 << 20) - 1) >> 20) + " MiB";
}

}  // namespace

struct ObjectLayer {
  ObjectRenderer& renderer;
  const ObjectFrameParams& params;
  DrawPath path;
  ObjectFrame& result;  // written after the fence
};

glm::mat4 projection(const ViewSettings& view) {
  const float aspect = float(view.width) / float(view.height);
  glm::mat4 P =
      glm::perspectiveLH_ZO(float(view.fovYRadians), aspect, view.nearPlane, view.farPlane);
  P[1][1] = -P[1][1];
  return P;
}

DrawParams makeDrawParams(const ViewSettings& view) {
  DrawParams d{};
  d.projection = projection(view);
  d.depthRange = glm::vec4(view.depthNear, view.depthFar, 0, 0);
  d.pointSize = view.pointSize;
  return d;
}

PointRenderer::PointRenderer(const Context& ctx)
    : ctx_(ctx), limits_(cullLimitsOf(ctx)), submitter_(ctx), cull_(ctx) {
  params_ = Buffer(ctx, sizeof(CullParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Upload);
  if (ctx.timestampValidBits > 0) {
    VkQueryPoolCreateInfo info = {VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = kFrameTimestamps;
    VK_CHECK(vkCreateQueryPool(ctx.device, &info, nullptr, &timestamps_));
  }
  if (ctx.features.pipelineStatisticsQuery) {
    VkQueryPoolCreateInfo info = {VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
    info.queryCount = 1;
    info.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_COMPUTE_SHADER_INVOCATIONS_BIT;
    VkResult r = vkCreateQueryPool(ctx.device, &info, nullptr, &statistics_);
    if (r != VK_SUCCESS && timestamps_) vkDestroyQueryPool(ctx.device, timestamps_, nullptr);
    VK_CHECK(r);
  }
  setPoints({});
}

PointRenderer::~PointRenderer() {
  if (timestamps_) vkDestroyQueryPool(ctx_.device, timestamps_, nullptr);
  if (statistics_) vkDestroyQueryPool(ctx_.device, statistics_, nullptr);
}

void PointRenderer::setLimits(const CullLimits& limits) {
  limits_ = limits;
  chunks_ = planChunks(count_, limits_);
  cull_.bind({&params_, &points_, &survivors_, &drawCmds_, &segmentStats_, &survivorIndex_},
             chunks_, limits_.maxGroups);
}

uint32_t PointRenderer::segmentCount() const {
  return uint32_t((uint64_t(count_) + kPointsPerSegment - 1) / kPointsPerSegment);
}

void PointRenderer::setPoints(std::span<const glm::vec4> points) {
  // Check everything before Vulkan sees a request it cannot meet (streaming is later work).
  const uint64_t n = points.size();
  if (n > UINT32_MAX) throw std::runtime_error(std::to_string(n) + " points exceed 2^32");
  const uint64_t segments = (n + kPointsPerSegment - 1) / kPointsPerSegment;
  const uint64_t pointBytes = std::max<uint64_t>(n * sizeof(vec4), sizeof(vec4));
  const uint64_t total = 2 * pointBytes + n * sizeof(uint32_t) +
                         segments * (sizeof(DrawCmd) + sizeof(SegmentStats)) * 2;
  if (ctx_.largestDeviceLocalHeap && total > ctx_.largestDeviceLocalHeap)
    throw std::runtime_error(std::to_string(n) + " points need " + mib(total) +
                             " of device memory; the largest heap of '" + ctx_.info().name +
                             "' has " + mib(ctx_.largestDeviceLocalHeap));
  const uint64_t oneBuffer =
      std::min(ctx_.maxMemoryAllocationSize ? ctx_.maxMemoryAllocationSize : UINT64_MAX,
               ctx_.maxBufferSize ? ctx_.maxBufferSize : UINT64_MAX);
  if (pointBytes > oneBuffer)
    throw std::runtime_error(std::to_string(n) + " points need a " + mib(pointBytes) +
                             " buffer; '" + ctx_.info().name + "' allows at most " +
                             mib(oneBuffer));

  if (points_.size < pointBytes) {
    const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    // Also a vertex buffer: the observer view draws every input point.
    points_ = Buffer(ctx_, pointBytes,
                     storage | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                     MemoryUse::DeviceLocal);
    survivors_ =
        Buffer(ctx_, pointBytes,
               storage | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
               MemoryUse::DeviceLocal);
    survivorIndex_ = Buffer(ctx_, pointBytes / 4, storage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            MemoryUse::DeviceLocal);
    survivorsReadback_ = Buffer();
    indexReadback_ = Buffer();
  }
  const VkDeviceSize cmdBytes = std::max<uint64_t>(segments, 1) * sizeof(DrawCmd);
  if (drawCmds_.size < cmdBytes) {
    drawCmds_ = Buffer(ctx_, cmdBytes,
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |
                           VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       MemoryUse::DeviceLocal);
    segmentStats_ = Buffer(ctx_, cmdBytes,
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                           MemoryUse::DeviceLocal);
    countsReadback_ =
        Buffer(ctx_, 2 * cmdBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
  }
  upload(ctx_, submitter_, points_, std::as_bytes(points));
  count_ = uint32_t(n);
  setLimits(limits_);
}

FrameResult PointRenderer::run(const CullParams& params, const ViewSettings* view,
                               CullOutput* output, CullKernel kernel, const ObserverView* observer,
                               const ObjectLayer* objects) {
  if (objects) objects->renderer.checkPath(objects->path);
  if (view && (!draw_ || draw_->width() != view->width || draw_->height() != view->height))
    draw_ = std::make_unique<DrawPass>(ctx_, view->width, view->height);
  if (observer && (!observer_ || observer_->width() != observer->view.width ||
                   observer_->height() != observer->view.height))
    observer_ = std::make_unique<ObserverPass>(ctx_, observer->view.width, observer->view.height);
  if (output && survivorsReadback_.size < survivors_.size) {
    survivorsReadback_ =
        Buffer(ctx_, survivors_.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    indexReadback_ =
        Buffer(ctx_, survivorIndex_.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
  }
  // The previous frame has finished (its fence was waited for): the uniform can be rewritten.
  std::memcpy(params_.mapped, &params, sizeof(params));
  const uint32_t segments = segmentCount();
  const VkDeviceSize cmdBytes = VkDeviceSize(segments) * sizeof(DrawCmd);

  VkCommandBuffer cmd = submitter_.begin();
  if (timestamps_) {
    vkCmdResetQueryPool(cmd, timestamps_, 0, kFrameTimestamps);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, timestamps_, 0);
  }
  if (statistics_) vkCmdResetQueryPool(cmd, statistics_, 0, 1);
  // The previous frame's reads of the cull's outputs (indirect, vertex, copies) -> this frame's
  // writes of them (write-after-read: an execution dependency is enough).
  memoryBarrier(cmd,
                VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
                    VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                0, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                0);
  if (kernel == CullKernel::Atomic && segments > 0) {
    // The atomic baseline counts into each chunk's first DrawCmd: start them at {0, 1, 0, 0}.
    for (const Chunk& c : chunks_) {
      const DrawCmd zero = {0, 1, 0, 0};
      vkCmdUpdateBuffer(cmd, drawCmds_.handle, VkDeviceSize(c.firstSegment) * sizeof(DrawCmd),
                        sizeof(zero), &zero);
    }
    // The counter resets (transfer write) -> the shader's atomics (read and write).
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  }
  if (statistics_) vkCmdBeginQuery(cmd, statistics_, 0, 0);
  cull_.record(cmd, kernel, output != nullptr);
  if (statistics_) vkCmdEndQuery(cmd, statistics_, 0);
  // The objects' cull carries its own barriers (its previous reads -> its writes; its writes of
  // commands, counts and stats -> the indirect draw and the copies); it touches no point buffer.
  if (objects) objects->renderer.recordCull(cmd, objects->params, objects->path);
  if (timestamps_)
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, timestamps_, 1);
  // The cull's writes of survivors, DrawCmds and stats -> the indirect draw's command read, the
  // vertex fetch of the survivors, and the copies back to the host.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
                    VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT |
                    VK_ACCESS_2_TRANSFER_READ_BIT);
  uint32_t objectCalls = 0;
  if (view && objects) {
    // One target, one depth buffer: the points, then the meshes tested against their depth.
    // Both draws are in one rendering scope, so attachment writes are ordered by rasterization
    // order and need no barrier between them.
    draw_->target().begin(cmd, view->background);
    draw_->recordPoints(cmd, survivors_, drawCmds_, segments, makeDrawParams(*view));
    objectCalls =
        objects->renderer.recordDraw(cmd, draw_->target(), objects->params, *view, objects->path);
    draw_->target().end(cmd);
  } else if (view) {
    draw_->record(cmd, survivors_, drawCmds_, segments, makeDrawParams(*view), view->background);
  }
  // The observer reads the input points (written before this frame) and its own buffers only.
  // With objects it also reads their spheres (uploaded before this frame) and its own uniform.
  if (observer && objects) {
    const ObserverObjects seen{objects->renderer, objects->params};
    observer_->record(cmd, points_, count_, params, *observer, &seen);
  } else if (observer) {
    observer_->record(cmd, points_, count_, params, *observer);
  }
  if (timestamps_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT, timestamps_, 2);
  copyBuffer(cmd, drawCmds_, countsReadback_, 0, cmdBytes);
  copyBuffer(cmd, segmentStats_, countsReadback_, drawCmds_.size,
             VkDeviceSize(segments) * sizeof(SegmentStats));
  if (objects) objects->renderer.recordReadback(cmd);
  if (output) {
    copyBuffer(cmd, survivors_, survivorsReadback_, 0, VkDeviceSize(count_) * sizeof(vec4));
    copyBuffer(cmd, survivorIndex_, indexReadback_, 0, VkDeviceSize(count_) * sizeof(uint32_t));
  }
  // The copies' writes -> the host's reads after the fence.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  if (timestamps_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, timestamps_, 3);

  const auto start = std::chrono::steady_clock::now();
  submitter_.submitAndWait();
  FrameResult result;
  result.submitToFenceMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  result.segments = segments;
  result.chunks = uint32_t(chunks_.size());
  if (objects) {
    objects->result = objects->renderer.readback(objects->path);
    objects->result.drawCalls = objectCalls;
    objects->result.submitToFenceMs = result.submitToFenceMs;
  }

  // Add up the segments. The stable kernel writes every segment; the atomic one only counts.
  const auto* cmds = static_cast<const DrawCmd*>(countsReadback_.mapped);
  const auto* why = reinterpret_cast<const SegmentStats*>(
      static_cast<const char*>(countsReadback_.mapped) + drawCmds_.size);
  CullStats& s = result.stats;
  s.pointsIn = count_;
  if (isStable(kernel)) {
    for (uint32_t i = 0; i < segments; ++i) {
      if (cmds[i].vertexCount > kPointsPerSegment || cmds[i].firstVertex != i * kPointsPerSegment)
        throw std::runtime_error("segment " + std::to_string(i) + " has an invalid DrawCmd (" +
                                 std::to_string(cmds[i].vertexCount) + " at " +
                                 std::to_string(cmds[i].firstVertex) + ")");
      s.kept += cmds[i].vertexCount;
      s.nonFinite += why[i].nonFinite;
      s.behind += why[i].behind;
      s.beyondFar += why[i].beyondFar;
      s.outsideSides += why[i].outsideSides;
    }
  } else if (kernel == CullKernel::Atomic) {
    for (const Chunk& c : chunks_) s.kept += cmds[c.firstSegment].vertexCount;
  }
  s.culled = s.pointsIn - std::min(s.kept, s.pointsIn);

  if (output && isStable(kernel)) {
    const auto* view4 = static_cast<const glm::vec4*>(survivorsReadback_.mapped);
    const auto* index = static_cast<const uint32_t*>(indexReadback_.mapped);
    output->drawCmds.assign(cmds, cmds + segments);
    output->survivors.clear();
    output->indices.clear();
    output->survivors.reserve(s.kept);
    output->indices.reserve(s.kept);
    for (const DrawCmd& c : output->drawCmds) {
      output->survivors.insert(output->survivors.end(), view4 + c.firstVertex,
                               view4 + c.firstVertex + c.vertexCount);
      output->indices.insert(output->indices.end(), index + c.firstVertex,
                             index + c.firstVertex + c.vertexCount);
    }
  }
  if (timestamps_) {
    result.gpu = readFrameTimes(ctx_, timestamps_);
  }
  if (statistics_) {
    uint64_t invocations = 0;
    VK_CHECK(vkGetQueryPoolResults(ctx_.device, statistics_, 0, 1, sizeof(invocations),
                                   &invocations, sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    result.computeInvocations = invocations;
  }
  return result;
}

FrameResult PointRenderer::cull(const CullParams& params, CullOutput* output, CullKernel kernel) {
  return run(params, nullptr, output, kernel);
}

FrameResult PointRenderer::render(const CullParams& params, const ViewSettings& view) {
  return run(params, &view, nullptr, CullKernel::Stable);
}

FrameResult PointRenderer::render(const CullParams& params, const ViewSettings& view,
                                  const ObserverView& observer) {
  return run(params, &view, nullptr, CullKernel::Stable, &observer);
}

FrameResult PointRenderer::render(const CullParams& params, const ViewSettings& view,
                                  ObjectRenderer& objects, const ObjectFrameParams& objectParams,
                                  DrawPath path, ObjectFrame& objectFrame) {
  const ObjectLayer layer{objects, objectParams, path, objectFrame};
  return run(params, &view, nullptr, CullKernel::Stable, nullptr, &layer);
}

FrameResult PointRenderer::render(const CullParams& params, const ViewSettings& view,
                                  const ObserverView& observer, ObjectRenderer& objects,
                                  const ObjectFrameParams& objectParams, DrawPath path,
                                  ObjectFrame& objectFrame) {
  const ObjectLayer layer{objects, objectParams, path, objectFrame};
  return run(params, &view, nullptr, CullKernel::Stable, &observer, &layer);
}

std::span<const uint8_t> PointRenderer::observerPixels() const {
  if (!observer_) return {};
  return observer_->pixels();
}

std::span<const uint8_t> PointRenderer::pixels() const {
  if (!draw_) return {};
  return draw_->pixels();
}

}  // namespace lookout::gpu
