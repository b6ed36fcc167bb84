// Points with their own colours: both rasterizers write each point's sRGB bytes as they are
// (alpha aside: points are opaque), the compute rasterizer's words equal the CPU reference's
// with the colour as payload, and chunk seams do not shift a colour onto another point.
#include "cpu/raster.h"
#include "gpu/compute_raster.h"
#include "gpu/renderer.h"
#include "support/gpu_fixture.h"
#include "support/test_views.h"
#include "vk/srgb.h"

#include <cstring>
#include <random>
#include <set>

namespace lookout::test {
namespace {

using PointColors = GpuTest;

struct Cloud {
  std::vector<glm::vec4> points;
  std::vector<uint32_t> colors;
};

// n points in a ball ahead of the camera, some behind it (culled: their colours must not show),
// each with a random colour and a random alpha.
Cloud cloudAhead(const Camera& cam, size_t n, uint32_t seed, double spread) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const glm::dvec3 centre = cam.eye + 4.0 * out(cam.R);
  Cloud c;
  for (size_t i = 0; i < n; ++i) {
    const double behind = i % 5 == 0 ? -8.0 : 0.0;
    const glm::dvec3 q = centre + behind * out(cam.R) + spread * glm::dvec3(u(rng), u(rng), u(rng));
    c.points.push_back(glm::vec4(glm::vec3(q), 1.0f));
    c.colors.push_back(uint32_t(rng()));
  }
  return c;
}

std::vector<uint32_t> pixelWords(std::span<const uint8_t> rgba) {
  std::vector<uint32_t> w(rgba.size() / 4);
  std::memcpy(w.data(), rgba.data(), rgba.size());
  return w;
}

// The words of a frame against the CPU reference, with the colours as payloads.
void expectColourWordsMatchReference(gpu::Context& ctx, gpu::RasterKind kind, const Cloud& c,
                                     const gpu::ViewSettings& v, const gpu::CullLimits* limits) {
  gpu::Renderer renderer(ctx);
  gpu::Points points(ctx);
  if (limits) points.setLimits(*limits);
  points.set(c.points);
  points.setColors(c.colors);
  const gpu::CullParams params = gpu::makeCullParams(articleCamera(), 0.0f);
  renderer.run({.points = &points, .cull = params, .view = v, .raster = kind, .rasterWords = true});
  const std::vector<glm::uvec2> gpuWords(renderer.rasterWords().begin(),
                                         renderer.rasterWords().end());
  gpu::CullOutput out;
  renderer.run({.points = &points, .cull = params, .survivors = &out});
  cpu::RasterInput in = referenceInput(ctx, out, v);
  in.colors = c.colors;
  in.survivorIndices = out.indices;
  const std::vector<glm::uvec2> cpuWords = cpu::rasterize(in);
  ASSERT_EQ(gpuWords.size(), cpuWords.size());
  size_t differ = 0, lit = 0;
  for (size_t i = 0; i < cpuWords.size(); ++i) {
    differ += cpuWords[i] != gpuWords[i];
    lit += cpuWords[i].y != gpu::kRasterEmpty;
  }
  EXPECT_EQ(differ, 0u) << "of " << cpuWords.size() << " pixels";
  EXPECT_GT(lit, 100u);
  // The image holds exactly the winning words' colours, and the background elsewhere.
  const std::vector<uint32_t> image = pixelWords(renderer.pixels());
  const uint32_t background = gpu::packSrgb(v.background);
  for (size_t i = 0; i < cpuWords.size(); ++i)
    ASSERT_EQ(image[i], cpuWords[i].y != gpu::kRasterEmpty ? cpuWords[i].x : background)
        << "pixel " << i % v.width << "," << i / v.width;
}

TEST_F(PointColors, ComputeWordsCarryTheColoursTheCpuReferencePicks) {
  const Cloud c = cloudAhead(articleCamera(), 6000, 11, 1.0);
  const gpu::ViewSettings v = rasterView(120, 80, 3.0f);
  if (ctx().features.int64Atomics)
    expectColourWordsMatchReference(ctx(), gpu::RasterKind::Compute, c, v, nullptr);
  expectColourWordsMatchReference(ctx(), gpu::RasterKind::Compute32, c, v, nullptr);
}

TEST_F(PointColors, ColoursStayWithTheirPointsAcrossChunkSeams) {
  const Cloud c = cloudAhead(articleCamera(), 9000, 12, 1.5);
  gpu::CullLimits small = gpu::cullLimitsOf(ctx());
  small.maxBindingBytes = 3 * 128 * sizeof(glm::vec4);  // a seam every 3 segments
  small.maxGroups = 2;
  const gpu::ViewSettings v = rasterView(100, 70, 2.0f);
  expectColourWordsMatchReference(ctx(), gpu::RasterKind::Compute32, c, v, &small);
  if (ctx().features.int64Atomics)
    expectColourWordsMatchReference(ctx(), gpu::RasterKind::Compute, c, v, &small);
}

// A sparse one-pixel cloud: every lit pixel of either rasterizer is one point's colour, exact in
// R, G and B, alpha 255, and the two rasterizers light the same pixels with the same bytes.
TEST_F(PointColors, BothRasterizersWriteTheFilesBytesUnchanged) {
  const Cloud c = cloudAhead(articleCamera(), 800, 13, 2.5);
  const gpu::ViewSettings v = rasterView(211, 127, 1.0f);
  std::set<uint32_t> opaque;
  for (size_t i = 0; i < c.colors.size(); ++i)
    if (i % 5 != 0) opaque.insert(c.colors[i] | 0xFF000000u);  // the ones in front
  gpu::CullLimits small = gpu::cullLimitsOf(ctx());
  small.maxBindingBytes = 2 * 128 * sizeof(glm::vec4);  // the pipeline's per-chunk sets too
  gpu::Renderer renderer(ctx());
  gpu::Points points(ctx());
  points.setLimits(small);
  points.set(c.points);
  points.setColors(c.colors);
  ASSERT_GT(points.chunks().size(), 2u);
  const gpu::CullParams params = gpu::makeCullParams(articleCamera(), 0.0f);
  std::vector<uint32_t> images[2];
  for (int k = 0; k < 2; ++k) {
    renderer.run({.points = &points,
                  .cull = params,
                  .view = v,
                  .raster = k == 0 ? gpu::RasterKind::Pipeline : gpu::RasterKind::Auto});
    images[k] = pixelWords(renderer.pixels());
    const uint32_t background = images[k][0];
    size_t lit = 0;
    for (uint32_t w : images[k]) {
      if (w == background) continue;
      ++lit;
      ASSERT_TRUE(opaque.count(w))
          << renderer.rasterName() << ": 0x" << std::hex << w << " is no point's colour";
    }
    EXPECT_GT(lit, 300u) << renderer.rasterName();
  }
  size_t differ = 0;
  for (size_t i = 0; i < images[0].size(); ++i) differ += images[0][i] != images[1][i];
  EXPECT_EQ(differ, 0u);
}

TEST_F(PointColors, ColoursForAnotherCountAreRefusedAndNewPointsDropThem) {
  gpu::Renderer renderer(ctx());
  gpu::Points points(ctx());
  points.set(std::vector<glm::vec4>(10, glm::vec4(0, 0, 5, 1)));
  EXPECT_THROW(points.setColors(std::vector<uint32_t>(9, 0xff0000ffu)), std::invalid_argument);
  points.setColors(std::vector<uint32_t>(10, 0xff0000ffu));
  points.set(std::vector<glm::vec4>(4, glm::vec4(0, 0, 5, 1)));  // colours dropped
  EXPECT_FALSE(points.hasColors());
  EXPECT_NO_THROW(renderer.run({.points = &points,
                                .cull = gpu::makeCullParams(articleCamera(), 0.0f),
                                .view = rasterView(8, 8, 1.0f)}));
}

}  // namespace
}  // namespace lookout::test
