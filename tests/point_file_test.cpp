// Point and sphere file loaders (host/scene/point_file): each format's happy path, every error
// with its exact line or byte, and malformed input that must only ever throw PointFileError.
#include <gtest/gtest.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "scene/point_file.h"
#include "support/bytes.h"
#include "support/errors.h"
#include "support/scratch.h"

namespace lookout::scene {
namespace {

namespace fs = std::filesystem;

const std::string kData = LOOKOUT_TEST_DATA;

std::span<const std::byte> bytesOf(std::string_view s) {
  return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

using test::Bytes;
using test::scratchFile;
using test::writeBytes;
constexpr auto& errorOf = test::errorOf<PointFileError>;

void expectPoint(const glm::vec4& p, float x, float y, float z, float w = 1.0f) {
  EXPECT_EQ(p.x, x);
  EXPECT_EQ(p.y, y);
  EXPECT_EQ(p.z, z);
  EXPECT_EQ(p.w, w);
}

const char* kBinaryHeader =
    "ply\n"
    "format binary_little_endian 1.0\n"
    "element vertex 2\n"
    "property float x\n"
    "property float y\n"
    "property float z\n"
    "end_header\n";

// --- text ----------------------------------------------------------------------------------

TEST(PointText, SpaceSeparatedRowsGiveW1) {
  const auto p = parsePointText("1 2 3\n-4.5\t5e-1  6\n", "t.xyz");
  ASSERT_EQ(p.size(), 2u);
  expectPoint(p[0], 1, 2, 3);
  expectPoint(p[1], -4.5f, 0.5f, 6);
}

TEST(PointText, CommasAndMixedSeparatorsAccepted) {
  const auto p = parsePointText("1,2,3\n4, 5 ,6\n7 8,9\n+1,.5,5.\n", "t.csv");
  ASSERT_EQ(p.size(), 4u);
  expectPoint(p[1], 4, 5, 6);
  expectPoint(p[2], 7, 8, 9);
  expectPoint(p[3], 1, 0.5f, 5);
}

TEST(PointText, CommentsAndBlankLinesSkipped) {
  const auto p =
      parsePointText("# header comment\n\n   \n  # indented\n1 2 3 # trailing\n4 5 6#x\n", "t.xyz");
  ASSERT_EQ(p.size(), 2u);
  expectPoint(p[0], 1, 2, 3);
  expectPoint(p[1], 4, 5, 6);
}

TEST(PointText, FirstLineOfWordsIsHeader) {
  EXPECT_EQ(parsePointText("x,y,z\n1,2,3\n", "t.csv").size(), 1u);
  EXPECT_EQ(parsePointText("# comment first\n\"X\" \"Y\" \"Z\"\n1 2 3\n", "t.csv").size(), 1u);
}

TEST(PointText, HeaderNamesTheColumnsAndOthersAreSkipped) {
  // lookout cull's own CSV reads back: index is skipped, x y z are taken by name.
  const auto p = parsePointText("index,x,y,z\n0,1,2,3\n7,4,5,6\n", "t.csv");
  ASSERT_EQ(p.size(), 2u);
  expectPoint(p[0], 1, 2, 3);
  expectPoint(p[1], 4, 5, 6);
  const auto q = parsePointText("Z Y X\n1 2 3\n", "t.xyz");
  ASSERT_EQ(q.size(), 1u);
  expectPoint(q[0], 3, 2, 1);
}

TEST(PointText, WordsAfterFirstDataLineAreAnError) {
  EXPECT_EQ(errorOf([] { parsePointText("x y z\n1 2 3\nx y z\n", "t.xyz"); }),
            "t.xyz:3: 'x' is not a number");
}

TEST(PointText, FirstLineMixingWordsAndNumbersIsAnError) {
  EXPECT_EQ(errorOf([] { parsePointText("id 1 2\n", "t.xyz"); }), "t.xyz:1: 'id' is not a number");
}

TEST(PointText, CrlfLineEndingsAccepted) {
  const auto p = parsePointText("x,y,z\r\n1,2,3\r\n4,5,6\r\n", "t.csv");
  ASSERT_EQ(p.size(), 2u);
  expectPoint(p[1], 4, 5, 6);
}

TEST(PointText, Utf8BomAccepted) {
  const auto p = parsePointText(
      "\xEF\xBB\xBF"
      "1 2 3\n",
      "t.xyz");
  ASSERT_EQ(p.size(), 1u);
  expectPoint(p[0], 1, 2, 3);
}

TEST(PointText, LastLineWithoutNewline) {
  EXPECT_EQ(parsePointText("1 2 3\n4 5 6", "t.xyz").size(), 2u);
}

TEST(PointText, NanAndInfAccepted) {
  const auto p = parsePointText("nan 1 2\n-inf INF Infinity\nNaN -nan 0\n", "t.xyz");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_TRUE(std::isnan(p[0].x));
  EXPECT_EQ(p[1].x, -std::numeric_limits<float>::infinity());
  EXPECT_EQ(p[1].z, std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(p[2].x) && std::isnan(p[2].y));
}

TEST(PointText, ValuesTooSmallForFloatBecomeZero) {
  const auto p = parsePointText("1e-50 -1e-50 1e-40\n", "t.xyz");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].x, 0.0f);
  EXPECT_TRUE(std::signbit(p[0].y));
  EXPECT_GT(p[0].z, 0.0f);  // a denormal, kept
}

TEST(PointText, EmptyInputGivesZeroPoints) {
  EXPECT_TRUE(parsePointText("", "t.xyz").empty());
  EXPECT_TRUE(parsePointText("\xEF\xBB\xBF# only a comment\n\n", "t.xyz").empty());
  EXPECT_TRUE(parsePointText("x y z\n", "t.xyz").empty());
}

TEST(PointText, WrongFieldCountNamesLineAndCount) {
  EXPECT_EQ(errorOf([] { parsePointText("# c\n1 2 3\n1 2\n", "t.xyz"); }),
            "t.xyz:3: expected 3 numbers (x y z), found 2");
  EXPECT_EQ(errorOf([] { parsePointText("1,2,3,4,5\n", "t.csv"); }),
            "t.csv:1: expected 3, 4, 6 or 7 numbers (x y z [intensity] [r g b]), found 5");
  EXPECT_EQ(errorOf([] { parsePointText("1 2 3 4 5 6\n1 2 3\n", "t.xyz"); }),
            "t.xyz:2: expected 6 numbers (x y z r g b), found 3");
}

TEST(PointText, BadNumberNamesValue) {
  EXPECT_EQ(errorOf([] { parsePointText("1 2 3\n1.0abc 2 3\n", "t.xyz"); }),
            "t.xyz:2: '1.0abc' is not a number");
  EXPECT_EQ(errorOf([] { parsePointText("1 2 3\n1 2 +-3\n", "t.xyz"); }),
            "t.xyz:2: '+-3' is not a number");
  EXPECT_EQ(errorOf([] { parsePointText("1 2 3\n1 2 0x10\n", "t.xyz"); }),
            "t.xyz:2: '0x10' is not a number");
}

TEST(PointText, FloatOverflowIsAnError) {
  EXPECT_EQ(errorOf([] { parsePointText("1 2 3\r\n4 -1e40 6\r\n", "t.xyz"); }),
            "t.xyz:2: '-1e40' is out of range for float");
}

TEST(PointText, EmptyCsvFieldIsAnError) {
  EXPECT_EQ(errorOf([] { parsePointText("1,,2,3\n", "t.csv"); }),
            "t.csv:1: empty field (a ',' with no value beside it)");
  EXPECT_EQ(errorOf([] { parsePointText("1,2,3,\n", "t.csv"); }),
            "t.csv:1: empty field (a ',' with no value beside it)");
}

TEST(PointText, ControlBytesEscapedSoMessageIsOneLine) {
  const std::string text(
      "1 2 \x01\x7f"
      "3\n",
      8);
  EXPECT_EQ(errorOf([&] { parsePointText(text, "t.xyz"); }),
            "t.xyz:1: '\\x01\\x7f3' is not a number");
}

TEST(PointText, DataFilesLoad) {
  const auto xyz = loadPoints(kData + "/points.xyz");
  ASSERT_EQ(xyz.size(), 3u);
  expectPoint(xyz[1], 1.5f, -2, 300);
  expectPoint(xyz[2], -0.25f, 4, 5);
  const auto csv = loadPoints(kData + "/points.csv");
  ASSERT_EQ(csv.size(), 2u);
  expectPoint(csv[1], 4, 5, 6);
}

// --- spheres -------------------------------------------------------------------------------

TEST(SphereText, FourFieldsGiveCentreAndRadius) {
  const auto s = loadSpheres(kData + "/spheres.txt");
  ASSERT_EQ(s.size(), 2u);
  expectPoint(s[0], 0, 0, 0, 1);
  expectPoint(s[1], -2, 1.4142135f, 2, 0.25f);
}

TEST(SphereText, ZeroRadiusAndNonFiniteCentreAccepted) {
  const auto s = parseSphereText("x,y,z,r\nnan 0 0 0\n", "s.csv");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(std::isnan(s[0].x));
  EXPECT_EQ(s[0].w, 0.0f);
}

TEST(SphereText, ThreeFieldsIsAnError) {
  EXPECT_EQ(errorOf([] { parseSphereText("0 0 0 1\n1 2 3\n", "s.txt"); }),
            "s.txt:2: expected 4 numbers (x y z r), found 3");
}

TEST(SphereText, NegativeRadiusIsAnError) {
  EXPECT_EQ(errorOf([] { parseSphereText("0 0 0 1\n0 0 0 -0.5\n", "s.txt"); }),
            "s.txt:2: radius '-0.5' must be finite and >= 0");
}

TEST(SphereText, NonFiniteRadiusIsAnError) {
  EXPECT_EQ(errorOf([] { parseSphereText("0 0 0 inf\n", "s.txt"); }),
            "s.txt:1: radius 'inf' must be finite and >= 0");
  EXPECT_EQ(errorOf([] { parseSphereText("0 0 0 nan\n", "s.txt"); }),
            "s.txt:1: radius 'nan' must be finite and >= 0");
}

TEST(SphereText, PlyFileRejectedForSpheres) {
  EXPECT_EQ(errorOf([] { loadSpheres(kData + "/tetra_ascii.ply"); }),
            kData +
                "/tetra_ascii.ply: spheres are read from text only (x y z r per line), not "
                "PLY or .f32");
}

// --- PLY -----------------------------------------------------------------------------------

TEST(Ply, AsciiWithNormalsAndFacesAfterVertices) {
  const auto p = loadPoints(kData + "/tetra_ascii.ply");
  ASSERT_EQ(p.size(), 4u);
  expectPoint(p[1], 1, 0, 0);
  expectPoint(p[3], 0, 0, 1);
}

TEST(Ply, AsciiWithFaceElementBeforeVertices) {
  const std::string ply =
      "ply\r\nformat ascii 1.0\r\nobj_info odd order\r\n"
      "element face 2\r\nproperty list uchar uint vertex_indices\r\nproperty uchar flags\r\n"
      "element vertex 2\r\nproperty double z\r\nproperty double y\r\nproperty double x\r\n"
      "end_header\r\n"
      "3 0 1 1 7\r\n0 9\r\n"
      "1 2 3\r\n\r\n4 5 nan\r\n";
  const auto p = parsePly(bytesOf(ply), "a.ply");
  ASSERT_EQ(p.size(), 2u);
  expectPoint(p[0], 3, 2, 1);
  EXPECT_TRUE(std::isnan(p[1].x));
  EXPECT_EQ(p[1].z, 4.0f);
}

TEST(Ply, BinaryFloatWithExtraPropertiesAndFacesAfter) {
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\ncomment extra properties are skipped\n"
      "element vertex 2\nproperty float x\nproperty float nx\nproperty float y\n"
      "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n");
  b.le(1.0f).le(9.0f).le(2.0f).le(3.0f).le(uint8_t(255)).le(uint8_t(0)).le(uint8_t(7));
  b.le(-4.0f).le(9.0f).le(5.5f).le(6.0f).le(uint8_t(1)).le(uint8_t(2)).le(uint8_t(3));
  b.le(uint8_t(3)).le(int32_t(0)).le(int32_t(1)).le(int32_t(0));
  const auto p = parsePly(b.span(), "b.ply");
  ASSERT_EQ(p.size(), 2u);
  expectPoint(p[0], 1, 2, 3);
  expectPoint(p[1], -4, 5.5f, 6);
}

