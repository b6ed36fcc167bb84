// `lookout render`'s outputs beside the colour PNG, end to end: --background transparent,
// --depth-out, --index-out and --shade edl on a point file whose points land on known pixels,
// for one frame, a --path and a streamed file.
#include "io/png_write.h"
#include "support/files.h"
#include "support/gray16_read.h"
#include "support/run_command.h"
#include "support/scratch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kW = 64, kH = 48;
constexpr uint32_t kEmpty = 0xFFFFFFFFu;
const std::string kCamera = "--size 64x48 --eye 0,0,0 --target 0,0,1 --fov 60";
const std::string kView = kCamera + " --point-size 1";

struct Known {
  uint32_t col, row;
  double z;
};
// Index 3 is hidden behind index 4 at the same pixel.
const std::vector<Known> kKnown = {{10, 10, 2.0}, {40, 30, 5.0}, {20, 35, 9.5},
                                   {50, 12, 7.0}, {50, 12, 3.0}, {5, 40, 1.25}};

// The world point (camera at the origin looking along +z, Up +y) on the centre of pixel
// (col, row) at distance z along Out: tan(30 degrees) is half the image height at distance 1.
void writePoints(const fs::path& file, const std::vector<Known>& points) {
  std::ofstream out(file);
  out << "# axes: left-handed, y up\n";  // the article's world: view = world from the origin
  out.precision(9);
  const double t = std::tan(3.14159265358979323846 / 6), aspect = double(kW) / kH;
  for (const Known& k : points)
    out << ((k.col + 0.5) / kW * 2 - 1) * k.z * t * aspect << " "
        << -((k.row + 0.5) / kH * 2 - 1) * k.z * t << " " << k.z << "\n";
}

std::vector<uint32_t> indicesOf(const fs::path& file) {
  const std::vector<uint8_t> b = readBytes(file);
  std::vector<uint32_t> v(b.size() / 4);
  for (size_t i = 0; i < v.size(); ++i)
    v[i] = uint32_t(b[4 * i]) | uint32_t(b[4 * i + 1]) << 8 | uint32_t(b[4 * i + 2]) << 16 |
           uint32_t(b[4 * i + 3]) << 24;
  return v;
}

size_t at(uint32_t col, uint32_t row) {
  return size_t(row) * kW + col;
}

