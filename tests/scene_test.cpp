// The embedded scenes: deterministic, the sizes they promise, inside their bounds.
#include "scene/obj_mesh.h"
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

std::string objError(const std::string& text) {
  try {
    scene::checkObjVertices(text, "m.obj");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// tinyobjloader reads these as 0; lookout refuses them with the line.
TEST(ObjVertices, NonNumbersNonFiniteAndMissingCoordinatesAreRefusedWithTheLine) {
  EXPECT_EQ(objError("v 0 0 0\nv 1 nan 0\n"),
            "m.obj:2: vertex 'v 1 nan 0': 'nan' is not a finite number");
  EXPECT_EQ(objError("# c\n\nv inf 0 0\n"),
            "m.obj:3: vertex 'v inf 0 0': 'inf' is not a finite number");
  EXPECT_EQ(objError("v 1 -INF 0\n"),
            "m.obj:1: vertex 'v 1 -INF 0': '-INF' is not a finite number");
  EXPECT_EQ(objError("v 1 one 0\n"), "m.obj:1: vertex 'v 1 one 0': 'one' is not a finite number");
  EXPECT_EQ(objError("v 1 2\r\n"),
            "m.obj:1: vertex 'v 1 2': expected x y z [w] or x y z r g b, found 2 numbers");
  EXPECT_EQ(objError("v\n"),
            "m.obj:1: vertex 'v': expected x y z [w] or x y z r g b, found 0 numbers");
  EXPECT_EQ(objError("v 1 2 3 4 5\n"),
            "m.obj:1: vertex 'v 1 2 3 4 5': expected x y z [w] or x y z r g b, found 5 numbers");
  EXPECT_EQ(objError("v 1e39 1e400 0\n"),
            "m.obj:1: vertex 'v 1e39 1e400 0': '1e400' is not a finite number");
}

TEST(ObjVertices, WellFormedVerticesAndOtherLinesPass) {
  EXPECT_EQ(objError("v 1 2 3\nv -1.5e2 +2 .5 1\nv 0 0 0 1 0.5 0\n\tv  1\t2 3 \r\n"
                     "vt nan nan\nvn 0 0 one\nf 1 2 3\n# v nan\n"),
            "");
}

}  // namespace
}  // namespace lookout::test