TEST(Ply, BinaryDouble) {
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float64 x\n"
      "property float64 y\nproperty float64 z\nproperty float64 confidence\nend_header\n");
  b.le(0.1).le(-2.0).le(1e30).le(0.5);
  const auto p = parsePly(b.span(), "d.ply");
  ASSERT_EQ(p.size(), 1u);
  expectPoint(p[0], 0.1f, -2, 1e30f);
}

TEST(Ply, BinaryWithListElementsBeforeVertices) {
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\n"
      "element face 2\nproperty list uchar int vertex_indices\nproperty float quality\n"
      "element edge 1\nproperty list int16 uint8 ends\n"
      "element vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n");
  b.le(uint8_t(3)).le(int32_t(0)).le(int32_t(1)).le(int32_t(2)).le(0.5f);
  b.le(uint8_t(0)).le(0.25f);
  b.le(int16_t(2)).le(uint8_t(0)).le(uint8_t(1));
  b.xyz(1, 2, 3).xyz(4, 5, 6);
  const auto p = parsePly(b.span(), "f.ply");
  ASSERT_EQ(p.size(), 2u);
  expectPoint(p[0], 1, 2, 3);
  expectPoint(p[1], 4, 5, 6);
}

TEST(Ply, EveryScalarTypeNameHasItsSize) {
  // One skipped property of each type between x and y: wrong sizes would misplace y and z.
  Bytes b;
  b.text("ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n");
  for (const char* t :
       {"char", "uchar", "short", "ushort", "int", "uint", "float", "double", "int8", "uint8",
        "int16", "uint16", "int32", "uint32", "float32", "float64"})
    b.text(std::string("property ") + t + " skip_" + t + "\n");
  b.text("property float32 y\nproperty double z\nend_header\n");
  b.le(1.0f);
  b.le(int8_t(-1)).le(uint8_t(1)).le(int16_t(-1)).le(uint16_t(1)).le(int32_t(-1));
  b.le(uint32_t(1)).le(9.0f).le(9.0).le(int8_t(-1)).le(uint8_t(1)).le(int16_t(-1));
  b.le(uint16_t(1)).le(int32_t(-1)).le(uint32_t(1)).le(9.0f).le(9.0);
  b.le(2.0f).le(3.0);
  const auto p = parsePly(b.span(), "t.ply");
  ASSERT_EQ(p.size(), 1u);
  expectPoint(p[0], 1, 2, 3);
}

