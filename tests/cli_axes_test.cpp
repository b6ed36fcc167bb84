// A file's axes (docs/conventions.md, "A file's axes"): each format drawn the way its own
// convention says, from files written here byte by byte from the format's specification; the
// views a user names; view matrices from OpenGL and OpenCV against their own projections.
#include "io/png_write.h"
#include "support/bytes.h"
#include "support/files.h"
#include "support/run_command.h"
#include "support/scratch.h"

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

// --- reading the image --------------------------------------------------------------------

struct Blob {
  double col = 0, row = 0;  // centroid
  int minRow = 1 << 30, maxRow = -1, minCol = 1 << 30, maxCol = -1;
  size_t n = 0;
};

// The pixels whose colour is near `rgb` (0-255 as in the PNG).
Blob blobOf(const io::PngImage& img, glm::ivec3 rgb) {
  Blob b;
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x) {
      const uint8_t* p = &img.rgba[(size_t(y) * img.width + x) * 4];
      if (std::abs(p[0] - rgb.r) > 40 || std::abs(p[1] - rgb.g) > 40 || std::abs(p[2] - rgb.b) > 40)
        continue;
      b.col += x;
      b.row += y;
      b.minRow = std::min(b.minRow, int(y));
      b.maxRow = std::max(b.maxRow, int(y));
      b.minCol = std::min(b.minCol, int(x));
      b.maxCol = std::max(b.maxCol, int(x));
      ++b.n;
    }
  if (b.n) {
    b.col /= double(b.n);
    b.row /= double(b.n);
  }
  return b;
}

const glm::ivec3 kRed{255, 0, 0}, kBlue{0, 0, 255}, kWhite{255, 255, 255};
const char* const kOnBlack = " --background 0,0,0 --point-size 3";

// --- LAS 1.2 (ASPRS LAS Specification 1.2, 2008: the public header block, point format 2) -----

struct LasPoint {
  glm::dvec3 p;
  glm::ivec3 rgb;
};

constexpr double kScale = 0.01;
const glm::dvec3 kOffset{500000, 4200000, 100};  // UTM metres: easting, northing, height

Bytes lasFile(const std::vector<LasPoint>& pts) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const LasPoint& q : pts) {
    lo = glm::min(lo, q.p);
    hi = glm::max(hi, q.p);
  }
  Bytes b;
  b.text("LASF").le(uint16_t(0)).le(uint16_t(0));  // signature, file source ID, global encoding
  b.zeros(16);                                     // project GUID
  b.le(uint8_t(1)).le(uint8_t(2));                 // version 1.2
  b.fixed("lookout test", 32).fixed("cli_axes_test", 32);
  b.le(uint16_t(1)).le(uint16_t(2024));   // creation day, year
  b.le(uint16_t(227)).le(uint32_t(227));  // header size, offset to point data
  b.le(uint32_t(0));                      // no variable length records
  b.le(uint8_t(2)).le(uint16_t(26));      // point format 2: 20 bytes + RGB
  b.le(uint32_t(pts.size()));
  b.le(uint32_t(pts.size())).zeros(16);  // by return: all first returns
  for (int a = 0; a < 3; ++a) b.le(kScale);
  for (int a = 0; a < 3; ++a) b.le(kOffset[a]);
  for (int a = 0; a < 3; ++a) b.le(hi[a]).le(lo[a]);  // max X, min X, max Y, ...
  EXPECT_EQ(b.size(), 227u);
  for (const LasPoint& q : pts) {
    for (int a = 0; a < 3; ++a) b.le(int32_t(std::llround((q.p[a] - kOffset[a]) / kScale)));
    b.le(uint16_t(0)).le(uint8_t(0x09)).le(uint8_t(2));  // intensity, return 1 of 1, ground
    b.le(uint8_t(0)).le(uint8_t(0)).le(uint16_t(0));     // scan angle, user data, source ID
    for (int c = 0; c < 3; ++c) b.le(uint16_t(q.rgb[c] * 257));
  }
  return b;
}

