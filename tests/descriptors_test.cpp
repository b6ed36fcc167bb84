// The two ways a pipeline gets its buffers (vk/descriptors.h): pushed where the device has
// VK_KHR_push_descriptor, else sets written per recording. Both must give the same bytes; the
// fallback runs here on a second context made without push descriptors.
#include "vk/descriptors.h"
#include "gpu/renderer.h"
#include "support/gpu_fixture.h"
#include "support/test_views.h"

#include <algorithm>
#include <random>
#include <vector>

namespace lookout::test {
namespace {

using Descriptors = GpuTest;

std::vector<glm::vec4> cloud(size_t n) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  std::vector<glm::vec4> points(n);
  for (glm::vec4& p : points) p = glm::vec4(-2 + u(rng), u(rng), 2 + u(rng), 1.0f);
  return points;
}

struct Frame {
  std::vector<uint8_t> pixels;
  std::vector<uint32_t> depth, indices;
};

// Two frames of each rasterizer with chunk seams every 2 segments, depth and indices read back:
// every per-chunk binding of the cull, both rasterizers and the index pass, across recordings.
std::vector<Frame> render(const gpu::Context& ctx) {
  gpu::Renderer r(ctx);
  gpu::Points points(ctx);
  gpu::CullLimits small = gpu::cullLimitsOf(ctx);
  small.maxBindingBytes = 2 * gpu::kPointsPerSegment * sizeof(glm::vec4);
  points.setLimits(small);
  points.set(cloud(1500));
  std::vector<Frame> frames;
  Camera cam = articleCamera();
  for (const gpu::RasterKind kind :
       {gpu::RasterKind::Pipeline, gpu::RasterKind::Compute, gpu::RasterKind::Compute32}) {
    for (int f = 0; f < 2; ++f) {
      yaw(cam, 0.05);
      r.run({.points = &points,
             .cull = gpu::makeCullParams(cam, 0.0f),
             .view = rasterView(48, 32, 2.0f),
             .raster = kind,
             .readback = {true, true}});
      frames.push_back({{r.pixels().begin(), r.pixels().end()},
                        {r.depthTexels().begin(), r.depthTexels().end()},
                        {r.pixelIndices().begin(), r.pixelIndices().end()}});
    }
  }
  return frames;
}

TEST_F(Descriptors, LavapipePushesThem) {
  // lavapipe advertises VK_KHR_push_descriptor: the default path is the pushed one.
  ASSERT_TRUE(ctx().features.pushDescriptors);
  EXPECT_GE(ctx().maxPushDescriptors, 32u);  // the spec's minimum
  const gpu::PipelineBindings b(ctx(), VK_PIPELINE_BIND_POINT_COMPUTE, VK_SHADER_STAGE_COMPUTE_BIT,
                                {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}}, 0);
  EXPECT_TRUE(b.pushes());
}

TEST_F(Descriptors, TheSetFallbackDrawsTheSameBytes) {
  gpu::ContextOptions options = gpu::contextOptionsFromEnvironment();
  options.validation = true;
  options.pushDescriptors = false;
  std::vector<Frame> fallback;
  {
    const gpu::Context sets(options);
    ASSERT_FALSE(sets.features.pushDescriptors);
    fallback = render(sets);
    EXPECT_EQ(sets.validationMessages(), 0u);
  }
  const std::vector<Frame> pushed = render(ctx());
  ASSERT_EQ(pushed.size(), fallback.size());
  for (size_t i = 0; i < pushed.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    EXPECT_EQ(pushed[i].pixels, fallback[i].pixels);
    EXPECT_EQ(pushed[i].depth, fallback[i].depth);
    EXPECT_EQ(pushed[i].indices, fallback[i].indices);
    // Something was drawn: a frame of the background only would match trivially.
    EXPECT_NE(std::count(pushed[i].indices.begin(), pushed[i].indices.end(), gpu::kRasterEmpty),
              ptrdiff_t(pushed[i].indices.size()));
  }
}

}  // namespace
}  // namespace lookout::test
