// render --scene DIR: a Potree 2.0 index written here byte by byte (Potree 2.0's layout:
// OctreeLoader.js's 22-byte hierarchy records, the DEFAULT encoding's position int32 x 3 and
// rgb uint16 x 3 per point) renders as predicted from the projection of docs/conventions.md:
// which pixels are lit, in which node's colour, at which level of detail; --lod off gives the
// PNG of the same points as a flat text file; --point-budget, --trace, --path and bad indexes.
#include "io/png_write.h"
#include "support/bytes.h"
#include "support/files.h"
#include "support/json.h"
#include "support/run_command.h"
#include "support/scratch.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

struct TinyPoint {
  int32_t x, y, z;  // stored integers: the file's coordinates are these x 0.01
  std::array<uint8_t, 3> rgb;
};

// Root "r" (spacing 1, box 0..8) with children r0 (x, y, z all below 4) and r7 (all above).
const TinyPoint kRoot[] = {{300, 400, 380, {255, 0, 0}}, {500, 400, 450, {255, 0, 0}}};
const TinyPoint kR0[] = {{100, 200, 100, {0, 255, 0}}, {200, 300, 250, {0, 255, 0}}};
const TinyPoint kR7[] = {{600, 500, 600, {0, 0, 255}}, {700, 600, 500, {0, 0, 255}}};

// Seen from (4, -20, 4) toward (4, 4, 4) (the file's coordinates, right-handed, z up): Out = +y,
// Up = +z, Right = +x; 64x64, fov 60.
const char* kCamera = "--eye 4,-20,4 --target 4,4,4 --size 64x64 --validate";

void writeTinyIndex(const fs::path& dir, uint64_t octreeBytesDropped = 0) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  Bytes octree;
  const auto node = [&](const auto& points) {
    for (const TinyPoint& p : points)  // 8-bit colours stored as 16-bit: value * 257
      octree.le(p.x)
          .le(p.y)
          .le(p.z)
          .le(uint16_t(p.rgb[0] * 257))
          .le(uint16_t(p.rgb[1] * 257))
          .le(uint16_t(p.rgb[2] * 257));
  };
  node(kRoot);
  node(kR0);
  node(kR7);
  Bytes h;  // type (0 normal, 1 leaf), child mask, points, byte offset, byte size
  h.le(uint8_t(0)).le(uint8_t(0b10000001)).le(uint32_t(2)).le(uint64_t(0)).le(uint64_t(36));
  h.le(uint8_t(1)).le(uint8_t(0)).le(uint32_t(2)).le(uint64_t(36)).le(uint64_t(36));
  h.le(uint8_t(1)).le(uint8_t(0)).le(uint32_t(2)).le(uint64_t(72)).le(uint64_t(36));
  writeBytes(dir / "octree.bin", octree.first(octree.size() - octreeBytesDropped));
  writeBytes(dir / "hierarchy.bin", h.span());
  writeText(dir / "metadata.json", R"({
  "version": "2.0", "name": "tiny", "description": "", "points": 6, "projection": "",
  "hierarchy": {"firstChunkSize": 66, "stepSize": 4, "depth": 1},
  "offset": [0, 0, 0], "scale": [0.01, 0.01, 0.01], "spacing": 1.0,
  "boundingBox": {"min": [0, 0, 0], "max": [8, 8, 8]},
  "encoding": "DEFAULT",
  "attributes": [
    {"name": "position", "description": "", "size": 12, "numElements": 3, "elementSize": 4,
     "type": "int32", "min": [1, 2, 1], "max": [7, 6, 6]},
    {"name": "rgb", "description": "", "size": 6, "numElements": 3, "elementSize": 2,
     "type": "uint16", "min": [0, 0, 0], "max": [65535, 65535, 65535]}
  ]
})");
}

// The pixel a point lands on (DESIGN's projection): column (x / (z tan(fov/2) aspect) + 1)/2 W,
// row (1 - y / (z tan(fov/2)))/2 H in view space.
std::array<int, 2> pixelOf(const TinyPoint& p) {
  const double t = std::tan(30.0 * M_PI / 180.0);
  const double x = p.x * 0.01 - 4, y = p.z * 0.01 - 4, z = p.y * 0.01 + 20;
  const double col = (x / (z * t) + 1) / 2 * 64, row = (1 - y / (z * t)) / 2 * 64;
  // Chosen well inside a pixel, so the prediction does not hang on a rounding.
  EXPECT_GT(col - std::floor(col), 0.1);
  EXPECT_LT(col - std::floor(col), 0.9);
  EXPECT_GT(row - std::floor(row), 0.1);
  EXPECT_LT(row - std::floor(row), 0.9);
  return {int(col), int(row)};
}

