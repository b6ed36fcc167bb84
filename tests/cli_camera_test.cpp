// Cameras in and out of `lookout render`: --camera-out, --camera (the same PNG again), the
// refusals of a bad camera file or matrix, --view-matrix, and --ortho's pixels with both
// rasterizers, in frustum mode too, and top-down.
#include "io/png_write.h"
#include "support/files.h"
#include "support/run_command.h"
#include "support/scratch.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

TEST(CliCamera, AWrittenCameraReadBackRendersTheSamePng) {
  const fs::path dir = scratchDir("roundtrip");
  const CommandResult a = runCommand(
      "render --size 96x64 --fov 50 --near 0.1 --far 40 --yaw 20 --pitch -10 --forward 0.5 "
      "--out a.png --camera-out a.json",
      dir.string());
  ASSERT_EQ(a.exitCode, 0) << a.err;
  const Json j = Json::parse(readText(dir / "a.json"));
  EXPECT_EQ(j["projection"], "perspective");
  EXPECT_EQ(j["fov_degrees"], 50);
  EXPECT_EQ(j["size"], Json::array({96, 64}));
  EXPECT_EQ(j["Tr"].size(), 4u);
  // The size, fov, near and far come from the file.
  const CommandResult b = runCommand("render --camera a.json --out b.png", dir.string());
  ASSERT_EQ(b.exitCode, 0) << b.err;
  EXPECT_EQ(readText(dir / "a.png"), readText(dir / "b.png"));
  // Moves apply after the loaded camera: the same as giving them all at once.
  ASSERT_EQ(
      runCommand("render --camera a.json --roll 15 --rise 0.2 --out c.png", dir.string()).exitCode,
      0);
  ASSERT_EQ(runCommand("render --size 96x64 --fov 50 --near 0.1 --far 40 --yaw 20 --pitch -10 "
                       "--forward 0.5 --roll 15 --rise 0.2 --out d.png",
                       dir.string())
                .exitCode,
            0);
  EXPECT_EQ(readText(dir / "c.png"), readText(dir / "d.png"));
  EXPECT_NE(readText(dir / "a.png"), readText(dir / "c.png"));
}

TEST(CliCamera, AFittedCameraOfAPointFileIsReproducedExactly) {
  const fs::path dir = scratchDir("fitted");
  std::string xyz;
  for (int i = 0; i < 400; ++i)
    xyz += std::to_string(1000 + (i % 20) * 0.37) + " " + std::to_string(-(i / 20) * 0.29) + " " +
           std::to_string(5 + (i % 7) * 0.11) + "\n";
  writeText(dir / "p.xyz", xyz);
  const CommandResult a =
      runCommand("render --scene p.xyz --size 80x60 --out a.png --camera-out a.json", dir.string());
  ASSERT_EQ(a.exitCode, 0) << a.err;
  ASSERT_TRUE(contains(a.out, "fit ")) << a.out;
  const CommandResult b =
      runCommand("render --scene p.xyz --camera a.json --out b.png", dir.string());
  ASSERT_EQ(b.exitCode, 0) << b.err;
  EXPECT_FALSE(contains(b.out, "fit ")) << "a loaded camera is not fitted again";
  EXPECT_EQ(readText(dir / "a.png"), readText(dir / "b.png"));
}

// Exit 64, one `lookout:` line containing every part, and no PNG written.
void expectUsageError(const std::string& args, const fs::path& dir,
                      std::initializer_list<std::string> parts) {
  fs::remove(dir / "x.png");
  const CommandResult r = runCommand(args + " --out x.png", dir.string());
  EXPECT_EQ(r.exitCode, 64) << args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("lookout: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const std::string& p : parts) EXPECT_TRUE(contains(r.err, p)) << args << "\n" << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.png")) << args;
}

