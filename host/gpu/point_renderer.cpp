#include "gpu/point_renderer.h"

#include "gpu/check.h"

#include <glm/ext/matrix_clip_space.hpp>

#include <chrono>
#include <cstring>
#include <string>

namespace lookout::gpu {

namespace {

constexpr uint32_t kTimestampCount = 4;  // frame start, after cull, after draw, after copies

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 barrier = {VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  barrier.srcStageMask = srcStage;
  barrier.srcAccessMask = srcAccess;
  barrier.dstStageMask = dstStage;
  barrier.dstAccessMask = dstAccess;
  VkDependencyInfo dep = {VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dep);
}

void copyWhole(VkCommandBuffer cmd, const Buffer& src, const Buffer& dst, VkDeviceSize dstOffset,
               VkDeviceSize size) {
  if (size == 0) return;
  VkBufferCopy region = {0, dstOffset, size};
  vkCmdCopyBuffer(cmd, src.handle, dst.handle, 1, &region);
}

}  // namespace

CullParams makeCullParams(const Camera& camera, float tolerance, uint32_t count) {
  CullParams p{};
  p.Tr = glm::mat4(transformOf(camera));
  p.eye = glm::vec4(glm::vec3(camera.eye), 1.0f);
  p.Out = glm::vec4(glm::vec3(out(camera.R)), tolerance);
  p.count = count;
  return p;
}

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

PointRenderer::PointRenderer(const Context& ctx) : ctx_(ctx), submitter_(ctx), cull_(ctx) {
  drawCmd_ = Buffer(ctx, sizeof(DrawCmd),
                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |
                        VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                    MemoryUse::DeviceLocal);
  stats_ = Buffer(ctx, sizeof(CullStats),
                  VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                      VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                  MemoryUse::DeviceLocal);
  results_ = Buffer(ctx, sizeof(DrawCmd) + sizeof(CullStats), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                    MemoryUse::Readback);
  if (ctx.timestampValidBits > 0) {
    VkQueryPoolCreateInfo info = {VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = kTimestampCount;
    VK_CHECK(vkCreateQueryPool(ctx.device, &info, nullptr, &timestamps_));
  }
  setPoints({});
}

PointRenderer::~PointRenderer() {
  if (timestamps_) vkDestroyQueryPool(ctx_.device, timestamps_, nullptr);
}

void PointRenderer::setPoints(std::span<const glm::vec4> points) {
  const VkDeviceSize bytes = points.size_bytes();
  const VkDeviceSize range = ctx_.properties.limits.maxStorageBufferRange;
  if (bytes > range)
    throw std::runtime_error(std::to_string(points.size()) + " points (" + std::to_string(bytes) +
                             " bytes) exceed one storage binding on this device (" +
                             std::to_string(range) + " bytes, " + std::to_string(range / 16) +
                             " points)");
  // A zero-size buffer is invalid (VUID-VkBufferCreateInfo-size-00912): keep one vec4 at least.
  const VkDeviceSize size = std::max<VkDeviceSize>(bytes, sizeof(glm::vec4));
  if (points_.size < size) {
    points_ =
        Buffer(ctx_, size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
               MemoryUse::DeviceLocal);
    survivors_ = Buffer(ctx_, size,
                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                            VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                        MemoryUse::DeviceLocal);
    survivorIndex_ = Buffer(ctx_, size / 4,
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            MemoryUse::DeviceLocal);
    survivorsReadback_ = Buffer();
    indexReadback_ = Buffer();
    cull_.bind(points_, survivors_, drawCmd_, stats_, survivorIndex_);
  }
  upload(ctx_, submitter_, points_, std::as_bytes(points));
  count_ = uint32_t(points.size());
}

void PointRenderer::recordCull(VkCommandBuffer cmd, const CullParams& params) {
  if (timestamps_) {
    vkCmdResetQueryPool(cmd, timestamps_, 0, kTimestampCount);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, timestamps_, 0);
  }
  // The previous frame's reads (indirect, vertex, copies) -> this frame's resets and compute
  // writes (write-after-read: execution order only).
  memoryBarrier(cmd,
                VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
                    VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                0, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                0);
  const DrawCmd zeroDraw = {0, 1, 0, 0};
  const CullStats zeroStats = {params.count, 0, 0, 0};
  vkCmdUpdateBuffer(cmd, drawCmd_.handle, 0, sizeof(zeroDraw), &zeroDraw);
  vkCmdUpdateBuffer(cmd, stats_.handle, 0, sizeof(zeroStats), &zeroStats);
  // Counter resets (transfer write) -> the shader's atomics (read and write).
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  cull_.record(cmd, params);
  if (timestamps_)
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, timestamps_, 1);
  // The shader's writes of survivors and counts -> the indirect draw's command read, the vertex
  // fetch of the survivors, and the copies of the counts (and survivors) back to the host.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
                    VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT |
                    VK_ACCESS_2_TRANSFER_READ_BIT);
}

