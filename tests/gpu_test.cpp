// The GPU cull, the device's stable kernel, against the CPU reference (host/cpu), under
// validation. work_split_test.cpp runs both stable kernels through the same cases.
#include "cpu/cull.h"
#include "gpu/renderer.h"
#include "support/cull_check.h"
#include "support/gpu_fixture.h"
#include "support/test_data.h"
#include "vk/check.h"
#include "vk/pipeline_cache.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>

namespace lookout::test {
namespace {

using GpuCull = GpuTest;

CullStats statsOf(gpu::Context& ctx, const std::vector<glm::vec4>& points,
                  const gpu::CullParams& params) {
  gpu::Renderer renderer(ctx);
  gpu::Points uploaded(ctx);
  uploaded.set(points);
  return renderer.run({.points = &uploaded, .cull = params}).stats;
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
  const gpu::CullParams params = gpu::makeCullParams(randomCamera(1), 0.0f);
  const gpu::CullOutput out = expectGpuMatchesCpu(ctx(), {}, params);
  EXPECT_TRUE(out.survivors.empty());
  EXPECT_TRUE(out.drawCmds.empty());
}

TEST_F(GpuCull, SurvivorsMatchCpuForSizesAroundTheWorkgroup) {
  // 0 is above; these straddle the workgroup size (64) and its multiples.
  const uint32_t sizes[] = {1, 2, 63, 64, 65, 127, 128, 129, 1000, 4095, 4096, 4097, 65537};
  for (uint32_t n : sizes) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const auto points = randomPoints(n, n);
    expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(randomCamera(n), 0.0f));
  }
}

TEST_F(GpuCull, SurvivorsMatchCpuForManySeedsAndTolerances) {
  for (uint32_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed = " + std::to_string(seed));
    const uint32_t n = 20000 + seed * 37;
    const auto points = randomPoints(n, seed * 101);
    const float t = float(seed % 4) * 1.5f;  // 0, the article's test, and near distances
    expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(randomCamera(seed), t));
  }
}

TEST_F(GpuCull, AllBehindAreCulled) {
  // The camera at the origin looking down +z; every point has z < 0.
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  auto points = randomPoints(5000, 7);
  for (auto& p : points) p.z = -std::abs(p.z) - 0.001f;
  const CullStats s = statsOf(ctx(), points, gpu::makeCullParams(cam, 0.0f));
  expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(cam, 0.0f));
  EXPECT_EQ(s.kept, 0u);
  EXPECT_EQ(s.behind, 5000u);
}

TEST_F(GpuCull, NoneInFrontAreCulled) {
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  auto points = randomPoints(5000, 8);
  for (auto& p : points) p.z = std::abs(p.z) + 0.001f;
  const gpu::CullOutput out = expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(cam, 0.0f));
  EXPECT_EQ(out.survivors.size(), 5000u);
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
    const gpu::CullOutput out = expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(cam, t));
    EXPECT_EQ(out.indices, std::vector<uint32_t>({1, 4}));
  }
}

TEST_F(GpuCull, NonFinitePointsAreCulledAndCounted) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  std::vector<glm::vec4> points = {{0, 0, 5, 1},   {nan, 0, 5, 1}, {0, nan, 5, 1},  {0, 0, nan, 1},
                                   {0, 0, inf, 1}, {inf, 0, 5, 1}, {0, -inf, 5, 1}, {1, 1, 1, 1}};
  expectGpuMatchesCpu(ctx(), points, gpu::makeCullParams(cam, 0.0f));
  const CullStats s = statsOf(ctx(), points, gpu::makeCullParams(cam, 0.0f));
  EXPECT_EQ(s.kept, 2u);
  EXPECT_EQ(s.nonFinite, 6u);
}

TEST_F(GpuCull, ChunkSeamsAtLoweredLimitsKeepTheSameOutput) {
  // Bindings of 3 segments and dispatches of 2 groups: a chunk seam every 3 segments. The output
  // must not change at all.
  const auto points = randomPoints(10 * gpu::kPointsPerSegment + 517, 2024);
  gpu::CullLimits small = gpu::cullLimitsOf(ctx());
  small.maxBindingBytes = 3 * gpu::chunkQuantum(small) * sizeof(glm::vec4);
  small.maxGroups = 2;
  const std::vector<gpu::Chunk> chunks = expectChunkedMatchesWhole(
      ctx(), points, gpu::makeCullParams(randomCamera(2024), 0.5f), small);
  EXPECT_GT(chunks.size(), 3u);
}