TEST(Ply, ZeroVerticesGiveZeroPoints) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  EXPECT_TRUE(parsePly(bytesOf(ply), "z.ply").empty());
}

TEST(Ply, BinaryTruncatedNamesByteAndVerticesRead) {
  Bytes b;
  b.text(kBinaryHeader).xyz(1, 2, 3).xyz(4, 5, 6);
  const size_t header = std::strlen(kBinaryHeader);
  ASSERT_EQ(header, 115u);
  const size_t cut = header + 12 + 7;  // the second vertex is cut after 7 of its 12 bytes
  EXPECT_EQ(errorOf([&] { parsePly(b.first(cut), "cut.ply"); }),
            "cut.ply: byte 134: data ends after 1 of 2 vertices");
}

TEST(Ply, BinaryTruncatedInsideListElementBeforeVertices) {
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\nelement face 2\n"
      "property list uchar int vertex_indices\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n");
  const size_t header = b.data.size();
  b.le(uint8_t(3)).le(int32_t(0)).le(int32_t(1)).le(int32_t(2));
  b.le(uint8_t(200)).le(int32_t(0));  // claims 200 indices, holds 1
  EXPECT_EQ(errorOf([&] { parsePly(b.span(), "f.ply"); }),
            "f.ply: byte " + std::to_string(header + 13 + 5) +
                ": data ends after 1 of 2 'face' elements");
}