// The survey: an "F" of white points lying on the ground (stem along north, bars to
// the east), a red pole standing at its north-east corner, a blue block at its south-west.
std::vector<LasPoint> survey() {
  std::vector<LasPoint> pts;
  const glm::dvec3 o = kOffset;
  const auto white = [&](double e, double n) { pts.push_back({o + glm::dvec3(e, n, 0), kWhite}); };
  for (double n = 0; n <= 8.001; n += 0.25) white(0, n);     // the stem
  for (double e = 0.25; e <= 5.001; e += 0.25) white(e, 8);  // the top bar
  for (double e = 0.25; e <= 3.001; e += 0.25) white(e, 4);  // the middle bar
  for (double z = 0; z <= 6.001; z += 0.2) pts.push_back({o + glm::dvec3(8, 10, z), kRed});
  for (double e = 0; e <= 1.001; e += 0.25)
    for (double n = 0; n <= 1.001; n += 0.25)
      for (double z = 0; z <= 1.001; z += 0.5)
        pts.push_back({o + glm::dvec3(-4 + e, -3 + n, z), kBlue});
  return pts;
}

fs::path writeSurvey(const fs::path& dir) {
  const fs::path p = dir / "survey.las";
  writeBytes(p, lasFile(survey()).span());
  return p;
}

// "fit     eye (x, y, z) target (x, y, z): ..."
std::pair<glm::dvec3, glm::dvec3> fitLine(const std::string& out) {
  const size_t at = out.find("fit     eye (");
  EXPECT_NE(at, std::string::npos) << out;
  glm::dvec3 e(0), t(0);
  if (at != std::string::npos) {
    EXPECT_EQ(std::sscanf(out.c_str() + at, "fit     eye (%lf, %lf, %lf) target (%lf, %lf, %lf)",
                          &e.x, &e.y, &e.z, &t.x, &t.y, &t.z),
              6)
        << out;
  }
  return {e, t};
}

CommandResult render(const fs::path& dir, const std::string& args) {
  const CommandResult r = runCommand("render " + args + kOnBlack, dir.string());
  EXPECT_EQ(r.exitCode, 0) << args << "\n" << r.err;
  return r;
}

TEST(CliAxes, ALasWithNoCameraIsSeenFromAboveUprightAndNotMirrored) {
  const fs::path dir = scratchDir("las_default");
  writeSurvey(dir);
  const CommandResult r = render(dir, "--scene survey.las --size 160x120 --out d.png");
  EXPECT_TRUE(contains(r.out, "axes    right-handed, z up (LAS); --up / --handedness to change"))
      << r.out;
  const auto [eye, target] = fitLine(r.out);
  EXPECT_GT(eye.z, target.z + 1.0) << "the fitted eye is above the data";
  const io::PngImage img = io::readPng((dir / "d.png").string());
  const Blob pole = blobOf(img, kRed), block = blobOf(img, kBlue), ground = blobOf(img, kWhite);
  ASSERT_GT(pole.n, 0u);
  ASSERT_GT(block.n, 0u);
  ASSERT_GT(ground.n, 0u);
  EXPECT_GT(pole.col, block.col) << "the north-east pole right of the south-west block";
  EXPECT_LT(pole.row, block.row) << "and beyond it";
  EXPECT_GT(pole.maxRow - pole.minRow, 3 * (pole.maxCol - pole.minCol))
      << "the pole is upright in the image";
  EXPECT_LT(pole.minRow, ground.minRow) << "the pole stands up above the ground";
}

