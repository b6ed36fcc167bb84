// The bench's render scene (app/bench/bench_scene.h): every point inside the camera's frustum, at
// the stated depths, the same points every run.
#include "app/bench/bench_scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lookout::test {
namespace {

TEST(BenchScene, EveryPointIsInsideTheFrustumAtTheStatedDepths) {
  const Camera camera = app::benchCamera();
  const app::BenchFrustum f;
  const glm::dmat4 Tr = transformOf(camera);
  const double ty = std::tan(f.fovYRadians / 2), tx = ty * f.aspect;
  double nearest = 1e9, farthest = 0;
  for (const glm::vec4& p : app::frustumPoints(10000, camera, f)) {
    ASSERT_EQ(p.w, 1.0f);
    const glm::dvec4 v = Tr * glm::dvec4(p);
    // Float positions: within a few ulps of the bounds.
    ASSERT_GE(v.z, f.nearDepth - 1e-5);
    ASSERT_LE(v.z, f.farDepth + 1e-4);
    ASSERT_LT(std::abs(v.x), v.z * tx) << v.x << " at depth " << v.z;
    ASSERT_LT(std::abs(v.y), v.z * ty) << v.y << " at depth " << v.z;
    nearest = std::min(nearest, v.z);
    farthest = std::max(farthest, v.z);
  }
  // Density ~ z^2: of 10,000 points the nearest is near 1 only by chance, the farthest near 40.
  EXPECT_LT(nearest, 5.0);
  EXPECT_GT(farthest, 39.0);
}

TEST(BenchScene, TheSamePointsOnEveryCall) {
  const app::BenchFrustum f;
  EXPECT_EQ(app::frustumPoints(1000, app::benchCamera(), f),
            app::frustumPoints(1000, app::benchCamera(), f));
}

TEST(BenchScene, ZeroPointsIsEmpty) {
  EXPECT_TRUE(app::frustumPoints(0, app::benchCamera(), app::BenchFrustum{}).empty());
}

TEST(BenchScene, ANonFrustumIsRefused) {
  app::BenchFrustum f;
  f.nearDepth = 0;
  EXPECT_THROW(app::frustumPoints(1, app::benchCamera(), f), std::invalid_argument);
}

}  // namespace
}  // namespace lookout::test
