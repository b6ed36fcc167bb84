// Point clouds as scenes (host/scene/point_cloud, text_points, color_mode, fit): text rows with
// colours and intensity, chunked reading in bounded memory, the origin of large coordinates,
// the --color ramps and the fitted camera.
#include <gtest/gtest.h>

#include "math/camera.h"
#include "scene/color_mode.h"
#include "scene/fit.h"
#include "scene/point_cloud.h"
#include "scene/point_reader.h"
#include "support/bytes.h"
#include "support/errors.h"
#include "support/point_chunks.h"
#include "support/scratch.h"

#include <cmath>

namespace lookout::scene {
namespace {

using test::Bytes;

using test::errorOf;

PointChunk readText(const std::string& text) {
  const Bytes bytes = Bytes().text(text);
  PointReader r = PointReader::fromMemory(bytes.span(), "t.xyz", PointFileFormat::Text);
  return test::readEveryChunk(r, 3);
}

// --- text ----------------------------------------------------------------------------------

TEST(TextPoints, SixColumnsAreXyzAndIntegerColours) {
  const PointChunk c = readText("1 2 3 255 0 10\n4 5 6 0 128 255\n");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.colors, (std::vector<uint32_t>{0xFF0A00FFu, 0xFFFF8000u}));
  EXPECT_TRUE(c.intensity.empty());
}

TEST(TextPoints, ColoursWithADecimalPointAreZeroToOne) {
  // The first coloured row decides: "1.0" makes every colour of the file 0-1, so "1" is 255.
  const PointChunk c = readText("0 0 0 1.0 0.5 0\n0 0 0 1 0 0.2\n");
  EXPECT_EQ(c.colors, (std::vector<uint32_t>{0xFF0080FFu, 0xFF3300FFu}));
}

TEST(TextPoints, FourAndSevenColumnsCarryIntensity) {
  EXPECT_EQ(readText("1 2 3 0.75\n").intensity, (std::vector<float>{0.75f}));
  const PointChunk pts = readText("2\n1 2 3 -1200 10 20 30\n4 5 6 7 1 2 3\n");  // .pts: a count
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts.intensity, (std::vector<float>{-1200.0f, 7.0f}));
  EXPECT_EQ(pts.colors[1], 0xFF030201u);
}

TEST(TextPoints, HeaderNamesColumnsInAnyOrder) {
  const PointChunk c =
      readText("//Intensity,B,G,R,Z,Y,X,Classification,extra\n5,3,2,1,9,8,7,6,0\n");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.points[0], glm::vec4(7, 8, 9, 1));
  EXPECT_EQ(c.colors, (std::vector<uint32_t>{0xFF030201u}));
  EXPECT_EQ(c.intensity, (std::vector<float>{5.0f}));
  EXPECT_EQ(c.classification, (std::vector<uint8_t>{6}));
}

TEST(TextPoints, ColourOutsideItsRangeNamesLineAndValue) {
  EXPECT_EQ(errorOf([] { readText("0 0 0 1 2 3\n0 0 0 1 256 3\n"); }),
            "t.xyz:2: colour '256' is not an integer 0..255 (this file's colours are 0-255 "
            "integers, as its first coloured row's; write 0-1 floats with a '.')");
  EXPECT_EQ(errorOf([] { readText("0 0 0 0.5 0 0\n0 0 0 2 0 0\n"); }),
            "t.xyz:2: colour '2' is outside 0..1 (this file's colours are 0-1 floats, as its "
            "first coloured row's)");
}

TEST(TextPoints, LargeCoordinatesAreReadInDouble) {
  // 4200000.37 as float is 4200000.5: read through double, relative to the origin, it stays.
  const auto path = test::scratchFile("cloud", "geo.xyz");
  test::writeBytes(path, Bytes().text("500000.25 4200000.37 10\n500002.25 4200004.37 12\n").span());
  const LoadedPoints l = loadPointScene(path.string());
  EXPECT_EQ(l.scene.origin, glm::dvec3(500001, 4200002, 11));  // the bounds' centre, rounded
  EXPECT_NEAR(l.scene.origin.y + double(l.scene.points[0].y), 4200000.37, 1e-6);
  EXPECT_NEAR(l.scene.origin.x + double(l.scene.points[1].x), 500002.25, 1e-6);
}