// Top view, orthographic: a map. Image column (x - target.x)/W + 1/2 of the width, row
// 1/2 - (y - target.y)/H of the height (H = W height/width): east right, north up.
TEST(CliAxes, TopOrthoIsAMapOnThePredictedPixels) {
  const fs::path dir = scratchDir("las_top");
  writeSurvey(dir);
  const double W = 24.0, w = 160, h = 120, H = W * h / w;
  const CommandResult r =
      render(dir, "--scene survey.las --view top --ortho 24 --size 160x120 --out t.png");
  const auto [eye, target] = fitLine(r.out);
  EXPECT_NEAR(eye.x, target.x, 1e-9);
  EXPECT_NEAR(eye.y, target.y, 1e-9);
  EXPECT_GT(eye.z, target.z) << "looking down";
  const io::PngImage img = io::readPng((dir / "t.png").string());
  const auto pixel = [&](double e, double n) {
    const double x = kOffset.x + e - target.x, y = kOffset.y + n - target.y;
    return glm::dvec2((x / W + 0.5) * w, (0.5 - y / H) * h);
  };
  const auto colourAt = [&](glm::dvec2 p) {
    const uint8_t* q = &img.rgba[(size_t(p.y) * img.width + size_t(p.x)) * 4];
    return glm::ivec3(q[0], q[1], q[2]);
  };
  // The F's corners and the pole (seen end on, from above) where the formula puts them.
  for (const auto& [e, n] : {std::pair{0.0, 0.0}, {0.0, 8.0}, {5.0, 8.0}, {3.0, 4.0}})
    EXPECT_EQ(colourAt(pixel(e, n)), kWhite) << e << "," << n;
  EXPECT_EQ(colourAt(pixel(8, 10)), kRed);
  // Readable, not mirrored: the bars run right of the stem, the top bar above the middle one.
  EXPECT_LT(pixel(0, 8).x, pixel(5, 8).x);
  EXPECT_LT(pixel(5, 8).y, pixel(3, 4).y);
  const Blob pole = blobOf(img, kRed), block = blobOf(img, kBlue);
  EXPECT_GT(pole.col, block.col);
  EXPECT_LT(pole.row, block.row) << "north up";
}

TEST(CliAxes, HandednessLeftOnARightHandedFileIsItsMirror) {
  const fs::path dir = scratchDir("las_mirror");
  writeSurvey(dir);
  render(dir, "--scene survey.las --view top --size 96x72 --out right.png");
  const CommandResult r =
      render(dir, "--scene survey.las --view top --handedness left --size 96x72 --out left.png");
  EXPECT_TRUE(contains(r.out, "axes    left-handed, z up (--handedness)")) << r.out;
  const io::PngImage a = io::readPng((dir / "right.png").string());
  const io::PngImage b = io::readPng((dir / "left.png").string());
  // Left-handed z up: forward is -y, so the top view has north down: the map flipped top to
  // bottom, east still right.
  const Blob poleA = blobOf(a, kRed), poleB = blobOf(b, kRed);
  const Blob blockA = blobOf(a, kBlue), blockB = blobOf(b, kBlue);
  EXPECT_LT(poleA.row, blockA.row);
  EXPECT_GT(poleB.row, blockB.row);
  EXPECT_NEAR(poleA.col - blockA.col, poleB.col - blockB.col, 1.0);
  EXPECT_NEAR(poleA.row - a.height / 2.0, b.height / 2.0 - poleB.row, 1.5);
}

// Two markers one unit along the file's right (+x) and up axes, seen from the file's front with
// the camera options in the file's coordinates (World Up left to default: the file's up).
struct Expect {
  int rightSign, upSign;  // +1: the x marker right of the centre, the up marker above it
};

