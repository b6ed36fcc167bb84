// Frustum mode for an orthographic view (--ortho W): parallel side planes (n, c), kept iff
// (p - eye).n >= -c, decided by the GPU exactly as by the CPU reference.
#include "cpu/cull.h"
#include "gpu/cull_params.h"
#include "gpu/observer_view.h"
#include "support/cull_check.h"
#include "support/gpu_fixture.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lookout::test {
namespace {

class OrthoCull : public GpuTest {};

CullSettings orthoFrustum(float t, float far, double width, double aspect) {
  CullSettings s{CullMode::Frustum, t, far, kPi / 3, aspect};
  s.orthoWidth = width;
  return s;
}

TEST_F(OrthoCull, RandomPointsMatchTheCpuAndEveryReasonOccurs) {
  const auto points = randomPoints(40000, 77);
  const Camera cam = randomCamera(77);
  const gpu::CullParams params = gpu::makeCullParams(cam, orthoFrustum(0.1f, 14.0f, 9.0, 1.5));
  const gpu::CullOutput o = expectGpuMatchesCpu(ctx(), points, params);
  const cpu::CullResult ref = cpu::cullPoints(points, params);
  EXPECT_GT(ref.stats.behind, 0u);
  EXPECT_GT(ref.stats.beyondFar, 0u);
  EXPECT_GT(ref.stats.outsideSides, 0u);
  EXPECT_GT(ref.stats.kept, 0u);
  // Every kept point is inside the box |x| <= 4.5, |y| <= 3 (view space, a little round-off).
  for (const glm::vec4& v : o.survivors) {
    EXPECT_LE(std::abs(v.x), 4.5f + 1e-4f);
    EXPECT_LE(std::abs(v.y), 3.0f + 1e-4f);
  }
}

TEST_F(OrthoCull, TheSidesAreTheBoxsFacesAtEveryDepth) {
  // Camera at the origin looking down +z, 8 wide and 4 high: the sides are x = +-4, y = +-2 at
  // every depth, unlike a perspective view's. A point on a side is inside, just outside is not.
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  const gpu::CullParams params = gpu::makeCullParams(cam, orthoFrustum(0.0f, 100.0f, 8.0, 2.0));
  const float outX = std::nextafter(4.0f, 5.0f), outY = std::nextafter(2.0f, 3.0f);
  const std::vector<glm::vec4> points = {
      {4, 0, 1, 1},  {4, 0, 90, 1},   {outX, 0, 50, 1},  {-4, -2, 3, 1}, {-outX, 0, 3, 1},
      {0, 2, 60, 1}, {0, outY, 2, 1}, {0, -outY, 99, 1}, {0, 0, -1, 1},  {3.9f, 1.9f, 0.5f, 1}};
  const gpu::CullOutput o = expectGpuMatchesCpu(ctx(), points, params);
  EXPECT_EQ(o.indices, std::vector<uint32_t>({0, 1, 3, 5, 9}));
  const cpu::CullResult ref = cpu::cullPoints(points, params);
  EXPECT_EQ(ref.stats.outsideSides, 4u);
  EXPECT_EQ(ref.stats.behind, 1u);
}

TEST_F(OrthoCull, APerspectiveViewsSidesAreUnchanged) {
  // The offsets are 0 for a perspective view, so its planes still pass through the eye.
  const Camera cam = randomCamera(5);
  const CullSettings s{CullMode::Frustum, 0.1f, 12.0f, 1.0, 16.0 / 9.0};
  const gpu::CullParams params = gpu::makeCullParams(cam, s);
  const auto n = frustumSidePlanes(cam, s.fovY, s.aspect);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(params.sides[k].w, 0.0f);
    EXPECT_EQ(glm::vec3(params.sides[k]), glm::vec3(n[k]));
  }
}

TEST(OrthoObserver, DrawsTheViewVolumeAsABox) {
  // Every vertex of the drawn volume is a corner of the W x H_w rectangle at some depth: none is
  // the eye, as a perspective pyramid's apex would be.
  const Camera cam = makeCamera({1, 2, 3}, {4, 2, 7});
  gpu::ViewSettings view;
  view.width = 200;
  view.height = 100;
  view.orthoWidth = 6;
  const gpu::CullParams cull = gpu::makeCullParams(cam, 0.0f);
  const gpu::ObserverView ov =
      gpu::makeObserverView(cam, cull, view, glm::vec3(-10), glm::vec3(10));
  EXPECT_EQ(ov.view.orthoWidth, 0.0) << "the observer itself looks in perspective";
  int vertices = 0;
  for (const glm::vec4& v : ov.lines) {
    if (uint32_t(v.w) != gpu::kObserverLineFrustum) continue;
    const glm::dvec3 d = glm::dvec3(glm::vec3(v)) - cam.eye;
    EXPECT_NEAR(std::abs(glm::dot(d, right(cam.R))), 3.0, 1e-5);
    EXPECT_NEAR(std::abs(glm::dot(d, up(cam.R))), 1.5, 1e-5);
    ++vertices;
  }
  EXPECT_EQ(vertices, 24);  // 4 edges along Out, the near and the far rectangles
}

}  // namespace
}  // namespace lookout::test