TEST(CliCamera, ABadCameraFileIsAUsageErrorNamingTheFieldAndValue) {
  const fs::path dir = scratchDir("badfile");
  ASSERT_EQ(
      runCommand("render --size 32x24 --out a.png --camera-out a.json", dir.string()).exitCode, 0);
  const std::string good = readText(dir / "a.json");
  const auto variant = [&](const std::string& name, const std::string& from,
                           const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from << " in " << good;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    writeText(dir / name, text);
    return name;
  };
  expectUsageError("render --camera " + variant("m.json", "\"eye\"", "\"eye_\""), dir,
                   {"--camera m.json", "'eye'", "missing"});
  expectUsageError(
      "render --camera " + variant("t.json", "\"fov_degrees\": 60", "\"fov_degrees\": \"wide\""),
      dir, {"'fov_degrees'", "\"wide\""});
  expectUsageError("render --camera " +
                       variant("n.json", "\"world_up\": [0, 1, 0]", "\"world_up\": [0, 1e400, 0]"),
                   dir, {"--camera n.json", "1e400"});
  expectUsageError(
      "render --camera " + variant("r.json", "\"up\": [", "\"up\": [0.1, 1, 0], \"x\": ["), dir,
      {"right, up, out", "not the rows of a rotation"});
  expectUsageError(
      "render --camera " + variant("e.json", "\"eye\": [-1, 0, 1]", "\"eye\": [-1, 0, 2]"), dir,
      {"'Tr'", "not at 'eye' (-1, 0, 2)"});
  expectUsageError("render --camera a.json --eye 1,2,3", dir, {"--eye", "--camera"});
  expectUsageError("render --camera a.json --view-matrix 1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1", dir,
                   {"--view-matrix", "--camera"});
  writeText(dir / "p.path", "yaw 10\n");
  expectUsageError("render --path p.path --camera-out c.json", dir, {"--camera-out", "--path"});
}

TEST(CliCamera, AnUnreadableCameraFileIsARuntimeError) {
  const fs::path dir = scratchDir("missing");
  const CommandResult r = runCommand("render --camera nope.json --out x.png", dir.string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "nope.json")) << r.err;
}

TEST(CliCamera, AViewMatrixGivesBackTheEyeAndRotation) {
  const fs::path dir = scratchDir("matrix");
  // The article's camera after "pitch up 45": its Tr, row-major (docs/walkthrough.md).
  const std::string tr =
      "0.7071067811865476,0,0.7071067811865476,0,0.5,0.7071067811865476,-0.5,1,"
      "-0.5,0.7071067811865476,0.5,-1,0,0,0,1";
  const CommandResult r = runCommand(
      "render --size 64x48 --view-matrix " + tr + " --out m.png --camera-out m.json", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json j = Json::parse(readText(dir / "m.json"));
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(j["eye"][i].get<double>(), (std::array<double, 3>{-1, 0, 1})[i], 1e-15);
  EXPECT_NEAR(j["up"][1].get<double>(), 0.7071067811865476, 1e-16);
  // The same from @FILE, numbers separated by white space.
  std::string spaced = tr;
  for (char& c : spaced)
    if (c == ',') c = ' ';
  writeText(dir / "tr.txt", spaced + "\n");
  ASSERT_EQ(
      runCommand("render --size 64x48 --view-matrix @tr.txt --out f.png", dir.string()).exitCode,
      0);
  EXPECT_EQ(readText(dir / "m.png"), readText(dir / "f.png"));
  expectUsageError("render --view-matrix 1,0,0,0,0,1,0,0,0,0,1,0,0,0,0", dir,
                   {"--view-matrix", "16 numbers", "got 15"});
  expectUsageError("render --view-matrix 1,0,0,0,0,-1,0,0,0,0,1,0,0,0,0,1", dir,
                   {"--view-matrix", "mirror"});
  expectUsageError("render --view-matrix 1,0,0,0,0,1,0,0,0,0,1,0,0,0,2,1", dir,
                   {"--view-matrix", "last row", "not a rotation plus a translation"});
  expectUsageError("render --view-matrix 1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,x", dir,
                   {"--view-matrix", "'x'"});
}

// --- --ortho ---------------------------------------------------------------------------------

// The lit pixels of a PNG rendered white on black, as (column, row).
std::set<std::pair<int, int>> litPixels(const fs::path& png) {
  const io::PngImage img = io::readPng(png.string());
  std::set<std::pair<int, int>> lit;
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x) {
      const uint8_t* p = &img.rgba[(size_t(y) * img.width + x) * 4];
      if (p[0] != 0 || p[1] != 0 || p[2] != 0) {
        EXPECT_EQ(p[0], 255) << x << "," << y;
        lit.insert({int(x), int(y)});
      }
    }
  return lit;
}

const char* const kWhiteOnBlack = " --point-size 1 --color solid:1,1,1 --background 0,0,0";