TEST(Ply, LyingVertexCountRejectedBeforeAllocating) {
  // 10^18 vertices of 12 bytes cannot be in a file of three. Were they allocated first, the test
  // would see std::length_error or bad_alloc instead of a PointFileError.
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000000000\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n");
  b.xyz(1, 2, 3).xyz(4, 5, 6).xyz(7, 8, 9);
  EXPECT_EQ(errorOf([&] { parsePly(b.span(), "lie.ply"); }),
            "lie.ply: byte " + std::to_string(b.data.size()) +
                ": data ends after 3 of 1000000000000000000 vertices");
}

TEST(Ply, AsciiTruncatedNamesLineAndVerticesRead) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 1000000000000000000\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n1 2 3\n4 5 6\n";
  EXPECT_EQ(errorOf([&] { parsePly(bytesOf(ply), "a.ply"); }),
            "a.ply:10: data ends after 2 of 1000000000000000000 vertices");
}

TEST(Ply, AsciiWrongValueCountNamesLine) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n1 2 3\n4 5\n";
  EXPECT_EQ(errorOf([&] { parsePly(bytesOf(ply), "a.ply"); }),
            "a.ply:9: vertex 1 ends before property z (2 values on the line)");
  const std::string extra =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n1 2 3 4\n";
  EXPECT_EQ(errorOf([&] { parsePly(bytesOf(extra), "a.ply"); }),
            "a.ply:8: vertex 0 has 4 values; its properties take 3");
}

