// The embedded scenes: deterministic, the sizes they promise, inside their bounds.
#include "scene/procedural.h"

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace lookout::test {
namespace {

bool inside(const scene::PointScene& s, const glm::vec4& p) {
  return glm::all(glm::greaterThanEqual(glm::vec3(p), s.boundsMin - 1e-4f)) &&
         glm::all(glm::lessThanEqual(glm::vec3(p), s.boundsMax + 1e-4f)) && p.w == 1.0f;
}

TEST(Scenes, EveryNamedSceneIsDeterministicAndInsideItsBounds) {
  for (const char* name : {"lattice", "grid", "cloud:5000"}) {
    SCOPED_TRACE(name);
    const auto a = scene::makeNamedScene(name), b = scene::makeNamedScene(name);
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->points.size(), b->points.size());
    EXPECT_FALSE(a->points.empty());
    EXPECT_EQ(0, std::memcmp(a->points.data(), b->points.data(), a->points.size() * 16));
    for (const auto& p : a->points) ASSERT_TRUE(inside(*a, p)) << p.x << "," << p.y << "," << p.z;
  }
}

TEST(Scenes, CloudHasTheRequestedCount) {
  EXPECT_EQ(scene::makeNamedScene("cloud:12345")->points.size(), 12345u);
}

TEST(Scenes, GridLiesOnItsPlane) {
  const scene::PointScene g = scene::makeGroundGrid();
  for (const auto& p : g.points) ASSERT_EQ(p.y, -2.0f);
}

TEST(Scenes, UnknownNamesAndBadCountsAreRefused) {
  EXPECT_FALSE(scene::makeNamedScene("no-such-scene").has_value());
  EXPECT_THROW(scene::makeNamedScene("cloud:"), std::invalid_argument);
  EXPECT_THROW(scene::makeNamedScene("cloud:12x"), std::invalid_argument);
  EXPECT_THROW(scene::makeNamedScene("cloud:0"), std::invalid_argument);
}

}  // namespace
}  // namespace lookout::test