TEST(CliCamera, OrthoPutsViewPointsOnThePredictedPixelsWithBothRasterizers) {
  const fs::path dir = scratchDir("ortho");
  // Camera at the origin looking down +z: view = world. 80x40 pixels, 50 units wide (25 high):
  // column c's centre at x = ((c + 0.5) / 80 - 0.5) 50, row r's at y = (0.5 - (r + 0.5) / 40) 25.
  const std::pair<int, int> pixels[] = {{0, 0}, {79, 39}, {40, 20}, {13, 31}, {66, 4}};
  std::string xyz = "# axes: left-handed, y up\n";  // the article's world
  std::set<std::pair<int, int>> expected;
  int k = 0;
  for (const auto& [c, r] : pixels) {
    const double x = ((c + 0.5) / 80 - 0.5) * 50, y = (0.5 - (r + 0.5) / 40) * 25;
    const double z = 2.0 + 37 * k++;  // the same pixel at any depth
    xyz += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
    expected.insert({c, r});
  }
  xyz += "0 0 -1\n";     // behind the camera: culled, though an ortho view would reach it
  xyz += "25.5 0 10\n";  // beside the view: not drawn
  writeText(dir / "p.xyz", xyz);
  for (const char* raster : {"pipeline", "compute"}) {
    const std::string out = std::string(raster) + ".png";
    const CommandResult r = runCommand(
        "render --scene p.xyz --eye 0,0,0 --target 0,0,1 --ortho 50 --size 80x40 --raster " +
            std::string(raster) + kWhiteOnBlack + " --out " + out + " --stats s.json",
        dir.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(litPixels(dir / out), expected) << raster;
    const Json s = Json::parse(readText(dir / "s.json"));
    EXPECT_EQ(s["stats"]["behind"], 1) << s;
  }
  // Frustum mode: the view's parallel sides cull the point beside it.
  const CommandResult f = runCommand(
      "render --scene p.xyz --eye 0,0,0 --target 0,0,1 --ortho 50 --size 80x40 --mode frustum" +
          std::string(kWhiteOnBlack) + " --out f.png --stats f.json",
      dir.string());
  ASSERT_EQ(f.exitCode, 0) << f.err;
  EXPECT_EQ(litPixels(dir / "f.png"), expected);
  const Json s = Json::parse(readText(dir / "f.json"));
  EXPECT_EQ(s["stats"]["outside_sides"], 1) << s;
  EXPECT_EQ(s["stats"]["kept"], 5) << s;
}

TEST(CliCamera, OrthoTopDownMapsTheGroundWithXRightAndZUp) {
  const fs::path dir = scratchDir("topdown");
  // From 10 above the ground looking along +z, pitched down 90: Out = -y, Up = +z, Right = +x.
  // 100x60 pixels, 50 x 30 units: ground point (x, 0, z) at column (x/50 + 1/2) 100, row
  // (1/2 - z/30) 60. Centres: x = (c + 0.5)/2 - 25, z = 15 - (r + 0.5)/2.
  const std::pair<int, int> pixels[] = {{70, 19}, {5, 55}, {50, 30}};
  std::string xyz = "# axes: left-handed, y up\n";  // the article's world
  std::set<std::pair<int, int>> expected;
  for (const auto& [c, r] : pixels) {
    xyz += std::to_string((c + 0.5) / 2 - 25) + " 0 " + std::to_string(15 - (r + 0.5) / 2) + "\n";
    expected.insert({c, r});
  }
  xyz += "0 11 0\n";  // above the eye: behind the camera
  writeText(dir / "g.xyz", xyz);
  const CommandResult r = runCommand(
      "render --scene g.xyz --eye 0,10,0 --target 0,10,1 --ortho 50 --pitch -90 --size 100x60" +
          std::string(kWhiteOnBlack) + " --out top.png --camera-out top.json",
      dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(litPixels(dir / "top.png"), expected);
  const Json j = Json::parse(readText(dir / "top.json"));
  EXPECT_EQ(j["projection"], "orthographic");
  EXPECT_EQ(j["ortho_width"], 50);
  EXPECT_FALSE(j.contains("fov_degrees"));
  // Read back: the same map.
  ASSERT_EQ(runCommand("render --scene g.xyz --camera top.json" + std::string(kWhiteOnBlack) +
                           " --out again.png",
                       dir.string())
                .exitCode,
            0);
  EXPECT_EQ(readText(dir / "top.png"), readText(dir / "again.png"));
  expectUsageError("render --ortho -3", dir, {"--ortho", "-3"});
}

}  // namespace
}  // namespace lookout::test