TEST(Ply, AsciiBadNumberNamesLineAndValue) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n1 2e99 3\n";
  EXPECT_EQ(errorOf([&] { parsePly(bytesOf(ply), "a.ply"); }),
            "a.ply:8: '2e99' is out of range for float");
}

TEST(Ply, BinaryDoubleOverflowIsAnError) {
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\n"
      "property double y\nproperty double z\nend_header\n");
  const size_t header = b.data.size();
  b.le(1.0).le(1e300).le(3.0);
  EXPECT_EQ(errorOf([&] { parsePly(b.span(), "d.ply"); }),
            "d.ply: byte " + std::to_string(header + 8) +
                ": vertex 0 y = 1e+300 is out of range "
                "for float");
}

TEST(Ply, MissingCoordinateRejected) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float z\n"
      "end_header\n1 2\n";
  EXPECT_EQ(errorOf([&] { parsePly(bytesOf(ply), "m.ply"); }),
            "m.ply:3: vertex element has no property y");
}

TEST(Ply, IntegerCoordinateAccepted) {
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty int x\n"
      "property float y\nproperty short z\nend_header\n");
  b.le(int32_t(-70000)).le(0.5f).le(int16_t(-3));
  const auto p = parsePly(b.span(), "i.ply");
  ASSERT_EQ(p.size(), 1u);
  expectPoint(p[0], -70000.0f, 0.5f, -3.0f);
}

TEST(Ply, ListCoordinateRejected) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property list uchar float z\nend_header\n";
  EXPECT_EQ(errorOf([&] { parsePly(bytesOf(ply), "l.ply"); }),
            "l.ply:6: vertex property z is a list; need a scalar type");
}

TEST(Ply, BinaryNegativeListCountIsAnError) {
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\nelement face 1\n"
      "property list int int vertex_indices\nelement vertex 0\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n");
  const size_t header = b.data.size();
  b.le(int32_t(-3));
  EXPECT_EQ(errorOf([&] { parsePly(b.span(), "n.ply"); }),
            "n.ply: byte " + std::to_string(header) + ": negative list count -3 in face 0");
}

