#include "gpu/point_readback.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lookout::gpu {

void PointReadback::set(const Points& points, CullOutput* output) {
  points_ = &points;
  output_ = output;
  // The previous frame has finished: its buffers can be replaced.
  if (counts_.size < 2 * points.drawCmds().size)
    counts_ = Buffer(ctx_, 2 * points.drawCmds().size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                     MemoryUse::Readback);
  if (output && survivors_.size < points.survivors().size) {
    survivors_ = Buffer(ctx_, points.survivors().size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                        MemoryUse::Readback);
    indices_ = Buffer(ctx_, points.survivorIndex().size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                      MemoryUse::Readback);
  }
}

void PointReadback::record(VkCommandBuffer cmd) {
  const Points& p = *points_;
  const uint32_t segments = p.segmentCount();
  copyBuffer(cmd, p.drawCmds(), counts_, 0, VkDeviceSize(segments) * sizeof(DrawCmd));
  copyBuffer(cmd, p.segmentStats(), counts_, p.drawCmds().size,
             VkDeviceSize(segments) * sizeof(SegmentStats));
  if (output_) {
    copyBuffer(cmd, p.survivors(), survivors_, 0, VkDeviceSize(p.count()) * sizeof(vec4));
    copyBuffer(cmd, p.survivorIndex(), indices_, 0, VkDeviceSize(p.count()) * sizeof(uint32_t));
  }
  // The copies' writes -> the host's reads after the fence.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

void PointReadback::collect() {
  // Add up the segments: the stable kernel writes every one.
  const Points& p = *points_;
  const uint32_t segments = p.segmentCount();
  const auto* cmds = static_cast<const DrawCmd*>(counts_.mapped);
  const auto* why = reinterpret_cast<const SegmentStats*>(static_cast<const char*>(counts_.mapped) +
                                                          p.drawCmds().size);
  CullStats s;
  s.pointsIn = p.count();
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
  s.culled = s.pointsIn - std::min(s.kept, s.pointsIn);
  stats_ = s;
  if (!output_) return;
  CullOutput& out = *output_;
  const auto* view4 = static_cast<const glm::vec4*>(survivors_.mapped);
  const auto* index = static_cast<const uint32_t*>(indices_.mapped);
  out.drawCmds.assign(cmds, cmds + segments);
  out.segmentStats.assign(why, why + segments);
  out.survivors.clear();
  out.indices.clear();
  out.survivors.reserve(s.kept);
  out.indices.reserve(s.kept);
  for (const DrawCmd& c : out.drawCmds) {
    out.survivors.insert(out.survivors.end(), view4 + c.firstVertex,
                         view4 + c.firstVertex + c.vertexCount);
    out.indices.insert(out.indices.end(), index + c.firstVertex,
                       index + c.firstVertex + c.vertexCount);
  }
}

}  // namespace lookout::gpu
