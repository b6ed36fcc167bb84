// The bench's baselines, on the cull interface (shaders/cull_common.glsl) and the points and
// buffers of a gpu::Points, timed like the renderer's own cull:
// - nocompact: the stable cull's loads, decision, transform and stores with no compaction (the
//   device's ceiling for any stable cull), in the work split of the device's stable kernel;
// - atomic: the peers' cull, one atomicAdd per survivor into each chunk's first DrawCmd.
// They live here, not in the renderer, which only ever runs the stable cull.
#pragma once

#include "gpu/cull_pass.h"
#include "gpu/points.h"
#include "gpu/renderer.h"

namespace lookout::app {

enum class Baseline { NoCompact, Atomic };
const char* baselineName(Baseline b);  // "nocompact", "atomic"

class BaselineCull {
 public:
  // Binds to the points; make one again after their set().
  BaselineCull(const gpu::Context& ctx, const gpu::Points& points);
  // One frame of the baseline's cull; only the times of the result are filled.
  gpu::FrameResult run(Baseline baseline, const gpu::CullParams& params);

 private:
  // Resets each chunk's counter to {0, 1, 0, 0} before the atomic kernel counts into it.
  struct ResetCounters : gpu::Pass {
    const BaselineCull* b = nullptr;
    void record(VkCommandBuffer cmd) override;
    const char* label() const override { return "reset counters"; }
  };
  gpu::CullKernelCode code(Baseline baseline) const;

  const gpu::Context& ctx_;
  const gpu::Points& points_;
  gpu::Submitter submitter_;
  gpu::FrameClock clock_;
  gpu::Buffer params_;
  gpu::CullPass cull_;
  ResetCounters reset_;
};

}  // namespace lookout::app