TEST(Ply, HeaderErrorsNameTheLine) {
  EXPECT_EQ(errorOf([] { parsePly(bytesOf("PLY\n"), "h.ply"); }),
            "h.ply:1: not a PLY file (the first line is not 'ply')");
  EXPECT_EQ(errorOf([] { parsePly({}, "h.ply"); }),
            "h.ply:1: not a PLY file (the first line is not 'ply')");
  EXPECT_EQ(
      errorOf([] { parsePly(bytesOf("ply\nformat ascii 1.0\nelement vertex 1\n"), "h.ply"); }),
      "h.ply:4: the PLY header has no end_header line");
  EXPECT_EQ(
      errorOf([] { parsePly(bytesOf("ply\nformat ascii 1.0\nproperty float x\n"), "h.ply"); }),
      "h.ply:3: property before any element");
  EXPECT_EQ(errorOf([] {
              parsePly(bytesOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\n"),
                       "h.ply");
            }),
            "h.ply:4: unknown property type 'half'");
  EXPECT_EQ(errorOf([] { parsePly(bytesOf("ply\nelement face 0\nend_header\n"), "h.ply"); }),
            "h.ply:3: the PLY header has no format line");
  EXPECT_EQ(errorOf([] {
              parsePly(bytesOf("ply\nformat ascii 1.0\nelement face 0\nend_header\n"), "h.ply");
            }),
            "h.ply:4: the PLY header declares no vertex element");
}

TEST(Ply, AutoDetectsPlyByMagicWhateverTheExtension) {
  Bytes b;
  b.text(kBinaryHeader).xyz(1, 2, 3).xyz(4, 5, 6);
  const fs::path path = scratchFile("point_file", "binary_ply_named.txt");
  writeBytes(path, b.span());
  const auto p = loadPoints(path.string());
  ASSERT_EQ(p.size(), 2u);
  expectPoint(p[1], 4, 5, 6);
}

// --- .f32 ----------------------------------------------------------------------------------

TEST(F32, RawTriplesLoadByExtension) {
  Bytes b;
  b.xyz(1, 2, 3).xyz(-1, std::numeric_limits<float>::quiet_NaN(), 1e-3f);
  // The extension is matched case-insensitively.
  const fs::path path = scratchFile("point_file", "points.F32");
  writeBytes(path, b.span());
  const auto p = loadPoints(path.string());
  ASSERT_EQ(p.size(), 2u);
  expectPoint(p[0], 1, 2, 3);
  EXPECT_TRUE(std::isnan(p[1].y));
  EXPECT_EQ(p[1].z, 1e-3f);
  EXPECT_EQ(p[1].w, 1.0f);
}

TEST(F32, EmptyGivesZeroPoints) {
  EXPECT_TRUE(parseF32({}, "e.f32").empty());
}

TEST(F32, SizeNotMultipleOf12NamesSizeAndTrailingBytes) {
  Bytes b;
  b.xyz(1, 2, 3).xyz(4, 5, 6).le(7.0f);
  EXPECT_EQ(errorOf([&] { parseF32(b.span(), "p.f32"); }),
            "p.f32: byte 24: size 28 bytes is not a multiple of 12 (float32 x y z): 4 trailing "
            "bytes");
}

// --- files ---------------------------------------------------------------------------------

TEST(PointFile, MissingFileNamesPathAndReason) {
  const std::string path = kData + "/no_such_file.xyz";
  EXPECT_EQ(errorOf([&] { loadPoints(path); }), path + ": cannot open: No such file or directory");
  EXPECT_EQ(errorOf([&] { loadSpheres(path); }), path + ": cannot open: No such file or directory");
}

TEST(PointFile, DirectoryIsAnErrorNotACrash) {
  EXPECT_EQ(errorOf([&] { loadPoints(kData); }), kData + ": is a directory, not a file");
}

TEST(PointFile, ExplicitFormatOverridesExtension) {
  EXPECT_EQ(errorOf([] { loadPoints(kData + "/points.xyz", PointFileFormat::Ply); }),
            kData + "/points.xyz:1: not a PLY file (the first line is not 'ply')");
}

TEST(PointFile, EmptyTextFileGivesZeroPoints) {
  const fs::path path = scratchFile("point_file", "empty.xyz");
  writeBytes(path, "");
  EXPECT_TRUE(loadPoints(path.string()).empty());
}

