// PLY as other tools write it (host/scene/ply_file.cpp, ply_header.cpp), on files written byte
// by byte here: both binary byte orders with every scalar type and alias, colours as uchar,
// ushort and float under both naming schemes, intensity and classification, any property
// order, obj_info and unknown header lines.
#include <gtest/gtest.h>

#include "scene/point_reader.h"
#include "support/bytes.h"
#include "support/errors.h"
#include "support/point_chunks.h"

namespace lookout::scene {
namespace {

using test::Bytes;

PointChunk readAll(std::span<const std::byte> bytes, std::vector<std::string>* warnings = nullptr) {
  PointReader r = PointReader::fromMemory(bytes, "v.ply");
  PointChunk all = test::readEveryChunk(r, 2);
  if (warnings) *warnings = r.warnings();
  return all;
}

constexpr auto& errorOf = test::errorOf<PointFileError>;

class ByteOrder : public ::testing::TestWithParam<bool> {};

// One skipped property of every type and alias between the coordinates, each coordinate of a
// different type: a wrong size or byte order would misplace everything after it.
TEST_P(ByteOrder, EveryScalarTypeAndAlias) {
  const bool big = GetParam();
  Bytes b;
  b.text(std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
         " 1.0\nobj_info made by hand\nelement vertex 2\n"
         "property char a\nproperty int8 b\nproperty uchar c\nproperty uint8 d\n"
         "property short e\nproperty int16 f\nproperty ushort g\nproperty uint16 h\n"
         "property double x\nproperty int i\nproperty int32 j\nproperty uint k\n"
         "property uint32 l\nproperty float32 y\nproperty float m\nproperty float64 n\n"
         "property int16 z\nend_header\n");
  for (int v = 0; v < 2; ++v) {
    b.put(int8_t(-1), big).put(int8_t(-2), big).put(uint8_t(3), big).put(uint8_t(4), big);
    b.put(int16_t(-5), big).put(int16_t(-6), big).put(uint16_t(7), big).put(uint16_t(8), big);
    b.put(v == 0 ? 1.25 : -1e5, big);
    b.put(int32_t(-9), big).put(int32_t(-10), big).put(uint32_t(11), big).put(uint32_t(12), big);
    b.put(v == 0 ? 2.5f : 0.125f, big);
    b.put(13.0f, big).put(14.0, big);
    b.put(int16_t(v == 0 ? -300 : 7), big);
  }
  const PointChunk c = readAll(b.span());
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[0], glm::vec4(1.25f, 2.5f, -300.0f, 1.0f));
  EXPECT_EQ(c.points[1], glm::vec4(-1e5f, 0.125f, 7.0f, 1.0f));
  EXPECT_TRUE(c.colors.empty());
}

// Colours in three types under both names, alpha included, properties in an odd order.
TEST_P(ByteOrder, ColoursOfEveryTypeAndName) {
  const bool big = GetParam();
  const std::string format = big ? "binary_big_endian" : "binary_little_endian";
  Bytes u8;
  u8.text("ply\nformat " + format +
          " 1.0\nelement vertex 1\nproperty uchar blue\nproperty float z\nproperty uchar red\n"
          "property float y\nproperty uchar green\nproperty float x\nproperty uchar alpha\n"
          "end_header\n");
  u8.put(uint8_t(30), big).put(3.0f, big).put(uint8_t(10), big).put(2.0f, big);
  u8.put(uint8_t(20), big).put(1.0f, big).put(uint8_t(128), big);
  PointChunk c = readAll(u8.span());
  ASSERT_EQ(c.colors.size(), 1u);
  EXPECT_EQ(c.points[0], glm::vec4(1, 2, 3, 1));
  EXPECT_EQ(c.colors[0], 10u | 20u << 8 | 30u << 16 | 128u << 24);

  // ushort 0-65535: 65535 is 255, 257 * 100 is 100; no alpha is opaque.
  Bytes u16;
  u16.text("ply\nformat " + format +
           " 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
           "property ushort diffuse_red\nproperty ushort diffuse_green\nproperty ushort "
           "diffuse_blue\nend_header\n");
  u16.put(0.0f, big).put(0.0f, big).put(0.0f, big);
  u16.put(uint16_t(65535), big).put(uint16_t(25700), big).put(uint16_t(0), big);
  c = readAll(u16.span());
  ASSERT_EQ(c.colors.size(), 1u);
  EXPECT_EQ(c.colors[0], 255u | 100u << 8 | 0u << 16 | 255u << 24);

  // float 0-1: 0.5 rounds to 128; out of range clamps.
  Bytes f;
  f.text("ply\nformat " + format +
         " 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
         "property float red\nproperty float green\nproperty float blue\nend_header\n");
  f.put(0.0f, big).put(0.0f, big).put(0.0f, big).put(0.5f, big).put(1.5f, big).put(-1.0f, big);
  c = readAll(f.span());
  ASSERT_EQ(c.colors.size(), 1u);
  EXPECT_EQ(c.colors[0], 128u | 255u << 8 | 0u << 16 | 255u << 24);
}

TEST_P(ByteOrder, IntensityAndClassification) {
  const bool big = GetParam();
  Bytes b;
  b.text(std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
         " 1.0\nelement vertex 2\nproperty float scalar_intensity\nproperty float x\n"
         "property float y\nproperty float z\nproperty uchar classification\nend_header\n");
  b.put(0.25f, big).put(1.0f, big).put(2.0f, big).put(3.0f, big).put(uint8_t(6), big);
  b.put(900.0f, big).put(4.0f, big).put(5.0f, big).put(6.0f, big).put(uint8_t(2), big);
  const PointChunk c = readAll(b.span());
  EXPECT_EQ(c.intensity, (std::vector<float>{0.25f, 900.0f}));
  EXPECT_EQ(c.classification, (std::vector<uint8_t>{6, 2}));
  EXPECT_EQ(c.points[1], glm::vec4(4, 5, 6, 1));
}

INSTANTIATE_TEST_SUITE_P(Ply, ByteOrder, ::testing::Bool(),
                         [](const auto& p) { return p.param ? "Big" : "Little"; });

TEST(Ply, BigEndianListsBeforeVerticesAreWalked) {
  Bytes b;
  b.text(
      "ply\nformat binary_big_endian 1.0\nelement face 2\nproperty list ushort int idx\n"
      "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n");
  // A count of 0x0102 read little-endian would be 513 entries; big-endian it is 258.
  b.be(uint16_t(0x0102));
  for (int i = 0; i < 0x0102; ++i) b.be(int32_t(i));
  b.be(uint16_t(1)).be(int32_t(7));
  b.be(1.5f).be(-2.0f).be(8.0f);
  const PointChunk c = readAll(b.span());
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.points[0], glm::vec4(1.5f, -2.0f, 8.0f, 1.0f));
}