TEST(TextPoints, SmallCoordinatesKeepOriginZero) {
  const auto path = test::scratchFile("cloud", "small.xyz");
  test::writeBytes(path, Bytes().text("1 2 3\n-60000 0 0.5\n").span());
  const LoadedPoints l = loadPointScene(path.string());
  EXPECT_EQ(l.scene.origin, glm::dvec3(0.0));
  EXPECT_EQ(l.scene.points[1], glm::vec4(-60000, 0, 0.5f, 1));
  EXPECT_EQ(l.scene.boundsMin, glm::vec3(-60000, 0, 0.5f));
  EXPECT_EQ(l.scene.boundsMax, glm::vec3(1, 2, 3));
}

// --- chunks and memory -----------------------------------------------------------------------

TEST(PointReader, BinaryReadingHoldsOneBufferWhateverTheFileSize) {
  // 400k points (4.8 MB) in chunks of 1000: the reader's buffer stays at its 1 MiB block.
  Bytes b;
  for (int i = 0; i < 400000; ++i) b.le(float(i)).le(float(-i)).le(0.5f);
  const auto path = test::scratchFile("cloud", "big.f32");
  test::writeBytes(path, b.span());
  PointReader r = PointReader::open(path.string());
  EXPECT_EQ(r.info().count, 400000u);
  uint64_t n = 0;
  size_t most = 0;
  for (PointChunk c; r.next(c, 1000);) {
    ASSERT_LE(c.size(), 1000u);
    ASSERT_EQ(c.points.front().x, float(n));
    n += c.size();
    most = std::max(most, r.bufferBytes());
  }
  EXPECT_EQ(n, 400000u);
  EXPECT_LE(most, size_t(1) << 20);
  EXPECT_GT(most, 0u);
}

TEST(PointReader, TextIsReadInChunksToo) {
  std::string text;
  for (int i = 0; i < 5000; ++i) text += std::to_string(i) + " 0 0\n";
  const Bytes bytes = Bytes().text(text);
  PointReader r = PointReader::fromMemory(bytes.span(), "t.xyz");
  PointChunk c;
  uint64_t chunks = 0;
  while (r.next(c, 64)) ++chunks;
  EXPECT_EQ(chunks, (5000u + 63) / 64);
  EXPECT_EQ(r.pointsRead(), 5000u);
}

TEST(PointReader, FloatFileOriginIsExact) {
  // Float positions: the origin is chosen after reading and subtracted in double, exactly.
  Bytes b;
  b.le(500000.0f).le(4200000.0f).le(0.0f).le(500064.0f).le(4200128.0f).le(1.0f);
  const auto path = test::scratchFile("cloud", "geo.f32");
  test::writeBytes(path, b.span());
  const LoadedPoints l = loadPointScene(path.string());
  EXPECT_EQ(l.scene.origin, glm::dvec3(500032, 4200064, 1));  // round(0.5) is 1
  EXPECT_EQ(l.scene.points[0], glm::vec4(-32, -64, -1, 1));
  EXPECT_EQ(l.scene.points[1], glm::vec4(32, 64, 0, 1));
}

TEST(PointReader, OriginOnlyForLargeCoordinates) {
  EXPECT_EQ(chooseOrigin({{-65535, 0, 0}, {10, 10, 10}}), glm::dvec3(0.0));
  EXPECT_EQ(chooseOrigin({{0, 0, 0}, {10, 65536, 10}}), glm::dvec3(5, 32768, 5));
}

// --- colours -------------------------------------------------------------------------------

PointScene sceneWith(size_t n) {
  PointScene s;
  s.name = "s";
  for (size_t i = 0; i < n; ++i) s.points.emplace_back(0.0f, float(i), 0.0f, 1.0f);
  return s;
}

TEST(ColorMode, ParsesEveryModeAndNamesABadOne) {
  EXPECT_EQ(parseColorMode("class").kind, ColorKind::Class);
  const ColorMode solid = parseColorMode("solid:1,0.5,0");
  EXPECT_EQ(solid.kind, ColorKind::Solid);
  EXPECT_EQ(solid.solid, 0xFF0080FFu);
  EXPECT_EQ(errorOf([] { parseColorMode("rainbow"); }),
            "--color: expected file, depth, height, intensity, class or solid:r,g,b, got "
            "'rainbow'");
  EXPECT_EQ(errorOf([] { parseColorMode("solid:1,2,0"); }),
            "--color: expected file, depth, height, intensity, class or solid:r,g,b, got "
            "'solid:1,2,0' ('2' is not a number in 0..1)");
  EXPECT_EQ(errorOf([] { parseColorMode("solid:1,0"); }),
            "--color: expected file, depth, height, intensity, class or solid:r,g,b, got "
            "'solid:1,0' (solid needs r,g,b)");
}