TEST(CliOutputs, DepthAndIndexOfKnownPointsWithEitherRasterizer) {
  for (const std::string raster : {"pipeline", "compute"}) {
    SCOPED_TRACE(raster);
    const fs::path dir = scratchDir("known_" + raster);
    writePoints(dir / "p.xyz", kKnown);
    const CommandResult r = runCommand("render --scene p.xyz " + kView + " --raster " + raster +
                                           " --out c.png --depth-out d.png --index-out i.u32",
                                       dir.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<uint32_t> indices = indicesOf(dir / "i.u32");
    ASSERT_EQ(indices.size(), size_t(kW) * kH);
    std::vector<uint32_t> expected(kW * kH, kEmpty);
    for (uint32_t i = 0; i < kKnown.size(); ++i)
      if (i != 3) expected[at(kKnown[i].col, kKnown[i].row)] = i;
    EXPECT_EQ(indices, expected);

    const Gray16 d = readGray16(readBytes(dir / "d.png"));
    ASSERT_EQ(d.width, kW);
    ASSERT_EQ(d.bitDepth, 16);
    const double nearZ = std::stod(d.texts.at("depth_near"));
    const double farZ = std::stod(d.texts.at("depth_far"));
    EXPECT_NEAR(nearZ, 1.25, 1e-4);
    EXPECT_NEAR(farZ, 9.5, 1e-3);
    const double step = (farZ - nearZ) / 65534;
    for (size_t p = 0; p < d.values.size(); ++p) {
      const uint16_t v = d.values[p];
      if (expected[p] == kEmpty) {
        EXPECT_EQ(v, 0) << "pixel " << p;
        continue;
      }
      // The formula --help and docs/conventions.md state.
      const double z = nearZ + (v - 1) * (farZ - nearZ) / 65534;
      EXPECT_NEAR(z, kKnown[expected[p]].z, step) << "pixel " << p;
    }
    EXPECT_NE(r.out.find("depth   d.png (16-bit, 5 pixels drawn): z = 1.25"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find(") / 65534 along Out; v = 0: nothing drawn\n"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("index   i.u32 (64x48 uint32 LE, 5 pixels with a point"),
              std::string::npos)
        << r.out;
  }
}

TEST(CliOutputs, TransparentBackgroundKeepsTheColoursAndClearsOnlyTheEmptyPixels) {
  for (const std::string raster : {"pipeline", "compute"}) {
    SCOPED_TRACE(raster);
    const fs::path dir = scratchDir("transparent_" + raster);
    writePoints(dir / "p.xyz", kKnown);
    const std::string base = "render --scene p.xyz " + kView + " --raster " + raster;
    ASSERT_EQ(runCommand(base + " --out o.png", dir.string()).exitCode, 0);
    const CommandResult r =
        runCommand(base + " --background transparent --out t.png --depth-out d.png", dir.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const io::PngImage opaque = io::readPng((dir / "o.png").string());
    const io::PngImage clear = io::readPng((dir / "t.png").string());
    const Gray16 d = readGray16(readBytes(dir / "d.png"));
    ASSERT_EQ(clear.rgba.size(), opaque.rgba.size());
    for (size_t p = 0; p < size_t(kW) * kH; ++p) {
      ASSERT_EQ(clear.rgba[4 * p + 3], d.values[p] ? 255 : 0) << "pixel " << p;
      ASSERT_EQ(opaque.rgba[4 * p + 3], 255);
      for (int c = 0; c < 3; ++c) ASSERT_EQ(clear.rgba[4 * p + c], opaque.rgba[4 * p + c]);
    }
  }
}

TEST(CliOutputs, AMeshSceneIsOpaqueWhereTheMeshIs) {
  const fs::path dir = scratchDir("mesh");
  const std::string scene = shellQuote(std::string(LOOKOUT_TEST_DATA) + "/tetra.obj");
  const CommandResult r = runCommand("render --scene " + scene +
                                         " --size 64x48 --background transparent --out t.png "
                                         "--depth-out d.png --index-out i.u32",
                                     dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const io::PngImage clear = io::readPng((dir / "t.png").string());
  const Gray16 d = readGray16(readBytes(dir / "d.png"));
  size_t drawn = 0;
  for (size_t p = 0; p < size_t(kW) * kH; ++p) {
    ASSERT_EQ(clear.rgba[4 * p + 3], d.values[p] ? 255 : 0) << "pixel " << p;
    drawn += d.values[p] != 0;
  }
  EXPECT_GT(drawn, 50u);
  for (const uint32_t i : indicesOf(dir / "i.u32")) ASSERT_EQ(i, kEmpty) << "a mesh has no index";
}

TEST(CliOutputs, APathWritesNumberedDepthAndIndexFiles) {
  const fs::path dir = scratchDir("path");
  writePoints(dir / "p.xyz", kKnown);
  std::ofstream(dir / "walk.txt") << "forward 0\nforward 0.5\n";
  const CommandResult r = runCommand("render --scene p.xyz " + kView +
                                         " --path walk.txt --out f.png --depth-out "
                                         "d.png --index-out i.u32 --shade edl",
                                     dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* name :
       {"f_0001.png", "f_0002.png", "d_0001.png", "d_0002.png", "i_0001.u32", "i_0002.u32"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  EXPECT_FALSE(fs::exists(dir / "d_0003.png"));
  // The second frame is half a unit ahead: the farthest point (9.5) half a unit nearer.
  const Gray16 a = readGray16(readBytes(dir / "d_0001.png"));
  const Gray16 b = readGray16(readBytes(dir / "d_0002.png"));
  EXPECT_NEAR(std::stod(a.texts.at("depth_far")) - std::stod(b.texts.at("depth_far")), 0.5, 1e-4);
  EXPECT_EQ(indicesOf(dir / "i_0001.u32")[at(10, 10)], 0u);
}

TEST(CliOutputs, StreamedChunksGiveGlobalIndices) {
  const fs::path dir = scratchDir("stream");
  // Enough points for several chunks of 2, each on its own pixel, the later ones nearer where
  // they share one.
  std::vector<Known> points = kKnown;
  for (uint32_t i = 0; i < 20; ++i) points.push_back({2 + 3 * i, 44, 4.0 + 0.1 * i});
  points.push_back({10, 10, 1.5});  // nearer than point 0, in the last chunk
  writePoints(dir / "p.xyz", points);
  const std::string base = "render --scene p.xyz " + kView + " --raster compute --out c.png ";
  ASSERT_EQ(runCommand(base + "--stream never --index-out whole.u32", dir.string()).exitCode, 0);
  setenv("LOOKOUT_STREAM_CHUNK_POINTS", "2", 1);
  const CommandResult r =
      runCommand(base + "--stream always --index-out streamed.u32", dir.string());
  unsetenv("LOOKOUT_STREAM_CHUNK_POINTS");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::vector<uint32_t> streamed = indicesOf(dir / "streamed.u32");
  EXPECT_EQ(streamed, indicesOf(dir / "whole.u32"));
  EXPECT_EQ(streamed[at(10, 10)], uint32_t(points.size() - 1));
  EXPECT_EQ(streamed[at(50, 12)], 4u);
  EXPECT_EQ(streamed[at(2 + 3 * 19, 44)], uint32_t(kKnown.size() + 19));
}

TEST(CliOutputs, EyeDomeLightingDarkensOnlyBesideANearerPoint) {
  const fs::path dir = scratchDir("edl");
  // Two 3x3 squares side by side: A (z 4) covering columns 19..21, B (z 8) 21..23 (A in front at
  // 21). B's column 22 has A's pixels as neighbours; its column 23 and A do not.
  writePoints(dir / "p.xyz", {{20, 20, 4.0}, {22, 20, 8.0}});
  const std::string base = "render --scene p.xyz " + kCamera + " --point-size 3 ";
  ASSERT_EQ(runCommand(base + "--out plain.png", dir.string()).exitCode, 0);
  const CommandResult r = runCommand(base + "--shade edl --out edl.png", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const io::PngImage plain = io::readPng((dir / "plain.png").string());
  const io::PngImage edl = io::readPng((dir / "edl.png").string());
  const auto red = [](const io::PngImage& im, uint32_t x, uint32_t y) {
    return im.rgba[4 * at(x, y)];
  };
  for (uint32_t y = 19; y <= 21; ++y) {
    EXPECT_LT(red(edl, 22, y), red(plain, 22, y)) << "row " << y;
    EXPECT_EQ(red(edl, 23, y), red(plain, 23, y)) << "row " << y;
    for (uint32_t x = 19; x <= 21; ++x) EXPECT_EQ(red(edl, x, y), red(plain, x, y));
  }
  EXPECT_EQ(red(edl, 0, 0), red(plain, 0, 0));
}

TEST(CliOutputs, BadValuesAreUsageErrors) {
  const fs::path dir = scratchDir("errors");
  const CommandResult shade = runCommand("render --shade phong --out x.png", dir.string());
  EXPECT_EQ(shade.exitCode, 64);
  EXPECT_EQ(shade.err,
            "lookout: --shade: expected none, edl or edl:STRENGTH[,RADIUS], got 'phong'\n");
  const CommandResult radius = runCommand("render --shade edl:1,40 --out x.png", dir.string());
  EXPECT_EQ(radius.exitCode, 64);
  EXPECT_EQ(radius.err, "lookout: --shade: expected RADIUS in 1..16 pixels, got 'edl:1,40'\n");
  const CommandResult observer =
      runCommand("render --observer --depth-out d.png --out x.png", dir.string());
  EXPECT_EQ(observer.exitCode, 64);
  EXPECT_NE(observer.err.find("--observer: not with --depth-out"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  const CommandResult background =
      runCommand("render --background clear --out x.png", dir.string());
  EXPECT_EQ(background.exitCode, 64);
  EXPECT_NE(background.err.find("or transparent, got 'clear'"), std::string::npos)
      << background.err;
}

}  // namespace
}  // namespace lookout::test
