// The stable cull's two work splits, a segment per invocation (cull_points.comp, CPU devices)
// and a segment per subgroup (cull_points_subgroup.comp, GPUs): each against the CPU reference
// on the cases that break a compaction (sizes around a segment, planes, NaN, seams, strides),
// and each against the other, byte for byte. Whichever the device picks, both are tested here.
#include "cpu/cull.h"
#include "support/cull_check.h"
#include "support/gpu_fixture.h"
#include "support/test_data.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>

namespace lookout::gpu {
// gtest prints a parameter with this: the kernel's name rather than its bytes.
void PrintTo(CullKernel k, std::ostream* os) {
  *os << kernelName(k);
}
}  // namespace lookout::gpu

namespace lookout::test {
namespace {

class WorkSplit : public GpuTest, public ::testing::WithParamInterface<gpu::CullKernel> {
 protected:
  gpu::CullKernel kernel() const { return GetParam(); }
};

TEST_P(WorkSplit, SurvivorsMatchCpuForSizesAroundASegment) {
  const uint32_t sizes[] = {0,   1,   2,   7,    8,    9,    63,   64,   65,
                            127, 128, 129, 1000, 8191, 8192, 8193, 65537};
  for (uint32_t n : sizes) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const auto points = randomPoints(n, n + 3);
    expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(randomCamera(n + 3), 0.0f), kernel());
  }
}

TEST_P(WorkSplit, SurvivorsMatchCpuForSeedsTolerancesAndFrustumMode) {
  for (uint32_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed = " + std::to_string(seed));
    const auto points = randomPoints(20000 + seed * 53, seed * 31);
    const Camera cam = randomCamera(seed + 40);
    expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(cam, float(seed % 3)), kernel());
    const gpu::CullParams frustum =
        gpu::makeCullParams(cam, CullSettings{CullMode::Frustum, 0.1f, 12.0f, 1.0, 16.0 / 9.0});
    expectGpuMatchesCpu(ctx(), points, frustum, kernel());
  }
}

TEST_P(WorkSplit, EveryReasonIsCountedInItsOwnByte) {
  // A segment where every point is removed for one reason, for each reason in turn (128 of one
  // reason is the most a byte of the packed tally holds), then all kept and all four mixed.
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  const double fov = kPi / 2;
  const gpu::CullParams params =
      gpu::makeCullParams(cam, CullSettings{CullMode::Frustum, 0.0f, 100.0f, fov, 1.0});
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const glm::vec4 kinds[] = {
      {0, 0, 5, 1}, {nan, 0, 5, 1}, {0, 0, -5, 1}, {0, 0, 200, 1}, {9, 0, 5, 1}};
  std::vector<glm::vec4> points;
  for (const glm::vec4& k : kinds) points.insert(points.end(), gpu::kPointsPerSegment, k);
  for (uint32_t i = 0; i < 3 * gpu::kPointsPerSegment; ++i) points.push_back(kinds[i % 5]);
  gpu::Renderer renderer(ctx());
  gpu::Points uploaded(ctx());
  uploaded.set(points);
  expectGpuMatchesCpu(renderer, uploaded, points, params, kernel());
  const CullStats s = renderer.run({.points = &uploaded, .cull = params, .kernel = kernel()}).stats;
  const uint64_t mixed = 3 * gpu::kPointsPerSegment;
  EXPECT_EQ(s.kept, gpu::kPointsPerSegment + (mixed + 4) / 5);
  EXPECT_EQ(s.nonFinite, gpu::kPointsPerSegment + (mixed + 3) / 5);
  EXPECT_EQ(s.behind, gpu::kPointsPerSegment + (mixed + 2) / 5);
  EXPECT_EQ(s.beyondFar, gpu::kPointsPerSegment + (mixed + 1) / 5);
  EXPECT_EQ(s.outsideSides, gpu::kPointsPerSegment + mixed / 5);
}