// --- malformed input never crashes -----------------------------------------------------------

// Returns normally or throws PointFileError with a one-line message; anything else (another
// exception, a crash, a sanitizer report) fails the test.
template <class F>
void expectOnlyPointFileError(F&& f, const std::string& what) {
  try {
    f();
  } catch (const PointFileError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": unexpected " << e.what();
  }
}

TEST(PointFileFuzz, RandomInputsOnlyReturnOrThrowPointFileError) {
  const auto start = std::chrono::steady_clock::now();
  std::mt19937 rng(12345);
  // Pieces that reach deep into the parsers, mixed with raw bytes.
  const std::vector<std::string> pieces = {"ply\n",
                                           "format ascii 1.0\n",
                                           "format binary_little_endian 1.0\n",
                                           "element vertex ",
                                           "element face ",
                                           "property float x\n",
                                           "property double y\n",
                                           "property float z\n",
                                           "property list uchar int i\n",
                                           "property list int float l\n",
                                           "end_header\n",
                                           "1",
                                           "-",
                                           "e",
                                           "9999999999",
                                           "nan",
                                           "inf",
                                           ".",
                                           ",",
                                           " ",
                                           "\t",
                                           "\r\n",
                                           "\n",
                                           "#",
                                           "x"};
  for (int i = 0; i < 4000; ++i) {
    std::string s;
    const int n = int(rng() % 24);
    for (int k = 0; k < n; ++k) {
      if (rng() % 3 == 0)
        s += char(rng() & 0xff);
      else
        s += pieces[rng() % pieces.size()];
    }
    expectOnlyPointFileError([&] { parsePly(bytesOf(s), "fuzz.ply"); },
                             "ply #" + std::to_string(i));
    expectOnlyPointFileError([&] { parsePointText(s, "fuzz.xyz"); }, "text #" + std::to_string(i));
    expectOnlyPointFileError([&] { parseSphereText(s, "fuzz.txt"); }, "sph #" + std::to_string(i));
    expectOnlyPointFileError([&] { parseF32(bytesOf(s), "fuzz.f32"); },
                             "f32 #" + std::to_string(i));
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(PointFileFuzz, TruncatedAndCorruptedPlyOnlyThrowPointFileError) {
  const auto start = std::chrono::steady_clock::now();
  Bytes binary;
  binary.text(
      "ply\nformat binary_little_endian 1.0\nelement face 2\n"
      "property list uchar int vertex_indices\nelement vertex 3\nproperty double x\n"
      "property float y\nproperty float z\nproperty uchar red\nend_header\n");
  binary.le(uint8_t(3)).le(int32_t(0)).le(int32_t(1)).le(int32_t(2));
  binary.le(uint8_t(1)).le(int32_t(2));
  for (int v = 0; v < 3; ++v) binary.le(double(v)).le(1.0f).le(2.0f).le(uint8_t(v));
  ASSERT_EQ(parsePly(binary.span(), "ok.ply").size(), 3u);
  Bytes ascii;
  ascii.text(
      "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
      "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "end_header\n3 0 1 1\n1 2 3\n4 5 6\n");
  ASSERT_EQ(parsePly(ascii.span(), "ok.ply").size(), 2u);

  std::mt19937 rng(777);
  for (const Bytes* valid : {&binary, &ascii}) {
    for (size_t cut = 0; cut < valid->data.size(); ++cut)
      expectOnlyPointFileError([&] { parsePly(valid->first(cut), "cut.ply"); },
                               "cut at " + std::to_string(cut));
    for (int i = 0; i < 1000; ++i) {
      std::vector<std::byte> bad = valid->data;
      for (int flips = 1 + int(rng() % 4); flips > 0; --flips)
        bad[rng() % bad.size()] = std::byte(rng() & 0xff);
      bad.resize(rng() % (bad.size() + 1));
      expectOnlyPointFileError([&] { parsePly(bad, "bad.ply"); }, "corrupt #" + std::to_string(i));
    }
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

}  // namespace
}  // namespace lookout::scene