FrameResult PointRenderer::run(const CullParams& params, const ViewSettings* view,
                               std::vector<glm::vec4>* survivors,
                               std::vector<uint32_t>* survivorIndex) {
  if (params.count > count_)
    throw std::runtime_error("cull of " + std::to_string(params.count) + " points but only " +
                             std::to_string(count_) + " are uploaded");
  if (view && (!draw_ || draw_->width() != view->width || draw_->height() != view->height))
    draw_ = std::make_unique<DrawPass>(ctx_, view->width, view->height);
  if (survivors && survivorsReadback_.size < survivors_.size)
    survivorsReadback_ =
        Buffer(ctx_, survivors_.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
  if (survivorIndex && indexReadback_.size < survivorIndex_.size)
    indexReadback_ =
        Buffer(ctx_, survivorIndex_.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);

  VkCommandBuffer cmd = submitter_.begin();
  recordCull(cmd, params);
  if (view) draw_->record(cmd, survivors_, drawCmd_, makeDrawParams(*view));
  if (timestamps_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT, timestamps_, 2);
  copyWhole(cmd, drawCmd_, results_, 0, sizeof(DrawCmd));
  copyWhole(cmd, stats_, results_, sizeof(DrawCmd), sizeof(CullStats));
  // Survivors are copied whole (as many as could be kept): the count is not known on the host.
  if (survivors) copyWhole(cmd, survivors_, survivorsReadback_, 0, VkDeviceSize(params.count) * 16);
  if (survivorIndex)
    copyWhole(cmd, survivorIndex_, indexReadback_, 0, VkDeviceSize(params.count) * 4);
  // The copies' writes -> the host's reads after the fence.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  if (timestamps_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, timestamps_, 3);

  const auto start = std::chrono::steady_clock::now();
  submitter_.submitAndWait();
  FrameResult result;
  result.submitToFenceMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  std::memcpy(&result.drawCmd, results_.mapped, sizeof(DrawCmd));
  std::memcpy(&result.stats, static_cast<const char*>(results_.mapped) + sizeof(DrawCmd),
              sizeof(CullStats));
  if (result.drawCmd.vertexCount > params.count)
    throw std::runtime_error("the cull reported " + std::to_string(result.drawCmd.vertexCount) +
                             " survivors of " + std::to_string(params.count) + " points");
  result.stats.kept = result.drawCmd.vertexCount;
  result.stats.culled = result.stats.pointsIn - result.stats.kept;
  if (survivors) {
    const auto* data = static_cast<const glm::vec4*>(survivorsReadback_.mapped);
    survivors->assign(data, data + result.drawCmd.vertexCount);
  }
  if (survivorIndex) {
    const auto* data = static_cast<const uint32_t*>(indexReadback_.mapped);
    survivorIndex->assign(data, data + result.drawCmd.vertexCount);
  }
  if (timestamps_) {
    uint64_t ticks[kTimestampCount] = {};
    VK_CHECK(vkGetQueryPoolResults(ctx_.device, timestamps_, 0, kTimestampCount, sizeof(ticks),
                                   ticks, sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    const uint32_t bits = ctx_.timestampValidBits;
    if (bits < 64)
      for (uint64_t& t : ticks) t &= (uint64_t(1) << bits) - 1;
    const double msPerTick = ctx_.properties.limits.timestampPeriod * 1e-6;
    result.gpu.valid = true;
    result.gpu.cullMs = double(ticks[1] - ticks[0]) * msPerTick;
    result.gpu.drawMs = double(ticks[2] - ticks[1]) * msPerTick;
    result.gpu.copyMs = double(ticks[3] - ticks[2]) * msPerTick;
  }
  return result;
}

FrameResult PointRenderer::cull(const CullParams& params, std::vector<glm::vec4>* survivors,
                                std::vector<uint32_t>* survivorIndex) {
  return run(params, nullptr, survivors, survivorIndex);
}

FrameResult PointRenderer::render(const CullParams& params, const ViewSettings& view) {
  return run(params, &view, nullptr, nullptr);
}

std::span<const uint8_t> PointRenderer::pixels() const {
  if (!draw_) return {};
  return draw_->pixels();
}

}  // namespace lookout::gpu