TEST(ColorMode, AutoIsFileColoursWhereThereAreSomeElseDepth) {
  PointScene s = sceneWith(2);
  EXPECT_EQ(applyColorMode(s, {}, {0, 1, 0}), ColorKind::Depth);
  EXPECT_TRUE(s.colors.empty());
  s.fileColors = {1u, 2u};
  EXPECT_EQ(applyColorMode(s, {}, {0, 1, 0}), ColorKind::File);
  EXPECT_EQ(s.colors, s.fileColors);
  EXPECT_EQ(applyColorMode(s, parseColorMode("depth"), {0, 1, 0}), ColorKind::Depth);
  EXPECT_TRUE(s.colors.empty());
}

TEST(ColorMode, MissingAttributeNamesWhatTheSceneHas) {
  PointScene s = sceneWith(1);
  s.classification = {2};
  EXPECT_EQ(errorOf([&] {
              applyColorMode(s, parseColorMode("intensity"), {0, 1, 0});
            }),
            "--color intensity: s has no intensity (it has classification)");
  EXPECT_EQ(errorOf([&] {
              applyColorMode(s, parseColorMode("file"), {0, 1, 0});
            }),
            "--color file: s has no colours (it has classification)");
}

TEST(ColorMode, HeightRampSpansThePercentilesAlongWorldUp) {
  // Heights 0..100 along y: the 1st percentile is 1 and the 99th 99; 0 clamps to the first
  // stop, 50 is the middle stop, 100 clamps to the last.
  PointScene s = sceneWith(101);
  applyColorMode(s, parseColorMode("height"), {0, 2, 0});
  EXPECT_EQ(s.colors[0], 0xFF540144u);    // (68, 1, 84)
  EXPECT_EQ(s.colors[50], 0xFF8C9121u);   // (33, 145, 140)
  EXPECT_EQ(s.colors[100], 0xFF25E7FDu);  // (253, 231, 37)
  // Along x every height is 0: an empty range is the middle of the ramp.
  applyColorMode(s, parseColorMode("height"), {1, 0, 0});
  EXPECT_EQ(s.colors[7], 0xFF8C9121u);
}

TEST(ColorMode, HeightRampInterpolatesBetweenStops) {
  // t = 1/8: halfway between (68,1,84) and (59,82,139).
  EXPECT_EQ(heightRamp(0.125f), packRgba(64, 42, 112));  // 63.5, 41.5, 111.5 round up
}

TEST(ColorMode, IntensityIsGreyBetweenPercentiles) {
  PointScene s = sceneWith(101);
  for (int i = 0; i <= 100; ++i) s.intensity.push_back(float(i * 10));
  applyColorMode(s, parseColorMode("intensity"), {0, 1, 0});
  EXPECT_EQ(s.colors[0], packRgba(0, 0, 0));
  EXPECT_EQ(s.colors[50], packRgba(128, 128, 128));  // (500 - 10) / 980 * 255 = 127.5
  EXPECT_EQ(s.colors[100], packRgba(255, 255, 255));
}

TEST(ColorMode, ClassAndSolid) {
  PointScene s = sceneWith(3);
  s.classification = {2, 9, 200};
  applyColorMode(s, parseColorMode("class"), {0, 1, 0});
  EXPECT_EQ(s.colors, (std::vector<uint32_t>{packRgba(166, 118, 60), packRgba(40, 100, 230),
                                             packRgba(255, 255, 255)}));
  applyColorMode(s, parseColorMode("solid:0,0,1"), {0, 1, 0});
  EXPECT_EQ(s.colors, std::vector<uint32_t>(3, 0xFFFF0000u));
}