TEST(Ply, AsciiColoursAndIntensity) {
  const std::string ply =
      "ply\nformat ascii 1.0\ncomment from a scanner\nelement vertex 2\nproperty float x\n"
      "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
      "property uchar blue\nproperty float intensity\nend_header\n"
      "1 2 3 255 128 0 0.5\n4 5 6 0 0 255 1\n";
  const PointChunk c = readAll(test::Bytes().text(ply).span());
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.colors, (std::vector<uint32_t>{0xFF0080FFu, 0xFFFF0000u}));
  EXPECT_EQ(c.intensity, (std::vector<float>{0.5f, 1.0f}));
}

TEST(Ply, UnknownHeaderLineIsAWarningNotARefusal) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nblender_version 4.1\nend_header\n1 2 3\n";
  std::vector<std::string> warnings;
  const PointChunk c = readAll(test::Bytes().text(ply).span(), &warnings);
  ASSERT_EQ(c.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "v.ply:7: ignored unknown PLY header line 'blender_version 4.1'");
}

TEST(Ply, IncompleteColourIsNoColour) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nend_header\n1 2 3 9\n";
  const Bytes bytes = Bytes().text(ply);
  PointReader r = PointReader::fromMemory(bytes.span(), "v.ply");
  EXPECT_FALSE(r.info().hasColors);
}

TEST(Ply, BigEndianTruncatedNamesTheByte) {
  Bytes b;
  b.text(
      "ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty double x\n"
      "property double y\nproperty double z\nend_header\n");
  const size_t header = b.size();
  b.be(1.0).be(2.0).be(3.0).be(4.0);
  EXPECT_EQ(errorOf([&] { readAll(b.span()); }),
            "v.ply: byte " + std::to_string(header + 32) + ": data ends after 1 of 2 vertices");
}

}  // namespace
}  // namespace lookout::scene