TEST_P(WorkSplit, PointsOnThePlaneAndNonFinitePoints) {
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float t = 2.5f, above = std::nextafter(t, inf), below = std::nextafter(t, -inf);
  std::vector<glm::vec4> points;
  for (int i = 0; i < 100; ++i) {
    points.push_back({float(i), 0, t, 1});
    points.push_back({0, float(i), above, 1});
    points.push_back({0, 0, below, 1});
    points.push_back({0, 0, i % 2 ? inf : nan, 1});
  }
  const gpu::CullOutput out =
      expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(cam, t), kernel());
  EXPECT_EQ(out.indices.size(), 100u);
}

TEST_P(WorkSplit, ChunkSeamsAndGridStridesAtLoweredLimits) {
  // Bindings of 300 quanta and one workgroup per dispatch: a seam every 300 segments, and the
  // shader's stride loop taken in every chunk (a workgroup covers 64 segments in one split and
  // 64 / subgroupSize in the other, so each chunk here needs several passes).
  const auto points = randomPoints(1000 * gpu::kPointsPerSegment + 517, 77);
  gpu::CullLimits small = gpu::cullLimitsOf(ctx());
  small.maxBindingBytes = 300 * gpu::chunkQuantum(small) * sizeof(glm::vec4);
  small.maxGroups = 1;
  const std::vector<gpu::Chunk> chunks = expectChunkedMatchesWhole(
      ctx(), points, gpu::makeCullParams(randomCamera(77), 0.25f), small, kernel());
  ASSERT_GE(chunks.size(), 2u);
  EXPECT_GT(chunks.front().segments, 2 * gpu::kCullWorkgroupSize);
}

INSTANTIATE_TEST_SUITE_P(Kernels, WorkSplit,
                         ::testing::Values(gpu::CullKernel::StableLanes,
                                           gpu::CullKernel::StableSubgroups),
                         [](const auto& p) { return std::string(gpu::kernelName(p.param)); });

using WorkSplits = GpuTest;

TEST_F(WorkSplits, BothWriteTheSameSurvivorsCommandsAndStats) {
  const auto points = randomPoints(300000 + 77, 2026);
  const gpu::CullParams params = gpu::makeCullParams(
      randomCamera(2026), CullSettings{CullMode::Frustum, 0.1f, 15.0f, 1.2, 4.0 / 3.0});
  gpu::Renderer renderer(ctx());
  gpu::Points uploaded(ctx());
  uploaded.set(points);
  gpu::CullOutput lanes, subgroups;
  const CullStats a = renderer
                          .run({.points = &uploaded,
                                .cull = params,
                                .kernel = gpu::CullKernel::StableLanes,
                                .survivors = &lanes})
                          .stats;
  const CullStats b = renderer
                          .run({.points = &uploaded,
                                .cull = params,
                                .kernel = gpu::CullKernel::StableSubgroups,
                                .survivors = &subgroups})
                          .stats;
  EXPECT_EQ(a, b);
  ASSERT_EQ(lanes.indices, subgroups.indices);
  ASSERT_EQ(lanes.drawCmds.size(), subgroups.drawCmds.size());
  EXPECT_EQ(0, std::memcmp(lanes.drawCmds.data(), subgroups.drawCmds.data(),
                           lanes.drawCmds.size() * sizeof(gpu::DrawCmd)));
  EXPECT_EQ(0, std::memcmp(lanes.survivors.data(), subgroups.survivors.data(),
                           lanes.survivors.size() * sizeof(glm::vec4)));
}

TEST_F(WorkSplits, TheDevicePicksBySortOfDevice) {
  const bool cpu = ctx().properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  EXPECT_EQ(gpu::stableKernelFor(ctx()),
            cpu ? gpu::CullKernel::StableLanes : gpu::CullKernel::StableSubgroups);
}

}  // namespace
}  // namespace lookout::test