TEST(Percentile, ExactBelowTheSampleAndIgnoresNan) {
  std::vector<float> v;
  for (int i = 100; i >= 0; --i) v.push_back(float(i));
  v.push_back(NAN);
  EXPECT_EQ(percentile(v, 0.0), 0.0);
  EXPECT_EQ(percentile(v, 0.01), 1.0);
  EXPECT_EQ(percentile(v, 0.99), 99.0);
  EXPECT_EQ(percentile({}, 0.5), 0.0);
}

// --- the fitted camera ----------------------------------------------------------------------

TEST(Fit, StrayPointsDoNotStretchTheBounds) {
  std::vector<glm::vec4> points;
  for (int i = 0; i < 1000; ++i)
    points.emplace_back(float(i % 10), float(i % 7), float(i % 5), 1.0f);
  points.emplace_back(1e6f, -1e6f, 1e6f, 1.0f);  // one stray point
  points.emplace_back(NAN, 0.0f, 0.0f, 1.0f);
  const auto b = robustBounds(points, {});
  ASSERT_TRUE(b);
  EXPECT_EQ(b->min, glm::dvec3(0, 0, 0));
  EXPECT_EQ(b->max, glm::dvec3(9, 6, 4));
}

TEST(Fit, ScanBoundsOfAFileMatchTheLoadedScene) {
  // A file read once in small chunks: the whole box, and the percentile box of all its points
  // (fewer than the sample's size, so exact), in the file's coordinates.
  std::string text;
  for (int i = 0; i < 1000; ++i)
    text += std::to_string(500000 + i % 10) + " " + std::to_string(i % 7) + " 1\n";
  text += "9e6 0 0\n";  // a stray point
  const Bytes bytes = Bytes().text(text);
  PointReader r = PointReader::fromMemory(bytes.span(), "s.xyz");
  const FileBounds b = scanBounds(r, 64);
  EXPECT_EQ(b.points, 1001u);
  EXPECT_EQ(b.all.min, glm::dvec3(500000, 0, 0));
  EXPECT_EQ(b.all.max, glm::dvec3(9e6, 6, 1));
  EXPECT_EQ(b.robust.min, glm::dvec3(500000, 0, 1));
  EXPECT_EQ(b.robust.max, glm::dvec3(500009, 6, 1));
}

TEST(Fit, ObjectSpheresCountWhole) {
  const auto b = robustBounds({}, {glm::vec4(10, 0, 0, 2), glm::vec4(-1, 1, 1, 0.5f)});
  ASSERT_TRUE(b);
  EXPECT_EQ(b->min, glm::dvec3(-1.5, -2, -2));
  EXPECT_EQ(b->max, glm::dvec3(12, 2, 2));
  EXPECT_FALSE(robustBounds({}, {}));
}

TEST(Fit, SphereTouchesTheNarrowerSideOfTheView) {
  // A cube of side 2 at (5, 5, 5): radius sqrt 3. Landscape 16:9 at 60 degrees vertical: the
  // vertical half-angle (30) is the narrower, so distance = sqrt 3 / sin 30 = 2 sqrt 3.
  const Camera direction = makeCamera({0, 0, 0}, {0, 0, 1});
  const Fit f = fitCamera({{4, 4, 4}, {6, 6, 6}}, direction, M_PI / 3, 16.0 / 9.0);
  EXPECT_DOUBLE_EQ(f.radius, std::sqrt(3.0));
  EXPECT_NEAR(f.distance, 2.0 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(f.camera.eye.x, 5.0, 1e-12);
  EXPECT_NEAR(f.camera.eye.z, 5.0 - 2.0 * std::sqrt(3.0), 1e-12);
  EXPECT_EQ(f.camera.R, direction.R);
  // Portrait 1:2: the horizontal half-angle atan(tan 30 / 2) is narrower.
  const Fit p = fitCamera({{4, 4, 4}, {6, 6, 6}}, direction, M_PI / 3, 0.5);
  EXPECT_NEAR(p.distance, std::sqrt(3.0) / std::sin(std::atan(std::tan(M_PI / 6) / 2)), 1e-12);
}

TEST(Fit, OnePointIsASphereOfRadiusOne) {
  const Camera direction = makeCamera({0, 0, 0}, {1, 0, 0});
  const Fit f = fitCamera({{3, 3, 3}, {3, 3, 3}}, direction, M_PI / 2, 1.0);
  EXPECT_EQ(f.radius, 1.0);
  EXPECT_NEAR(f.camera.eye.x, 3.0 - std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace lookout::scene