std::array<uint8_t, 3> rgbAt(const io::PngImage& image, int col, int row) {
  const size_t i = (size_t(row) * image.width + size_t(col)) * 4;
  return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]};
}

// Pixels whose colour is exactly `rgb`.
int countColour(const io::PngImage& image, const std::array<uint8_t, 3>& rgb) {
  int n = 0;
  for (uint32_t row = 0; row < image.height; ++row)
    for (uint32_t col = 0; col < image.width; ++col) n += rgbAt(image, int(col), int(row)) == rgb;
  return n;
}

TEST(IndexRender, EveryNodesPointsLightThePredictedPixelsInTheirColours) {
  const fs::path dir = scratchDir("predicted");
  writeTinyIndex(dir / "tiny");
  for (const char* raster : {"compute", "pipeline"}) {
    const CommandResult r =
        runCommand(std::string("render --scene tiny ") + kCamera +
                       " --point-size 1 --lod-pixels 1 --out a.png --raster " + raster,
                   dir.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("drawn 3 nodes, 6 points"), std::string::npos) << r.out;
    // An index's axes are its own (--up / --handedness are refused): the line offers no change.
    EXPECT_NE(r.out.find("\naxes    right-handed, z up (Potree index)\n"), std::string::npos)
        << r.out;
    const io::PngImage image = io::readPng((dir / "a.png").string());
    for (const auto* node : {kRoot, kR0, kR7})
      for (int k = 0; k < 2; ++k) {
        const auto [col, row] = pixelOf(node[k]);
        EXPECT_EQ(rgbAt(image, col, row), node[k].rgb) << raster << " " << col << "," << row;
      }
    // Nothing else lit: two pixels of each colour.
    for (const auto* node : {kRoot, kR0, kR7}) EXPECT_EQ(countColour(image, node[0].rgb), 2);
  }
}

// The root spans 1 x focal / (d - r) = 55.43 / (24 - 6.93) = 3.25 pixels: at P = 4 it is fine
// enough and its children are not drawn; its points are drawn 4 pixels wide.
TEST(IndexRender, ACoarseLevelOfDetailDrawsOnlyTheRootLarger) {
  const fs::path dir = scratchDir("coarse");
  writeTinyIndex(dir / "tiny");
  const CommandResult r = runCommand(
      std::string("render --scene tiny/metadata.json ") + kCamera + " --lod-pixels 4 --out a.png",
      dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("drawn 1 nodes, 2 points (LOD 4 px"), std::string::npos) << r.out;
  const io::PngImage image = io::readPng((dir / "a.png").string());
  EXPECT_EQ(countColour(image, kRoot[0].rgb), 2 * 16);  // two 4x4 squares, apart
  EXPECT_EQ(countColour(image, kR0[0].rgb), 0);
  EXPECT_EQ(countColour(image, kR7[0].rgb), 0);
}

TEST(IndexRender, LodOffGivesThePngOfTheSamePointsAsAFlatFile) {
  const fs::path dir = scratchDir("flat");
  writeTinyIndex(dir / "tiny");
  std::string text = "x y z r g b\n";
  for (const auto* node : {kRoot, kR0, kR7})
    for (int k = 0; k < 2; ++k) {
      char line[96];
      std::snprintf(line, sizeof line, "%.17g %.17g %.17g %d %d %d\n", node[k].x * 0.01,
                    node[k].y * 0.01, node[k].z * 0.01, node[k].rgb[0], node[k].rgb[1],
                    node[k].rgb[2]);
      text += line;
    }
  writeText(dir / "flat.txt", text);
  for (const char* raster : {"compute", "pipeline"}) {
    const std::string common = std::string(kCamera) + " --point-size 3 --raster " + raster;
    const CommandResult index =
        runCommand("render --scene tiny --lod off --out index.png " + common, dir.string());
    ASSERT_EQ(index.exitCode, 0) << index.err;
    const CommandResult flat =
        runCommand("render --scene flat.txt --out flat.png " + common, dir.string());
    ASSERT_EQ(flat.exitCode, 0) << flat.err;
    EXPECT_EQ(readText(dir / "index.png"), readText(dir / "flat.png")) << raster;
    // Both blue points, 3 pixels wide (their squares share a pixel).
    EXPECT_EQ(countColour(io::readPng((dir / "index.png").string()), kR7[0].rgb), 2 * 9 - 1);
  }
}