void expectMarkers(const fs::path& dir, const std::string& file, const std::string& camera,
                   Expect e, const std::string& extra = "") {
  static int renders = 0;
  const std::string png = "markers" + std::to_string(renders++) + ".png";
  const CommandResult r = render(dir, "--scene " + file + " " + camera + extra +
                                          " --color solid:1,1,1 --size 64x48 --out " + png);
  const io::PngImage img = io::readPng((dir / png).string());
  // Only the two markers are drawn: one on the horizontal through the centre, one on the
  // vertical.
  bool right = false, left = false, above = false, below = false;
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x) {
      const uint8_t* p = &img.rgba[(size_t(y) * img.width + x) * 4];
      if (p[0] < 40 && p[1] < 40 && p[2] < 40) continue;  // the background
      const int dx = int(x) - 32, dy = int(y) - 24;
      if (std::abs(dy) <= 2 && dx > 5) right = true;
      if (std::abs(dy) <= 2 && dx < -5) left = true;
      if (std::abs(dx) <= 2 && dy < -5) above = true;
      if (std::abs(dx) <= 2 && dy > 5) below = true;
    }
  EXPECT_EQ(right, e.rightSign > 0) << file << " " << camera << extra << "\n" << r.out;
  EXPECT_EQ(left, e.rightSign < 0) << file << " " << camera << extra;
  EXPECT_EQ(above, e.upSign > 0) << file << " " << camera << extra;
  EXPECT_EQ(below, e.upSign < 0) << file << " " << camera << extra;
}

TEST(CliAxes, LasIsRightHandedZUpAndUpRotates) {
  const fs::path dir = scratchDir("las_markers");
  const glm::ivec3 w = kWhite;
  writeBytes(
      dir / "m.las",
      lasFile({{kOffset + glm::dvec3(1, 0, 0), w}, {kOffset + glm::dvec3(0, 0, 1), w}}).span());
  // From the south looking north: east is right, up is up.
  const std::string south = "--eye 500000,4199995,100 --target 500000,4200000,100";
  expectMarkers(dir, "m.las", south, {+1, +1});
  // The mirror, when told the file is left-handed.
  expectMarkers(dir, "m.las", south, {-1, +1}, " --handedness left");
  // --up -z turns the file upside down: a rotation (both flip), not a mirror.
  expectMarkers(dir, "m.las", south, {-1, -1}, " --up -z");
}

TEST(CliAxes, TextIsRightHandedZUp) {
  const fs::path dir = scratchDir("text");
  writeText(dir / "m.xyz", "1 0 0\n0 0 1\n");
  const CommandResult r = render(dir, "--scene m.xyz --size 32x24 --out a.png");
  EXPECT_TRUE(contains(r.out, "axes    right-handed, z up (text)")) << r.out;
  expectMarkers(dir, "m.xyz", "--eye 0,-5,0 --target 0,0,0", {+1, +1});
  // A file that states its axes is read with them: the article's world, looking down +z.
  writeText(dir / "s.txt", "# axes: left-handed, y up\n1 0 0\n0 1 0\n");
  expectMarkers(dir, "s.txt", "--eye 0,0,-5 --target 0,0,0", {+1, +1});
}

// PLY 1.0 (Turk, "The PLY Polygon File Format"): ASCII, x y z floats. Stanford's scans and the
// tools that write PLY (Blender, MeshLab) are right-handed, y up, looking down -z from +z.
TEST(CliAxes, PlyIsRightHandedYUp) {
  const fs::path dir = scratchDir("ply");
  writeText(dir / "m.ply",
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
            "property float z\nend_header\n1 0 0\n0 1 0\n");
  expectMarkers(dir, "m.ply", "--eye 0,0,5 --target 0,0,0", {+1, +1});
  // A binary little-endian PLY, z up as a scan's, told so.
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n");
  b.le(1.0f).le(0.0f).le(0.0f).le(0.0f).le(0.0f).le(1.0f);
  writeBytes(dir / "z.ply", b.span());
  expectMarkers(dir, "z.ply", "--eye 0,-5,0 --target 0,0,0", {+1, +1}, " --up z");
}

// .f32 is lookout's own (raw little-endian float32 x y z): the article's world, left-handed y
// up, whose front looks down +z.
TEST(CliAxes, F32IsTheArticlesWorld) {
  const fs::path dir = scratchDir("f32");
  Bytes b;
  b.le(1.0f).le(0.0f).le(0.0f).le(0.0f).le(1.0f).le(0.0f);
  writeBytes(dir / "m.f32", b.span());
  expectMarkers(dir, "m.f32", "--eye 0,0,-5 --target 0,0,0", {+1, +1});
}

