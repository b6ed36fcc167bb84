// A file streamed chunk by chunk into one image: each chunk a setPoints and a render drawn over
// the last frame. The image equals the one of all the points at once, for both rasterizers (the
// compute words exactly: their tie rule does not depend on the order points come in).
#include "gpu/renderer.h"
#include "support/gpu_fixture.h"
#include "support/test_views.h"

#include <random>

namespace lookout::test {
namespace {

using DrawOverLast = GpuTest;

struct Cloud {
  std::vector<glm::vec4> points;
  std::vector<uint32_t> colors;
};

Cloud cloud(size_t n, uint32_t seed) {
  const Camera cam = articleCamera();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Cloud c;
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3 q = cam.eye + 4.0 * out(cam.R) + 1.2 * glm::dvec3(u(rng), u(rng), u(rng));
    c.points.push_back(glm::vec4(glm::vec3(q), 1.0f));
    c.colors.push_back(uint32_t(rng()));
  }
  for (size_t i = 0; i + 1 < n; i += 9) c.points[i + 1] = c.points[i];  // ties across chunks too
  return c;
}

gpu::ViewSettings view() {
  return rasterView(90, 60, 3.0f, 8.0f);
}

std::vector<uint8_t> whole(gpu::Context& ctx, gpu::RasterKind kind, const Cloud& c, bool colors) {
  gpu::Renderer r(ctx);
  gpu::Points points(ctx);
  points.set(c.points);
  if (colors) points.setColors(c.colors);
  r.run({.points = &points,
         .cull = gpu::makeCullParams(articleCamera(), 0.0f),
         .view = view(),
         .raster = kind});
  return {r.pixels().begin(), r.pixels().end()};
}

std::vector<uint8_t> streamed(gpu::Context& ctx, gpu::RasterKind kind, const Cloud& c, bool colors,
                              size_t parts) {
  gpu::Renderer r(ctx);
  gpu::Points points(ctx);
  const size_t step = (c.points.size() + parts - 1) / parts;
  for (size_t first = 0; first < c.points.size(); first += step) {
    const size_t n = std::min(step, c.points.size() - first);
    points.set(std::span(c.points).subspan(first, n));
    if (colors) points.setColors(std::span(c.colors).subspan(first, n));
    r.run({.points = &points,
           .cull = gpu::makeCullParams(articleCamera(), 0.0f),
           .view = view(),
           .raster = kind,
           .overLast = first > 0});
  }
  return {r.pixels().begin(), r.pixels().end()};
}

size_t differing(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

TEST_F(DrawOverLast, ChunksDrawnOverEachOtherMakeTheWholeImage) {
  const Cloud c = cloud(7000, 21);
  std::vector<gpu::RasterKind> kinds = {gpu::RasterKind::Pipeline};
  if (ctx().features.int64Atomics) kinds.push_back(gpu::RasterKind::Compute);
  for (const gpu::RasterKind kind : kinds)
    for (const bool colors : {false, true}) {
      const std::vector<uint8_t> all = whole(ctx(), kind, c, colors);
      const std::vector<uint8_t> parts = streamed(ctx(), kind, c, colors, 3);
      ASSERT_EQ(all.size(), parts.size());
      EXPECT_EQ(differing(all, parts), 0u)
          << gpu::rasterKindName(kind) << (colors ? " with colours" : "");
      // Something was drawn, and more than the last chunk alone would draw.
      EXPECT_GT(differing(all, streamed(ctx(), kind,
                                        Cloud{{c.points.end() - 2333, c.points.end()},
                                              {c.colors.end() - 2333, c.colors.end()}},
                                        colors, 1)),
                100u);
    }
}

TEST_F(DrawOverLast, TheThirtyTwoBitFallbackRefusesToDrawOverTheLastFrame) {
  const Cloud c = cloud(500, 22);
  gpu::Renderer r(ctx());
  gpu::Points points(ctx());
  points.set(c.points);
  gpu::FrameDesc frame = {.points = &points,
                          .cull = gpu::makeCullParams(articleCamera(), 0.0f),
                          .view = view(),
                          .raster = gpu::RasterKind::Compute32};
  r.run(frame);
  frame.overLast = true;
  EXPECT_THROW(r.run(frame), std::runtime_error);
}

}  // namespace
}  // namespace lookout::test