TEST_F(GpuCull, MorePointsThanOneBindingAreChunkedByTheDeviceLimit) {
  // A real run past maxStorageBufferRange (128 MiB, 8.4M points on lavapipe), limits unlowered.
  const uint64_t fit = ctx().properties.limits.maxStorageBufferRange / sizeof(glm::vec4);
  const uint64_t n = fit + 12345;
  ASSERT_LT(n, uint64_t(1) << 27) << "device binding range too large for this machine's test";
  const auto points = randomPoints(n, 77);
  gpu::Renderer renderer(ctx());
  gpu::Points uploaded(ctx());
  uploaded.set(points);
  EXPECT_GE(uploaded.chunks().size(), 2u);
  expectGpuMatchesCpu(renderer, uploaded, points, gpu::makeCullParams(randomCamera(77), 0.0f));
}

TEST_F(GpuCull, MoreThanDeviceMemoryIsAClearErrorBeforeVulkan) {
  // A span that claims more points than the device can hold; Points::set must refuse it before
  // reading any of it (the data pointer is never dereferenced).
  // On a device with more than 64 GiB the 2^32-point limit is what refuses it, just as early.
  const uint64_t tooMany = ctx().largestDeviceLocalHeap / sizeof(glm::vec4) + 1;
  const char* expected = tooMany > UINT32_MAX ? "exceed 2^32" : "of device memory";
  glm::vec4 one(0, 0, 1, 1);
  std::span<const glm::vec4> fake(&one, size_t(tooMany));
  gpu::Points uploaded(ctx());
  try {
    uploaded.set(fake);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST_F(GpuCull, SameInputGivesTheSameBytesOnEveryRun) {
  const auto points = randomPoints(50000, 5);
  const gpu::CullParams params = gpu::makeCullParams(randomCamera(5), 0.0f);
  gpu::Renderer renderer(ctx());
  gpu::Points uploaded(ctx());
  uploaded.set(points);
  gpu::CullOutput a, b;
  renderer.run({.points = &uploaded, .cull = params, .survivors = &a});
  {
    gpu::Renderer other(ctx());  // a fresh renderer and points too
    gpu::Points again(ctx());
    again.set(points);
    other.run({.points = &again, .cull = params, .survivors = &b});
  }
  ASSERT_EQ(a.indices, b.indices);
  EXPECT_EQ(0, std::memcmp(a.survivors.data(), b.survivors.data(), a.survivors.size() * 16));
  EXPECT_EQ(0, std::memcmp(a.drawCmds.data(), b.drawCmds.data(), a.drawCmds.size() * 16));
}

TEST_F(GpuCull, RepeatedFramesGiveTheSameCount) {
  const auto points = randomPoints(30000, 5);
  gpu::Renderer renderer(ctx());
  gpu::Points uploaded(ctx());
  uploaded.set(points);
  const gpu::CullParams params = gpu::makeCullParams(randomCamera(5), 0.0f);
  const uint64_t expected = cpu::cullPoints(points, params).stats.kept;
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(renderer.run({.points = &uploaded, .cull = params}).stats.kept, expected);
}

TEST_F(GpuCull, FrustumModeMatchesCpuAndSaysWhy) {
  const auto points = randomPoints(40000, 31);
  const Camera cam = randomCamera(31);
  const gpu::CullParams params =
      gpu::makeCullParams(cam, CullSettings{CullMode::Frustum, 0.1f, 12.0f, 1.0, 16.0 / 9.0});
  expectGpuMatchesCpu(ctx(), points, params);
  const CullStats s = statsOf(ctx(), points, params);
  EXPECT_GT(s.behind, 0u);
  EXPECT_GT(s.beyondFar, 0u);
  EXPECT_GT(s.outsideSides, 0u);
  EXPECT_EQ(s.kept + s.behind + s.beyondFar + s.outsideSides + s.nonFinite, s.pointsIn);
  // Frustum mode keeps a subset of what behind mode keeps.
  EXPECT_LT(s.kept, statsOf(ctx(), points, gpu::makeCullParams(cam, 0.1f)).kept);
}

TEST_F(GpuCull, FrustumPlanesPassThroughTheImageEdges) {
  // Camera at the origin looking down +z with a 90 degree vertical field of view, aspect 1: the
  // side planes are x = +-z and y = +-z. A point on a plane is inside (>= 0), just outside is not.
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  const double fov = kPi / 2;
  const gpu::CullParams params =
      gpu::makeCullParams(cam, CullSettings{CullMode::Frustum, 0.0f, 100.0f, fov, 1.0});
  const float z = 4.0f, out = std::nextafter(4.0f, 5.0f);
  std::vector<glm::vec4> points = {{0, 0, z, 1},    {z, 0, z, 1},   {out, 0, z, 1}, {0, -z, z, 1},
                                   {0, -out, z, 1}, {0, 0, 100, 1}, {0, 0, 99, 1}};
  const gpu::CullOutput o = expectGpuMatchesCpu(ctx(), points, params);
  EXPECT_EQ(o.indices, std::vector<uint32_t>({0, 1, 3, 6}));
}

}  // namespace
}  // namespace lookout::test