// OBJ (Wavefront's Advanced Visualizer manual, Appendix B1): v x y z, f with counter-clockwise
// vertices facing the viewer. Right-handed, y up, as Blender and Maya write it; a triangle at +x
// and one at +y, both facing +z, seen from +z.
TEST(CliAxes, ObjIsRightHandedYUpAndKeepsItsFront) {
  const fs::path dir = scratchDir("obj");
  writeText(dir / "m.obj",
            "v 0.8 -0.2 0\nv 1.2 -0.2 0\nv 1.0 0.2 0\n"
            "v -0.2 0.8 0\nv 0.2 0.8 0\nv 0 1.2 0\n"
            "f 1 2 3\nf 4 5 6\n");
  expectMarkers(dir, "m.obj", "--eye 0,0,5 --target 0,0,0", {+1, +1});
}

// --color height is along the file's up (World Up's default): seen from above, the F on the
// ground is viridis' bottom at its south and its north end alike, the pole's top its top.
TEST(CliAxes, HeightIsAlongTheFilesUp) {
  const fs::path dir = scratchDir("las_height");
  writeSurvey(dir);
  const double W = 24.0, w = 160, h = 120, H = W * h / w;
  const CommandResult r = render(
      dir, "--scene survey.las --color height --view top --ortho 24 --size 160x120 --out h.png");
  const glm::dvec3 target = fitLine(r.out).second;
  const io::PngImage img = io::readPng((dir / "h.png").string());
  const auto colourAt = [&](double e, double n) {
    const double x = kOffset.x + e - target.x, y = kOffset.y + n - target.y;
    const size_t col = size_t((x / W + 0.5) * w), row = size_t((0.5 - y / H) * h);
    const uint8_t* q = &img.rgba[(row * img.width + col) * 4];
    return glm::ivec3(q[0], q[1], q[2]);
  };
  for (const glm::ivec3 ground : {colourAt(0, 0), colourAt(0, 8), colourAt(5, 8)})
    EXPECT_EQ(ground, glm::ivec3(68, 1, 84));            // viridis at t = 0
  EXPECT_EQ(colourAt(8, 10), glm::ivec3(253, 231, 37));  // t = 1
}

// A streamed file is mapped chunk by chunk as the whole file is: the same image.
TEST(CliAxes, AStreamedLasIsMappedAsTheWholeFile) {
  const fs::path dir = scratchDir("las_stream");
  writeSurvey(dir);
  render(dir, "--scene survey.las --stream never --size 80x60 --out whole.png");
  setenv("LOOKOUT_STREAM_CHUNK_POINTS", "7", 1);
  const CommandResult r =
      render(dir, "--scene survey.las --stream always --size 80x60 --out s.png");
  unsetenv("LOOKOUT_STREAM_CHUNK_POINTS");
  EXPECT_TRUE(contains(r.out, "streamed in chunks of 7")) << r.out;
  EXPECT_TRUE(contains(r.out, "axes    right-handed, z up (LAS)")) << r.out;
  EXPECT_EQ(readText(dir / "whole.png"), readText(dir / "s.png"));
}

// cull's camera options are in the file's coordinates, its CSV in view space (x right, y up).
TEST(CliAxes, CullOfALasTakesTheCameraInTheFilesCoordinates) {
  const fs::path dir = scratchDir("las_cull");
  const glm::ivec3 w = kWhite;
  writeBytes(
      dir / "m.las",
      lasFile({{kOffset + glm::dvec3(1, 0, 0), w}, {kOffset + glm::dvec3(0, 0, 1), w}}).span());
  for (const char* backend : {"cpu", "gpu"}) {
    const CommandResult r =
        runCommand(std::string("cull --points m.las --backend ") + backend +
                       " --eye 500000,4199995,100 --target 500000,4200000,100 --out v.csv",
                   dir.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "axes    right-handed, z up (LAS)")) << r.out;
    EXPECT_EQ(readText(dir / "v.csv"), "index,x,y,z\n0,1,0,5\n1,0,1,5\n") << backend;
  }
}

