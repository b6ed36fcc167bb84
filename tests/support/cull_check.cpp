#include "support/cull_check.h"

#include "cpu/cull.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace lookout::test {

gpu::CullOutput expectGpuMatchesCpu(gpu::Renderer& renderer, const gpu::Points& uploaded,
                                    const std::vector<glm::vec4>& points,
                                    const gpu::CullParams& params, gpu::CullKernel kernel) {
  gpu::CullOutput gpu;
  const gpu::FrameResult frame =
      renderer.run({.points = &uploaded, .cull = params, .kernel = kernel, .survivors = &gpu});
  const cpu::CullResult ref = cpu::cullPoints(points, params);

  EXPECT_EQ(frame.stats, ref.stats) << gpu::kernelName(kernel);
  EXPECT_EQ(gpu.indices, ref.keptIndices)
      << gpu::kernelName(kernel) << ": the GPU kept other points or another order";
  // Every segment has its own command: firstVertex at its start, at most a segment's points.
  EXPECT_EQ(gpu.drawCmds.size(),
            (points.size() + gpu::kPointsPerSegment - 1) / gpu::kPointsPerSegment);
  for (size_t i = 0; i < gpu.drawCmds.size(); ++i) {
    const gpu::DrawCmd& c = gpu.drawCmds[i];
    EXPECT_EQ(c.firstVertex, i * gpu::kPointsPerSegment);
    EXPECT_EQ(c.instanceCount, 1u);
    EXPECT_EQ(c.firstInstance, 0u);
    EXPECT_LE(c.vertexCount, gpu::kPointsPerSegment);
  }
  if (gpu.indices != ref.keptIndices) return gpu;
  // Values: the same float inputs; the GPU may fuse Tr*p's multiply-adds, so allow a few ulps of
  // the largest term (|Tr| <= 1 per entry, |p| <= 20 + |eye|).
  float worst = 0;
  for (size_t i = 0; i < gpu.survivors.size(); ++i)
    for (int c = 0; c < 4; ++c)
      worst = std::max(worst, std::abs(gpu.survivors[i][c] - ref.survivors[i][c]));
  EXPECT_LE(worst, 1e-5f * 64.0f) << "largest |GPU - CPU| of a survivor coordinate";
  return gpu;
}

gpu::CullOutput expectGpuMatchesCpu(gpu::Context& ctx, const std::vector<glm::vec4>& points,
                                    const gpu::CullParams& params, gpu::CullKernel kernel) {
  gpu::Renderer renderer(ctx);
  gpu::Points uploaded(ctx);
  uploaded.set(points);
  return expectGpuMatchesCpu(renderer, uploaded, points, params, kernel);
}

std::vector<gpu::Chunk> expectChunkedMatchesWhole(gpu::Context& ctx,
                                                  const std::vector<glm::vec4>& points,
                                                  const gpu::CullParams& params,
                                                  const gpu::CullLimits& limits,
                                                  gpu::CullKernel kernel) {
  gpu::CullOutput whole;
  {
    gpu::Renderer renderer(ctx);
    gpu::Points uploaded(ctx);
    uploaded.set(points);
    renderer.run({.points = &uploaded, .cull = params, .kernel = kernel, .survivors = &whole});
  }
  gpu::Renderer renderer(ctx);
  gpu::Points uploaded(ctx);
  uploaded.setLimits(limits);
  uploaded.set(points);
  const gpu::CullOutput chunked = expectGpuMatchesCpu(renderer, uploaded, points, params, kernel);
  EXPECT_EQ(chunked.indices, whole.indices);
  EXPECT_EQ(chunked.survivors.size(), whole.survivors.size());
  if (chunked.survivors.size() == whole.survivors.size()) {
    EXPECT_EQ(0, std::memcmp(chunked.survivors.data(), whole.survivors.data(),
                             whole.survivors.size() * sizeof(glm::vec4)));
  }
  return uploaded.chunks();
}

}  // namespace lookout::test