TEST(IndexRender, ThePointBudgetLimitsTheDrawnPoints) {
  const fs::path dir = scratchDir("budget");
  writeTinyIndex(dir / "tiny");
  for (const auto& [budget, drawn] : {std::pair{3, 2}, {4, 4}}) {
    const CommandResult r = runCommand("render --scene tiny " + std::string(kCamera) +
                                           " --lod-pixels 1 --point-budget " +
                                           std::to_string(budget) + " --stats s.json",
                                       dir.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto stats = readJson(dir / "s.json");
    EXPECT_EQ(stats["index"]["drawn_points"], drawn) << budget;
    EXPECT_EQ(stats["stats"]["points_in"], drawn) << budget;
  }
}

TEST(IndexRender, TraceWritesTheNodeDecisions) {
  const fs::path dir = scratchDir("trace");
  writeTinyIndex(dir / "tiny");
  const CommandResult r = runCommand(
      "render --scene tiny " + std::string(kCamera) + " --lod-pixels 4 --trace tr", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string csv = readText(dir / "tr" / "nodes.csv");
  EXPECT_TRUE(csv.starts_with("node,verdict,level,points,pixels\nr,drawn,0,2,3.2")) << csv;
  EXPECT_NE(csv.find("\nr0,coarser,1,2,1.4"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nr7,coarser,1,2,1.2"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(dir / "tr" / "camera.json"));
}

// Three frames from the same place: each node is read from disk once, the cache then holds it.
TEST(IndexRender, APathKeepsItsNodesInTheCacheBetweenFrames) {
  const fs::path dir = scratchDir("path");
  writeTinyIndex(dir / "tiny");
  writeText(dir / "p.txt", "forward 0\nframes 2\n");
  const CommandResult r = runCommand("render --scene tiny " + std::string(kCamera) +
                                         " --lod-pixels 1 --path p.txt --out f.png --stats s.json",
                                     dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* f : {"f_0001.png", "f_0002.png", "f_0003.png"}) EXPECT_TRUE(fs::exists(dir / f));
  EXPECT_EQ(readText(dir / "f_0001.png"), readText(dir / "f_0003.png"));
  const auto stats = readJson(dir / "s.json");
  EXPECT_EQ(stats["index"]["cache"]["loads"], 3);
  EXPECT_EQ(stats["index"]["cache"]["evictions"], 0);
}

TEST(IndexRender, ABadIndexIsOneLineAndExitTwo) {
  const fs::path dir = scratchDir("bad");
  fs::create_directories(dir / "empty");
  CommandResult r = runCommand("render --scene empty " + std::string(kCamera), dir.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err,
            "lookout: --scene: 'empty' is a directory, not a scene or a file, nor a Potree index "
            "(it has no metadata.json)\n");
  r = runCommand("render --scene empty/metadata.json " + std::string(kCamera), dir.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "lookout: index 'empty': metadata.json: cannot open it\n");
  writeTinyIndex(dir / "short", 1);  // r7's range ends one byte past octree.bin
  r = runCommand("render --scene short " + std::string(kCamera) + " --lod-pixels 1", dir.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.err.starts_with("lookout: index 'short': ")) << r.err;
  EXPECT_NE(r.err.find("octree.bin"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "lookout.png"));
}

// verify --scene: an index `lookout index` built of 30,000 points (some hundred nodes), its node
// decisions on the GPU against the CPU reference from 25 cameras; and a bad index is exit 2.
TEST(IndexRender, VerifyComparesTheNodeDecisionsOfTheGpuAndTheCpu) {
  const fs::path dir = scratchDir("verify");
  ASSERT_EQ(runCommand("gen-points --count 30000 --out c.las --colors", dir.string()).exitCode, 0);
  CommandResult r = runCommand("index c.las --out idx", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = runCommand("verify --scene idx --validate --seed 3", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("25 cameras"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("result  MATCH"), std::string::npos) << r.out;
  writeTinyIndex(dir / "tiny");
  r = runCommand("verify --scene tiny --validate --eye 4,-20,4 --target 4,4,4", dir.string());
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  r = runCommand("verify --scene idx --raster", dir.string());
  EXPECT_EQ(r.exitCode, 64) << r.err;
  fs::create_directories(dir / "empty");
  r = runCommand("verify --scene empty/metadata.json", dir.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "lookout: index 'empty': metadata.json: cannot open it\n");
}

}  // namespace
}  // namespace lookout::test
