// The GPU cull (cull_points.comp) against the CPU reference (host/cpu), under validation.
#include "cpu/cull.h"
#include "gpu/check.h"
#include "gpu/point_renderer.h"
#include "gpu_fixture.h"
#include "test_data.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>

namespace lookout::test {
namespace {

using GpuCull = GpuTest;

// Survivors of the GPU, reordered by input index (the atomic append order is arbitrary).
struct Survivors {
  std::vector<uint32_t> index;
  std::vector<glm::vec4> view;
};

Survivors sortedByIndex(std::vector<glm::vec4> view, std::vector<uint32_t> index) {
  std::vector<size_t> order(index.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return index[a] < index[b]; });
  Survivors s;
  for (size_t i : order) {
    s.index.push_back(index[i]);
    s.view.push_back(view[i]);
  }
  return s;
}

// Runs the GPU cull and the CPU reference on the same points and parameters and checks that they
// keep exactly the same points, count them the same, and transform them alike.
gpu::FrameResult expectGpuMatchesCpu(gpu::Context& ctx, const std::vector<glm::vec4>& points,
                                     const gpu::CullParams& params) {
  gpu::PointRenderer renderer(ctx);
  renderer.setPoints(points);
  std::vector<glm::vec4> view;
  std::vector<uint32_t> index;
  const gpu::FrameResult frame = renderer.cull(params, &view, &index);
  const cpu::CullResult ref = cpu::cullPoints(points, params);

  EXPECT_EQ(frame.drawCmd.vertexCount, ref.stats.kept);
  EXPECT_EQ(frame.drawCmd.instanceCount, 1u);
  EXPECT_EQ(frame.drawCmd.firstVertex, 0u);
  EXPECT_EQ(frame.drawCmd.firstInstance, 0u);
  EXPECT_EQ(frame.stats.pointsIn, ref.stats.pointsIn);
  EXPECT_EQ(frame.stats.kept, ref.stats.kept);
  EXPECT_EQ(frame.stats.culled, ref.stats.culled);
  EXPECT_EQ(frame.stats.nonFinite, ref.stats.nonFinite);

  const Survivors gpu = sortedByIndex(view, index);
  EXPECT_EQ(gpu.index, ref.keptIndices) << "the GPU kept a different set of points";
  if (gpu.index != ref.keptIndices) return frame;
  // Values: the same float inputs; the GPU may fuse Tr*p's multiply-adds, so allow a few ulps of
  // the largest term (|Tr| <= 1 per entry, |p| <= 20 + |eye|).
  float worst = 0;
  for (size_t i = 0; i < gpu.view.size(); ++i)
    for (int c = 0; c < 4; ++c)
      worst = std::max(worst, std::abs(gpu.view[i][c] - ref.survivors[i][c]));
  EXPECT_LE(worst, 1e-5f * 64.0f) << "largest |GPU - CPU| of a survivor coordinate";
  return frame;
}

TEST_F(GpuCull, ValidationIsOnAndReportsAnInvalidCall) {
  ASSERT_TRUE(ctx().validationEnabled());
  // A zero-size buffer breaks VUID-VkBufferCreateInfo-size-00912: the layer must say so.
  VkBufferCreateInfo info = {VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 0;
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  const uint32_t before = ctx().validationMessages();
  vkCreateBuffer(ctx().device, &info, nullptr, &buffer);
  if (buffer) vkDestroyBuffer(ctx().device, buffer, nullptr);
  const uint32_t after = ctx().validationMessages();
  ASSERT_GT(after, before) << "the validation layer did not report a zero-size buffer";
  bool named = false;
  for (const auto& m : ctx().validationLog()) named |= m.find("00912") != std::string::npos;
  EXPECT_TRUE(named) << "expected VUID-VkBufferCreateInfo-size-00912 among the messages";
  allowedMessages = after;
}

TEST_F(GpuCull, RunsOnTheExpectedDevice) {
  const char* expected = LOOKOUT_TEST_DEVICE;
  EXPECT_NE(ctx().info().name.find(expected), std::string::npos)
      << "device is '" << ctx().info().name << "', expected one containing '" << expected << "'";
}

TEST_F(GpuCull, ZeroPointsKeepNothing) {
  const gpu::CullParams params = gpu::makeCullParams(randomCamera(1), 0.0f, 0);
  const gpu::FrameResult f = expectGpuMatchesCpu(ctx(), {}, params);
  EXPECT_EQ(f.drawCmd.vertexCount, 0u);
  EXPECT_EQ(f.stats.pointsIn, 0u);
}

TEST_F(GpuCull, SurvivorsMatchCpuForSizesAroundTheWorkgroup) {
  // 0 is above; these straddle the workgroup size (64) and its multiples.
  const uint32_t sizes[] = {1, 2, 63, 64, 65, 127, 128, 129, 1000, 4095, 4096, 4097, 65537};
  for (uint32_t n : sizes) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const auto points = randomPoints(n, n);
    expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(randomCamera(n), 0.0f, n));
  }
}