// A camera file written for a z-up LAS renders the same PNG again.
TEST(CliAxes, ACameraFileOfAZUpLasRoundTrips) {
  const fs::path dir = scratchDir("las_camera");
  writeSurvey(dir);
  render(dir, "--scene survey.las --yaw 30 --size 80x60 --out a.png --camera-out a.json");
  const std::string json = readText(dir / "a.json");
  const CommandResult b = render(dir, "--scene survey.las --camera a.json --out b.png");
  EXPECT_FALSE(contains(b.out, "fit ")) << b.out;
  EXPECT_EQ(readText(dir / "a.png"), readText(dir / "b.png"));
  // The record is in the file's coordinates: the eye is above the ground, near the survey.
  float ex = 0, ey = 0, ez = 0;
  const size_t at = json.find("\"eye\": [");
  ASSERT_NE(at, std::string::npos) << json;
  ASSERT_EQ(std::sscanf(json.c_str() + at, "\"eye\": [%f, %f, %f]", &ex, &ey, &ez), 3) << json;
  EXPECT_GT(ez, 100.0f);
  EXPECT_NEAR(ex, 500000.0f, 100.0f);
  EXPECT_NEAR(ey, 4200000.0f, 100.0f);
}

// --- view matrices from other tools -------------------------------------------------------

// One point of a right-handed z-up file (text), a camera given as the tool's own extrinsic,
// and the pixel the tool's own projection gives for it.
struct Extrinsic {
  glm::dvec3 x, y, z;  // the camera's axes in the file's coordinates (rows of R)
  glm::dvec3 eye;
};

Extrinsic lookingAt(glm::dvec3 eye, glm::dvec3 target) {
  // OpenCV's: z forward, x right, y down (x = y cross z, right-handed).
  Extrinsic e;
  e.eye = eye;
  e.z = glm::normalize(target - eye);
  e.x = glm::normalize(glm::cross(e.z, glm::dvec3(0, 0, 1)));
  e.y = glm::cross(e.z, e.x);
  return e;
}

std::string matrixText(const glm::dvec3 r[3], const glm::dvec3& eye) {
  std::string s;
  char buf[64];
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      std::snprintf(buf, sizeof buf, "%.17g,", r[i][k]);
      s += buf;
    }
    std::snprintf(buf, sizeof buf, "%.17g,", -glm::dot(r[i], eye));  // t = -R C
    s += buf;
  }
  return s + "0,0,0,1";
}

// The pixel whose centre is nearest the drawn point (point size 1: the one drawn pixel).
glm::dvec2 drawnPixel(const fs::path& png) {
  const io::PngImage img = io::readPng(png.string());
  glm::dvec2 sum(0);
  int n = 0;
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x)
      if (img.rgba[(size_t(y) * img.width + x) * 4] > 128) {
        sum += glm::dvec2(x, y);
        ++n;
      }
  EXPECT_EQ(n, 1) << png;
  return n ? sum / double(n) : glm::dvec2(-1);
}

