// The CPU reference cull: the article's test with the shader's exact semantics.
#include "cpu/cull.h"
#include "gpu/renderer.h"
#include "math/camera.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lookout::test {
namespace {

TEST(CpuCull, KeepsExactlyThePointsInFrontOfTheCamera) {
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  const gpu::CullParams p = gpu::makeCullParams(cam, 0.0f);
  std::vector<glm::vec4> points = {{0, 0, 1, 1}, {0, 0, -1, 1}, {0, 0, 0, 1}};
  const cpu::CullResult r = cpu::cullPoints(points, p);
  EXPECT_EQ(r.keptIndices, std::vector<uint32_t>({0}));
  EXPECT_EQ(r.stats.kept, 1u);
  EXPECT_EQ(r.stats.culled, 2u);
}

TEST(CpuCull, ToleranceIsTheNearDistanceAndStrict) {
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  const gpu::CullParams p = gpu::makeCullParams(cam, 2.0f);
  std::vector<glm::vec4> points = {
      {0, 0, 2, 1}, {0, 0, std::nextafter(2.0f, 3.0f) /* the next float up */, 1}, {0, 0, 1.9f, 1}};
  EXPECT_EQ(cpu::cullPoints(points, p).keptIndices, std::vector<uint32_t>({1}));
}

TEST(CpuCull, NonFiniteIsCulledAndCounted) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  const gpu::CullParams p = gpu::makeCullParams(cam, 0.0f);
  // (0,0,+Inf) has d = +Inf > 0: only the explicit finiteness check culls it.
  std::vector<glm::vec4> points = {{nan, 0, 1, 1}, {0, 0, inf, 1}, {-inf, 0, 1, 1}, {0, 0, 1, 1}};
  const cpu::CullResult r = cpu::cullPoints(points, p);
  EXPECT_EQ(r.keptIndices, std::vector<uint32_t>({3}));
  EXPECT_EQ(r.stats.nonFinite, 3u);
}

TEST(CpuCull, SurvivorsAreTrTimesPointInInputOrder) {
  Camera cam = makeCamera({-1, 0, 1}, {-2, 0, 2});
  pitch(cam, kPi / 4);
  const gpu::CullParams p = gpu::makeCullParams(cam, 0.0f);
  std::vector<glm::vec4> points = {{-2.0f, std::sqrt(2.0f), 2.0f, 1.0f}};
  const cpu::CullResult r = cpu::cullPoints(points, p);
  ASSERT_EQ(r.survivors.size(), 1u);
  EXPECT_NEAR(r.survivors[0].x, 0.0f, 1e-6f);
  EXPECT_NEAR(r.survivors[0].y, 0.0f, 1e-6f);
  EXPECT_NEAR(r.survivors[0].z, 2.0f, 1e-6f);
  EXPECT_FLOAT_EQ(r.survivors[0].w, 1.0f);
}

TEST(CpuCull, AgreesWithTheDoublePrecisionTestAwayFromThePlane) {
  // The float reference and the math library's double test may differ only within rounding of
  // the plane; away from it they must agree.
  const auto points = randomPoints(20000, 3);
  const Camera cam = randomCamera(3);
  const gpu::CullParams p = gpu::makeCullParams(cam, 0.0f);
  int compared = 0;
  for (const auto& q : points) {
    const double d = signedDistance(glm::dvec3(q), cam.eye, out(cam.R));
    if (std::abs(d) < 1e-4) continue;
    EXPECT_EQ(cpu::keep(q, p), pointInFront(glm::dvec3(q), cam.eye, out(cam.R)));
    ++compared;
  }
  EXPECT_GT(compared, 19000);
}

}  // namespace
}  // namespace lookout::test
