// The point cull's counts brought back to the host: every segment's DrawCmd and SegmentStats,
// added up into the frame's CullStats after the fence; with a CullOutput asked for, also the
// survivors and their input indices, gathered from the segments in input order.
#pragma once

#include "cull/cull_stats.h"
#include "gpu/pass.h"
#include "gpu/points.h"
#include "shared.h"
#include "vk/resources.h"

#include <cstdint>
#include <vector>

namespace lookout::gpu {

// The cull's output brought back to the host and gathered from the segments, in input order.
struct CullOutput {
  std::vector<glm::vec4> survivors;        // view space
  std::vector<uint32_t> indices;           // input index of each survivor
  std::vector<DrawCmd> drawCmds;           // as the GPU wrote them, one per segment
  std::vector<SegmentStats> segmentStats;  // likewise: each segment's removals by reason
};

class PointReadback : public Pass {
 public:
  explicit PointReadback(const Context& ctx) : ctx_(ctx) {}
  // This frame's points (culled earlier in it) and where their survivors go (null: the counts
  // only). Both must outlive the frame.
  void set(const Points& points, CullOutput* output);
  void record(VkCommandBuffer cmd) override;
  const char* label() const override { return "point readback"; }
  // Throws if a segment's DrawCmd is not one the cull can write.
  void collect() override;
  const CullStats& stats() const { return stats_; }  // after the fence

 private:
  const Context& ctx_;
  const Points* points_ = nullptr;
  CullOutput* output_ = nullptr;
  Buffer counts_;  // the DrawCmds, then (at the DrawCmds' buffer size) the SegmentStats
  Buffer survivors_, indices_;
  CullStats stats_;
};

}  // namespace lookout::gpu