TEST(CliAxes, ViewConventionsProjectAsTheirToolsDo) {
  const fs::path dir = scratchDir("conventions");
  const glm::dvec3 P(1.3, 0.4, 0.9);
  char line[96];
  std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", P.x, P.y, P.z);
  writeText(dir / "p.xyz", line);
  const Extrinsic e = lookingAt({-3, -7, 4}, {0.2, 0.5, 0.1});
  const double W = 96, H = 72, f = (H / 2) / std::tan(glm::radians(30.0));  // fov 60
  const std::string common =
      " --scene p.xyz --size 96x72 --point-size 1 --color solid:1,1,1 --background 0,0,0";

  // OpenCV: x_c = R P + t; u = f x/z + cx, v = f y/z + cy, pixel centres at whole numbers, so
  // the principal point of a W x H image is ((W - 1)/2, (H - 1)/2).
  const glm::dvec3 cv[3] = {e.x, e.y, e.z};
  const glm::dvec3 c(glm::dot(e.x, P - e.eye), glm::dot(e.y, P - e.eye), glm::dot(e.z, P - e.eye));
  const glm::dvec2 uvCv(f * c.x / c.z + (W - 1) / 2, f * c.y / c.z + (H - 1) / 2);
  CommandResult r = runCommand("render --view-convention opencv --view-matrix " +
                                   matrixText(cv, e.eye) + common + " --out cv.png",
                               dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const glm::dvec2 pixCv = drawnPixel(dir / "cv.png");
  EXPECT_LE(std::abs(pixCv.x - uvCv.x), 0.5) << pixCv.x << " vs " << uvCv.x;
  EXPECT_LE(std::abs(pixCv.y - uvCv.y), 0.5) << pixCv.y << " vs " << uvCv.y;

  // OpenGL (gluLookAt's view matrix, gluPerspective): rows right, up, back; NDC x = (f'/aspect)
  // x/-z, y = f' y/-z with f' = cot(fov/2); window x = (ndc + 1) W/2, y from the bottom.
  const glm::dvec3 gl[3] = {e.x, -e.y, -e.z};
  const glm::dvec3 g(glm::dot(gl[0], P - e.eye), glm::dot(gl[1], P - e.eye),
                     glm::dot(gl[2], P - e.eye));
  const double fp = 1 / std::tan(glm::radians(30.0)), aspect = W / H;
  const glm::dvec2 ndc(fp / aspect * g.x / -g.z, fp * g.y / -g.z);
  const glm::dvec2 window((ndc.x + 1) * W / 2, (ndc.y + 1) * H / 2);
  const glm::dvec2 uvGl(window.x - 0.5,
                        (H - window.y) - 0.5);  // the pixel centre, row from the top
  r = runCommand("render --view-convention opengl --view-matrix " + matrixText(gl, e.eye) + common +
                     " --out gl.png",
                 dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const glm::dvec2 pixGl = drawnPixel(dir / "gl.png");
  EXPECT_LE(std::abs(pixGl.x - uvGl.x), 0.5) << pixGl.x << " vs " << uvGl.x;
  EXPECT_LE(std::abs(pixGl.y - uvGl.y), 0.5) << pixGl.y << " vs " << uvGl.y;

  // The same OpenCV matrix read in the article's convention is a mirror in this right-handed
  // file and refused; a true mirror in OpenCV's own convention is refused too.
  r = runCommand("render --view-matrix " + matrixText(cv, e.eye) + common + " --out x.png",
                 dir.string());
  EXPECT_EQ(r.exitCode, 64) << r.out;
  EXPECT_TRUE(contains(r.err, "mirror") || contains(r.err, "det")) << r.err;
  const glm::dvec3 mirrored[3] = {-e.x, e.y, e.z};
  r = runCommand("render --view-convention opencv --view-matrix " + matrixText(mirrored, e.eye) +
                     common + " --out y.png",
                 dir.string());
  EXPECT_EQ(r.exitCode, 64) << r.out;
}

TEST(CliAxes, UpAndHandednessAreForFilesAndChecked) {
  const fs::path dir = scratchDir("errors");
  CommandResult r = runCommand("render --up z --size 16x16 --out a.png", dir.string());
  EXPECT_EQ(r.exitCode, 64);
  EXPECT_TRUE(contains(r.err, "--up/--handedness")) << r.err;
  writeText(dir / "m.xyz", "0 0 0\n");
  r = runCommand("render --scene m.xyz --up w --size 16x16 --out a.png", dir.string());
  EXPECT_EQ(r.exitCode, 64);
  EXPECT_TRUE(contains(r.err, "--up")) << r.err;
  r = runCommand("render --scene m.xyz --view sideways --size 16x16 --out a.png", dir.string());
  EXPECT_EQ(r.exitCode, 64);
  EXPECT_TRUE(contains(r.err, "--view")) << r.err;
}

}  // namespace
}  // namespace lookout::test
