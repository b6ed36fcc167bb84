// scene/file_axes.h: the signed permutation a file's axes give, its determinant, exactness, the
// defaults by format and the axes a file states.
#include "scene/file_axes.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace lookout::test {
namespace {

using scene::FileAxes;

FileAxes axes(int up, int sign, bool right) {
  return FileAxes{up, sign, right, ""};
}

TEST(FileAxes, EveryUpAndHandednessIsASignedPermutationThatFlipsOnlyForRightHanded) {
  for (int up = 0; up < 3; ++up)
    for (int sign : {1, -1})
      for (bool right : {false, true}) {
        const glm::dmat3 m = scene::fileToWorld(axes(up, sign, right));
        for (int r = 0; r < 3; ++r) {
          int nonZero = 0;
          for (int c = 0; c < 3; ++c) {
            const double v = m[c][r];
            EXPECT_TRUE(v == 0 || v == 1 || v == -1);
            nonZero += v != 0;
          }
          EXPECT_EQ(nonZero, 1);
        }
        EXPECT_EQ(glm::determinant(m), right ? -1.0 : 1.0) << up << sign << right;
        // The file's up is the world's +y.
        glm::dvec3 u(0.0);
        u[up] = sign;
        EXPECT_EQ(scene::toWorld(axes(up, sign, right), u), glm::dvec3(0, 1, 0));
      }
}

TEST(FileAxes, LasIsEastUpNorthAndYUpRightHandedNegatesZ) {
  EXPECT_EQ(scene::toWorld(axes(2, 1, true), glm::dvec3(1, 2, 3)), glm::dvec3(1, 3, 2));
  EXPECT_EQ(scene::toWorld(axes(1, 1, true), glm::dvec3(1, 2, 3)), glm::dvec3(1, 2, -3));
  EXPECT_TRUE(scene::isIdentity(scene::worldAxes()));
  EXPECT_EQ(scene::toWorld(scene::worldAxes(), glm::dvec3(1, 2, 3)), glm::dvec3(1, 2, 3));
}

TEST(FileAxes, TheMappingIsExactBothWays) {
  const glm::dvec3 p(500000.123456789, 4200000.987654321, -0.1);
  for (int up = 0; up < 3; ++up)
    for (bool right : {false, true}) {
      const FileAxes a = axes(up, -1, right);
      EXPECT_EQ(scene::fromWorld(a, scene::toWorld(a, p)), p);
      const glm::vec4 f(1.1f, -2.2e7f, 3.3e-7f, 1.0f);
      const glm::vec4 w = scene::toWorld(a, f);
      EXPECT_EQ(glm::vec3(scene::fromWorld(a, glm::dvec3(glm::vec3(w)))), glm::vec3(f));
    }
}

TEST(FileAxes, DefaultsByFormatAndWhatAFileStates) {
  const std::filesystem::path dir = std::filesystem::path(LOOKOUT_TEST_OUT) / "file_axes";
  std::filesystem::create_directories(dir);
  const auto write = [&](const char* name, const char* text) {
    std::ofstream((dir / name).string(), std::ios::binary) << text;
    return (dir / name).string();
  };
  EXPECT_EQ(scene::describe(scene::defaultAxes(write("a.las", "LASF"))),
            "right-handed, z up (LAS)");
  EXPECT_EQ(scene::describe(scene::defaultAxes(write("a.obj", "v 0 0 0\n"))),
            "right-handed, y up (OBJ)");
  EXPECT_EQ(scene::describe(scene::defaultAxes(write("a.xyz", "0 0 0\n"))),
            "right-handed, z up (text)");
  EXPECT_EQ(scene::describe(scene::defaultAxes(write("a.ply", "ply\nformat ascii 1.0\n"))),
            "right-handed, y up (PLY)");
  EXPECT_EQ(
      scene::describe(scene::defaultAxes(write(
          "b.ply", "ply\nformat ascii 1.0\ncomment axes: right-handed, -z up\nend_header\n"))),
      "right-handed, -z up (stated in the file)");
  EXPECT_EQ(
      scene::describe(scene::defaultAxes(write("s.txt", "# axes: left-handed, y up\n1 2 3\n"))),
      "left-handed, y up (stated in the file)");
  // A comment after end_header is data, not a statement.
  EXPECT_FALSE(scene::statedAxes(
      write("c.ply", "ply\nformat ascii 1.0\nend_header\ncomment axes: left-handed, y up\n")));
  EXPECT_FALSE(scene::statedAxes(write("d.txt", "# axes: sideways\n")));
}

TEST(FileAxes, UpAndHandednessParseOrNameTheOption) {
  FileAxes a;
  scene::parseUp("-x", a);
  EXPECT_EQ(a.up, 0);
  EXPECT_EQ(a.upSign, -1);
  scene::parseHandedness("right", a);
  EXPECT_TRUE(a.rightHanded);
  EXPECT_THROW(scene::parseUp("w", a), std::invalid_argument);
  EXPECT_THROW(scene::parseUp("--z", a), std::invalid_argument);
  EXPECT_THROW(scene::parseHandedness("both", a), std::invalid_argument);
}

}  // namespace
}  // namespace lookout::test