TEST_F(GpuCull, SurvivorsMatchCpuForManySeedsAndTolerances) {
  for (uint32_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed = " + std::to_string(seed));
    const uint32_t n = 20000 + seed * 37;
    const auto points = randomPoints(n, seed * 101);
    const float t = float(seed % 4) * 1.5f;  // 0, the article's test, and near distances
    expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(randomCamera(seed), t, n));
  }
}

TEST_F(GpuCull, AllBehindAreCulled) {
  // The camera at the origin looking down +z; every point has z < 0.
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  auto points = randomPoints(5000, 7);
  for (auto& p : points) p.z = -std::abs(p.z) - 0.001f;
  const auto f = expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(cam, 0.0f, 5000));
  EXPECT_EQ(f.stats.kept, 0u);
  EXPECT_EQ(f.stats.culled, 5000u);
}

TEST_F(GpuCull, NoneInFrontAreCulled) {
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  auto points = randomPoints(5000, 8);
  for (auto& p : points) p.z = std::abs(p.z) + 0.001f;
  const auto f = expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(cam, 0.0f, 5000));
  EXPECT_EQ(f.stats.kept, 5000u);
  EXPECT_EQ(f.stats.culled, 0u);
}

TEST_F(GpuCull, PointsExactlyOnThePlaneAreCulled) {
  // d == t is culled (keep iff d > t); the next float above t is kept.
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  for (float t : {0.0f, 2.5f}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const float inf = std::numeric_limits<float>::infinity();
    const float above = std::nextafter(t, inf), below = std::nextafter(t, -inf);
    std::vector<glm::vec4> points = {
        {1, 2, t, 1}, {-3, 0.5f, above, 1}, {0, 0, below, 1}, {5, 5, t, 1}, {0, 0, above, 1}};
    const auto f = expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(cam, t, 5));
    EXPECT_EQ(f.stats.kept, 2u);
  }
}

TEST_F(GpuCull, NonFinitePointsAreCulledAndCounted) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  std::vector<glm::vec4> points = {{0, 0, 5, 1},   {nan, 0, 5, 1}, {0, nan, 5, 1},  {0, 0, nan, 1},
                                   {0, 0, inf, 1}, {inf, 0, 5, 1}, {0, -inf, 5, 1}, {1, 1, 1, 1}};
  const auto f = expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(cam, 0.0f, 8));
  EXPECT_EQ(f.stats.kept, 2u);
  EXPECT_EQ(f.stats.nonFinite, 6u);
}

TEST_F(GpuCull, MorePointsThanOneDispatchOfGroups) {
  // Beyond maxComputeWorkGroupCount[0] * 64 points the shader's grid-stride loop must cover the
  // rest; the limit is read off the device, so this test sizes itself by it.
  const uint64_t perDispatch = uint64_t(ctx().properties.limits.maxComputeWorkGroupCount[0]) * 64u;
  const uint64_t fit = ctx().properties.limits.maxStorageBufferRange / 16;
  const uint64_t n = perDispatch + 1000;
  if (n > fit) GTEST_FAIL() << "device binding too small for this test: " << fit;
  const auto points = randomPoints(n, 99);
  expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(randomCamera(99), 0.0f, uint32_t(n)));
}

TEST_F(GpuCull, TooManyPointsForOneBindingIsAClearError) {
  const uint64_t fit = ctx().properties.limits.maxStorageBufferRange / 16;
  if (fit > (uint64_t(1) << 26)) GTEST_SKIP() << "binding range too large to exceed here";
  std::vector<glm::vec4> points(fit + 1, glm::vec4(0, 0, 1, 1));
  gpu::PointRenderer renderer(ctx());
  try {
    renderer.setPoints(points);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("exceed one storage binding"), std::string::npos)
        << e.what();
  }
}

TEST_F(GpuCull, RepeatedFramesGiveTheSameCount) {
  // Reusing the renderer (counters reset each frame) must not accumulate.
  const auto points = randomPoints(30000, 5);
  gpu::PointRenderer renderer(ctx());
  renderer.setPoints(points);
  const gpu::CullParams params = gpu::makeCullParams(randomCamera(5), 0.0f, 30000);
  const uint32_t expected = cpu::cullPoints(points, params).stats.kept;
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(renderer.cull(params, nullptr, nullptr).stats.kept, expected);
}

}  // namespace
}  // namespace lookout::test