namespace lookout::test {
namespace {

// A cache directory of the test's own: tests run in parallel, and one of them writes junk.
std::string privateCachePath(const std::string& name, const VkPhysicalDeviceProperties& device) {
  const std::string dir = std::string(LOOKOUT_TEST_OUT) + "/cache-" + name;
  std::filesystem::remove_all(dir);
  setenv("XDG_CACHE_HOME", dir.c_str(), 1);
  return gpu::pipelineCachePath(device);
}

gpu::ContextOptions validatedOptions() {
  gpu::ContextOptions o = gpu::contextOptionsFromEnvironment();
  o.validation = true;
  return o;
}

TEST_F(GpuCull, PipelineCacheIsSavedAndTrustedOnlyForThisDevice) {
  const std::string path = privateCachePath("saved", ctx().properties);
  ASSERT_FALSE(path.empty()) << "no cache path (XDG_CACHE_HOME is set by the test environment)";
  {
    gpu::Context first(validatedOptions());
    gpu::Renderer renderer(first);
    gpu::Points none(first);
    renderer.run({.points = &none, .cull = gpu::makeCullParams(randomCamera(1), 0.0f)});
    EXPECT_EQ(first.validationMessages(), 0u);
  }  // saved here
  std::vector<std::byte> data;
  {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (char c : bytes) data.push_back(std::byte(c));
  }
  ASSERT_TRUE(gpu::pipelineCacheMatches(data, ctx().properties));
  {
    gpu::Context second(validatedOptions());
    EXPECT_EQ(second.pipelineCacheBytesLoaded, data.size());
  }
  // Another device's header (one byte of the UUID changed) is not trusted.
  VkPhysicalDeviceProperties other = ctx().properties;
  other.pipelineCacheUUID[0] ^= 1;
  EXPECT_FALSE(gpu::pipelineCacheMatches(data, other));
}

TEST_F(GpuCull, CorruptPipelineCacheIsIgnored) {
  const std::string path = privateCachePath("corrupt", ctx().properties);
  ASSERT_FALSE(path.empty());
  for (const std::string& junk :
       {std::string("not a cache"), std::string(64, '\xff'), std::string()}) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << junk;
    gpu::Context fresh(validatedOptions());
    EXPECT_EQ(fresh.pipelineCacheBytesLoaded, 0u);
    gpu::Renderer renderer(fresh);  // pipelines still build
    gpu::Points none(fresh);
    EXPECT_EQ(renderer.run({.points = &none, .cull = gpu::makeCullParams(randomCamera(2), 0.0f)})
                  .stats.pointsIn,
              0u);
    EXPECT_EQ(fresh.validationMessages(), 0u);
  }
}

}  // namespace
}  // namespace lookout::test
