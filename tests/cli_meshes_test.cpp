// Meshes as modellers made them, through `lookout render`: Debian's assimp-testmodels
// (/usr/share/assimp/models, third-party files) and small files written here, checked in pixels:
// colours from the file, faces drawn, the ring's hole, the fit, both sides, --color on meshes.
#include "io/png_write.h"
#include "support/files.h"
#include "support/run_command.h"
#include "support/scratch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

const std::string kModels = "/usr/share/assimp/models";

// What the drawn (not background) pixels of an image are: how many, their box, the sum of their
// colours.
struct Drawn {
  size_t count = 0;
  uint32_t left = UINT32_MAX, right = 0, top = UINT32_MAX, bottom = 0;
  double r = 0, g = 0, b = 0;
  uint32_t width = 0, height = 0;
  std::vector<bool> at;
  bool drawnAt(uint32_t x, uint32_t y) const { return at[size_t(y) * width + x]; }
};

Drawn drawn(const fs::path& png) {
  const io::PngImage img = io::readPng(png.string());
  Drawn d;
  d.width = img.width;
  d.height = img.height;
  d.at.assign(size_t(img.width) * img.height, false);
  const uint8_t* bg = img.rgba.data();  // the corner: every test here leaves it empty
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x) {
      const uint8_t* p = &img.rgba[(size_t(y) * img.width + x) * 4];
      if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) < 6) continue;
      d.at[size_t(y) * img.width + x] = true;
      ++d.count;
      d.left = std::min(d.left, x);
      d.right = std::max(d.right, x);
      d.top = std::min(d.top, y);
      d.bottom = std::max(d.bottom, y);
      d.r += p[0];
      d.g += p[1];
      d.b += p[2];
    }
  return d;
}

CommandResult render(const fs::path& dir, const std::string& file, const std::string& options) {
  return runCommand("render --scene " + shellQuote(file) + " --size 96x72 --out m.png " + options,
                    dir.string());
}

// The ring (one concave polygon in the plane x = -1.146, MTL Kd 0.14 0.18 0.41) seen along its
// normal: blue, and its hole (around its centre) empty.
TEST(CliMeshes, TheConcaveRingHasItsHoleAndItsMaterialColour) {
  const fs::path dir = scratchDir("ring");
  const CommandResult r = render(dir, kModels + "/OBJ/concave_polygon.obj",
                                 "--eye 3,2.374,2.348 --target -1.146,2.374,2.348 --fit");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "color   file")) << r.out;
  const Drawn d = drawn(dir / "m.png");
  EXPECT_GT(d.count, 150u);
  EXPECT_FALSE(d.drawnAt(48, 36)) << "the hole is filled";
  EXPECT_GT(d.b, 1.5 * d.r) << "not the MTL's blue";
  EXPECT_GT(d.b, 1.5 * d.g) << "not the MTL's blue";
  // Left of the hole, along the centre row, the ring is drawn.
  bool ring = false;
  for (uint32_t x = 0; x < 40; ++x) ring = ring || d.drawnAt(x, 36);
  EXPECT_TRUE(ring);
}

// With no camera option a single model fills the narrower image side (the spider's image is
// about as wide as tall): the fit frames the mesh by its own vertices.
TEST(CliMeshes, TheFitFramesAModelByItsOwnVertices) {
  const fs::path dir = scratchDir("fit");
  const CommandResult r = render(dir, kModels + "/STL/Spider_binary.stl", "");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "the mesh (bounding sphere radius 5.109), by its vertices,"))
      << r.out;
  const Drawn d = drawn(dir / "m.png");
  const uint32_t w = d.right - d.left + 1, h = d.bottom - d.top + 1;
  EXPECT_GE(h, 0.9 * 72) << d.left << ".." << d.right << " x " << d.top << ".." << d.bottom;
  EXPECT_LE(w, 96u);
  EXPECT_GT(d.left, 0u) << "cut at the edge";
  EXPECT_LT(d.right, 95u) << "cut at the edge";
}

// STL ascii, PLY with faces, glTF binary, OFF: each drawn as faces (many pixels, not a few
// vertex dots). (Binary STL: the fit test; the formats' contents: mesh_file_test.)
TEST(CliMeshes, EachFormatIsDrawnAsFaces) {
  const fs::path dir = scratchDir("formats");
  for (const std::string file : {"/STL/Spider_ascii.stl", "/PLY/cube.ply", "/OFF/Cube.off",
                                 "/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"}) {
    const CommandResult r = render(dir, kModels + file, "");
    ASSERT_EQ(r.exitCode, 0) << file << ": " << r.err;
    EXPECT_TRUE(contains(r.out, "mesh    ")) << r.out;
    EXPECT_GT(drawn(dir / "m.png").count, 96u * 72u / 10u) << file;
  }
}

// Vertex colours: the cube's corners are each a different colour; drawn, the image has many
// hues, and with --color solid it has one.
TEST(CliMeshes, VertexColoursAndSolidAndHeightAndRefusals) {
  const fs::path dir = scratchDir("colors");
  const std::string cube = kModels + "/OBJ/cube_with_vertexcolors.obj";
  ASSERT_EQ(render(dir, cube, "").exitCode, 0);
  const Drawn file = drawn(dir / "m.png");
  const CommandResult solid = render(dir, cube, "--color solid:0,1,0");
  ASSERT_EQ(solid.exitCode, 0) << solid.err;
  const Drawn green = drawn(dir / "m.png");
  EXPECT_GT(green.g, 5 * (green.r + green.b)) << "solid:0,1,0 is not green";
  EXPECT_LT(file.g, 2 * (file.r + file.b)) << "the file's colours are not mostly green";
  const CommandResult height = render(dir, cube, "--color height");
  ASSERT_EQ(height.exitCode, 0) << height.err;
  EXPECT_TRUE(contains(height.out, "color   height")) << height.out;
  for (const std::string mode : {"depth", "intensity", "class"}) {
    const CommandResult r = render(dir, cube, "--color " + mode);
    EXPECT_EQ(r.exitCode, 64) << mode;
    EXPECT_TRUE(contains(r.err, "lookout: --color " + mode + ": ")) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const CommandResult none = render(dir, kModels + "/STL/triangle.stl", "--color file");
  EXPECT_EQ(none.exitCode, 64);
  EXPECT_TRUE(contains(none.err, "has no vertex or material colours")) << none.err;
}

// One triangle, wound one way and then the other: both are drawn (both sides of a mesh are).
TEST(CliMeshes, AMeshSeenFromBehindIsDrawn) {
  const fs::path dir = scratchDir("sides");
  size_t counts[2];
  for (int k = 0; k < 2; ++k) {
    std::ofstream(dir / "t.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                 << (k == 0 ? "f 1 2 3\n" : "f 1 3 2\n");
    const CommandResult r =
        render(dir, (dir / "t.obj").string(), "--eye 0.3,0.3,-2 --target 0.3,0.3,0");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    counts[k] = drawn(dir / "m.png").count;
  }
  EXPECT_GT(counts[0], 200u);
  EXPECT_EQ(counts[0], counts[1]);
}

TEST(CliMeshes, AnObjOfVerticesOnlyIsDrawnAsPoints) {
  const fs::path dir = scratchDir("points");
  const CommandResult r = render(dir, kModels + "/OBJ/point_cloud.obj", "--point-size 3");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "vertices only (no faces): drawn as points")) << r.out;
  EXPECT_GT(drawn(dir / "m.png").count, 10u);
}

}  // namespace
}  // namespace lookout::test
