#include "app/bench/bench_kernels.h"

#include "vk/embedded_shaders.h"

#include <cstring>

namespace lookout::app {

const char* baselineName(Baseline b) {
  return b == Baseline::NoCompact ? "nocompact" : "atomic";
}

BaselineCull::BaselineCull(const gpu::Context& ctx, const gpu::Points& points)
    : ctx_(ctx), points_(points), submitter_(ctx), clock_(ctx), cull_(ctx) {
  params_ = gpu::Buffer(ctx, sizeof(gpu::CullParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                        gpu::MemoryUse::Upload);
  cull_.bind(points.cullBindings(params_), points.chunks(), points.maxGroups());
  reset_.b = this;
}

gpu::CullKernelCode BaselineCull::code(Baseline baseline) const {
  if (baseline == Baseline::Atomic)
    return {"atomic", gpu::spirv::cullPointsAtomicComp(), gpu::WorkSplit::PointPerInvocation, {}};
  // The ceiling takes the work split of the device's stable kernel (its constant_id 0).
  const bool lanes = gpu::stableKernelFor(ctx_) == gpu::CullKernel::StableLanes;
  return {"nocompact", gpu::spirv::cullPointsNocompactComp(),
          lanes ? gpu::WorkSplit::SegmentPerInvocation : gpu::WorkSplit::PointPerInvocation, lanes};
}

void BaselineCull::ResetCounters::record(VkCommandBuffer cmd) {
  const gpu::Buffer& drawCmds = b->points_.drawCmds();
  // The previous frame's atomics and readback copy of the counters -> these writes (named
  // stages, not ALL_COMMANDS: best practices).
  gpu::memoryBarrier(cmd,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  for (const gpu::Chunk& c : b->points_.chunks()) {
    const gpu::DrawCmd zero = {0, 1, 0, 0};
    vkCmdUpdateBuffer(cmd, drawCmds.handle, VkDeviceSize(c.firstSegment) * sizeof(gpu::DrawCmd),
                      sizeof(zero), &zero);
  }
  // The counter resets (transfer write) -> the shader's atomics (read and write).
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

gpu::FrameResult BaselineCull::run(Baseline baseline, const gpu::CullParams& params) {
  // The previous frame has finished (its fence was waited for): the uniform can be rewritten.
  std::memcpy(params_.mapped, &params, sizeof(params));
  cull_.setKernel(code(baseline), params.cullMode, false);
  const gpu::Frame frame = {clock_.start(),
                            baseline == Baseline::Atomic && points_.count() > 0 ? &reset_ : nullptr,
                            &cull_,
                            clock_.afterCull(),
                            clock_.afterDraw(),
                            clock_.afterCopies()};
  gpu::FrameResult result;
  result.submitToFenceMs = frame.run(submitter_);
  result.gpu = clock_.times();
  result.chunks = uint32_t(points_.chunks().size());
  return result;
}

}  // namespace lookout::app
