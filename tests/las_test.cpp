// The LAS reader (host/scene/las_file.cpp) on files written byte by byte here from the ASPRS LAS
// 1.0-1.4 specification: every point data record format 0-10, each version's header, VLRs and
// extra bytes skipped, scale and offset applied in double, and malformed files refused with
// the byte where they go wrong.
#include <gtest/gtest.h>

#include "scene/point_cloud.h"
#include "scene/point_reader.h"
#include "support/bytes.h"
#include "support/errors.h"
#include "support/scratch.h"

#include <cmath>

namespace lookout::scene {
namespace {

using test::Bytes;

struct LasSpec {
  int minor = 2;
  uint8_t format = 0;
  uint16_t extraBytes = 0;  // after each record's core
  uint64_t count = 0;
  double scale[3] = {0.01, 0.01, 0.01};
  double offset[3] = {0, 0, 0};
  double min[3] = {0, 0, 0}, max[3] = {0, 0, 0};
  bool vlr = false;  // one 54-byte VLR header with a 10-byte payload before the points
};

constexpr uint16_t kCore[11] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
constexpr uint16_t kHeaderSize[5] = {227, 227, 227, 235, 375};

uint16_t recordLength(const LasSpec& s) {
  return uint16_t(kCore[s.format] + s.extraBytes);
}
uint32_t pointsAt(const LasSpec& s) {
  return kHeaderSize[s.minor] + (s.vlr ? 54 + 10 : 0);
}

// The public header block, table 3 of LAS 1.4 R15 (and 1.0-1.3's shorter versions).
Bytes lasHeader(const LasSpec& s) {
  Bytes b;
  b.text("LASF").le(uint16_t(0)).le(uint16_t(0)).zeros(16);
  b.le(uint8_t(1)).le(uint8_t(s.minor));
  b.fixed("test", 32).fixed("las_test", 32).le(uint16_t(1)).le(uint16_t(2024));
  b.le(kHeaderSize[s.minor]).le(pointsAt(s)).le(uint32_t(s.vlr ? 1 : 0));
  b.le(s.format).le(recordLength(s));
  const bool legacy = s.minor < 4 || s.format < 6;
  b.le(uint32_t(legacy ? s.count : 0));
  for (int i = 0; i < 5; ++i) b.le(uint32_t(i == 0 && legacy ? s.count : 0));
  for (double v : s.scale) b.le(v);
  for (double v : s.offset) b.le(v);
  for (int a = 0; a < 3; ++a) b.le(s.max[a]).le(s.min[a]);
  EXPECT_EQ(b.size(), 227u);
  if (s.minor >= 3) b.le(uint64_t(0));  // start of waveform data
  if (s.minor >= 4) {
    b.le(uint64_t(0)).le(uint32_t(0)).le(uint64_t(s.count));
    for (int i = 0; i < 15; ++i) b.le(uint64_t(i == 0 ? s.count : 0));
  }
  EXPECT_EQ(b.size(), kHeaderSize[s.minor]);
  if (s.vlr) {
    b.le(uint16_t(0)).fixed("LASF_Projection", 16).le(uint16_t(34735)).le(uint16_t(10));
    b.fixed("a VLR the reader must skip", 32).fixed("0123456789", 10);
  }
  return b;
}

struct Rec {
  int32_t xyz[3];
  uint16_t intensity;
  uint8_t classification;
  uint16_t rgb[3] = {0, 0, 0};
};

bool hasRgb(uint8_t f) {
  return f == 2 || f == 3 || f == 5 || f == 7 || f == 8 || f == 10;
}

// One record of format s.format (tables 7-17): fields the reader must skip hold junk.
void putRecord(Bytes& b, const LasSpec& s, const Rec& r) {
  const size_t start = b.size();
  for (int32_t v : r.xyz) b.le(v);
  b.le(r.intensity);
  if (s.format < 6) {
    b.le(uint8_t(0x09));                               // return 1 of 1
    b.le(uint8_t(r.classification | 0xE0));            // synthetic, key-point, withheld flags set
    b.le(int8_t(-12)).le(uint8_t(7)).le(uint16_t(3));  // scan angle, user data, source ID
    if (s.format == 1 || s.format >= 3) b.le(123.5);   // GPS time
    if (hasRgb(s.format)) b.le(r.rgb[0]).le(r.rgb[1]).le(r.rgb[2]);
  } else {
    b.le(uint8_t(0x11)).le(uint8_t(0xFF));  // returns; flags, channel, scan direction, edge
    b.le(r.classification).le(uint8_t(7)).le(int16_t(-300)).le(uint16_t(3)).le(123.5);
    if (hasRgb(s.format)) b.le(r.rgb[0]).le(r.rgb[1]).le(r.rgb[2]);
    if (s.format == 8 || s.format == 10) b.le(uint16_t(0xBEEF));  // NIR
  }
  if (s.format == 4 || s.format == 5 || s.format == 9 || s.format == 10) b.zeros(29);
  ASSERT_EQ(b.size() - start, kCore[s.format]);
  b.zeros(s.extraBytes);
}

Bytes lasFile(LasSpec s, const std::vector<Rec>& records) {
  s.count = s.count ? s.count : records.size();
  Bytes b = lasHeader(s);
  for (const Rec& r : records) putRecord(b, s, r);
  return b;
}

constexpr auto& errorOf = test::errorOf<PointFileError>;

std::vector<PointChunk> readAll(std::span<const std::byte> bytes, const std::string& name,
                                size_t chunk = 1000) {
  PointReader r = PointReader::fromMemory(bytes, name);
  std::vector<PointChunk> out;
  for (PointChunk c; r.next(c, chunk);) out.push_back(c);
  return out;
}

const std::vector<Rec> kTwo = {
    {{100, -250, 3}, 1000, 2, {0x1234, 0xFF00, 0x00FF}},
    {{-7, 0, 123456}, 65535, 31, {0, 0x8080, 0xFFFF}},
};

class EveryFormat : public ::testing::TestWithParam<int> {};

TEST_P(EveryFormat, PositionsIntensityClassAndColours) {
  LasSpec s;
  s.format = uint8_t(GetParam());
  s.minor = s.format >= 6 ? 4 : s.format >= 4 ? 3 : 2;
  s.scale[2] = 0.001;
  s.offset[0] = 10.0;
  const Bytes b = lasFile(s, kTwo);
  PointReader r = PointReader::fromMemory(b.span(), "f.las");
  EXPECT_EQ(r.info().count, 2u);
  EXPECT_EQ(r.info().hasColors, hasRgb(s.format));
  PointChunk c;
  ASSERT_TRUE(r.next(c, 10));
  ASSERT_EQ(c.size(), 2u);
  // x = X * 0.01 + 10, y = Y * 0.01, z = Z * 0.001.
  EXPECT_FLOAT_EQ(c.points[0].x, 11.0f);
  EXPECT_FLOAT_EQ(c.points[0].y, -2.5f);
  EXPECT_FLOAT_EQ(c.points[0].z, 0.003f);
  EXPECT_FLOAT_EQ(c.points[1].x, 9.93f);
  EXPECT_FLOAT_EQ(c.points[1].z, 123.456f);
  EXPECT_EQ(c.points[1].w, 1.0f);
  EXPECT_EQ(c.intensity, (std::vector<float>{1000.0f, 65535.0f}));
  // Formats 0-5 keep the class in 5 bits beside three flags; 6-10 in a byte of its own.
  EXPECT_EQ(c.classification, (std::vector<uint8_t>{2, 31}));
  if (hasRgb(s.format)) {
    // The top byte of each 16-bit channel; alpha opaque.
    EXPECT_EQ(c.colors, (std::vector<uint32_t>{0xFF00FF12u, 0xFFFF8000u}));
  } else {
    EXPECT_TRUE(c.colors.empty());
  }
  EXPECT_FALSE(r.next(c, 10));
}

INSTANTIATE_TEST_SUITE_P(Las, EveryFormat, ::testing::Range(0, 11));

TEST(Las, EveryVersionHeaderWithVlrAndExtraBytes) {
  for (int minor = 0; minor <= 4; ++minor) {
    LasSpec s;
    s.minor = minor;
    s.format = 1;
    s.vlr = true;
    s.extraBytes = 5;
    const Bytes b = lasFile(s, kTwo);
    const auto chunks = readAll(b.span(), "v.las", 1);
    ASSERT_EQ(chunks.size(), 2u) << "1." << minor;  // one point a chunk
    EXPECT_FLOAT_EQ(chunks[1].points[0].z, 1234.56f) << "1." << minor;
    EXPECT_EQ(chunks[1].intensity[0], 65535.0f);
  }
}

TEST(Las, EightBitColoursStoredIn16BitFieldsAreTakenAsTheyAre) {
  // No channel of the first chunk exceeds 255: the writer stored 8-bit values (as some do).
  LasSpec s;
  s.format = 2;
  const Bytes b = lasFile(s, {{{0, 0, 0}, 0, 0, {200, 100, 50}}, {{0, 0, 0}, 0, 0, {255, 0, 1}}});
  const auto chunks = readAll(b.span(), "8.las");
  ASSERT_EQ(chunks.size(), 1u);
  EXPECT_EQ(chunks[0].colors, (std::vector<uint32_t>{0xFF3264C8u, 0xFF0100FFu}));
}

TEST(Las, HeaderBoundsAreReported) {
  LasSpec s;
  s.min[0] = -1.5, s.min[1] = 2, s.min[2] = 3;
  s.max[0] = 4, s.max[1] = 5, s.max[2] = 6.25;
  const Bytes b = lasFile(s, kTwo);
  PointReader r = PointReader::fromMemory(b.span(), "b.las");
  ASSERT_TRUE(r.info().bounds);
  EXPECT_EQ(r.info().bounds->min, glm::dvec3(-1.5, 2, 3));
  EXPECT_EQ(r.info().bounds->max, glm::dvec3(4, 5, 6.25));
}

TEST(Las, GeoreferencedCoordinatesKeepTheirCentimetres) {
  // x ~ 500000, y ~ 4.2e6: float32 steps by 0.03 and 0.5 there. Relative to the origin the
  // header's bounds give, the centimetres survive.
  LasSpec s;
  s.offset[0] = 500000, s.offset[1] = 4200000, s.offset[2] = 0;
  s.min[0] = 500000, s.min[1] = 4200000, s.min[2] = 0;
  s.max[0] = 500100, s.max[1] = 4200100, s.max[2] = 50;
  const std::vector<Rec> recs = {{{1, 3, 5}, 0, 0}, {{9999, 9997, 4999}, 0, 0}};
  const Bytes b = lasFile(s, recs);
  const auto path = test::scratchFile("las", "geo.las");
  test::writeBytes(path, b.span());
  const LoadedPoints l = loadPointScene(path.string());
  EXPECT_EQ(l.scene.origin, glm::dvec3(500050, 4200050, 25));  // the bounds' centre
  ASSERT_EQ(l.scene.points.size(), 2u);
  const double expected[2][3] = {{500000.01, 4200000.03, 0.05}, {500099.99, 4200099.97, 49.99}};
  for (int i = 0; i < 2; ++i)
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(l.scene.origin[a] + double(l.scene.points[i][a]), expected[i][a], 1e-5)
          << "point " << i << " axis " << a;
}

TEST(Las, ZeroHeaderBoundsAreNoBoundsAndTheOriginComesFromThePoints) {
  LasSpec s;  // bounds left 0 as some writers leave them
  s.offset[1] = 4200000;
  const Bytes b = lasFile(s, {{{0, 1, 0}, 0, 0}, {{200, 201, 0}, 0, 0}});
  EXPECT_FALSE(PointReader::fromMemory(b.span(), "z.las").info().bounds);
  const auto path = test::scratchFile("las", "zero_bounds.las");
  test::writeBytes(path, b.span());
  const LoadedPoints l = loadPointScene(path.string());
  EXPECT_EQ(l.scene.origin, glm::dvec3(1, 4200001, 0));  // centre (1, 4200001.01, 0), rounded
  EXPECT_NEAR(l.scene.origin.y + double(l.scene.points[0].y), 4200000.01, 1e-6);
}

TEST(Las, TruncatedRecordNamesItsByte) {
  LasSpec s;
  const Bytes b = lasFile(s, kTwo);
  const size_t cut = b.size() - 3;
  EXPECT_EQ(errorOf([&] { readAll(b.first(cut), "t.las"); }),
            "t.las: byte 247: point 1 of 2 is cut off by the end of the file (records of 20 "
            "bytes)");
}

TEST(Las, PointCountTheFileCannotHold) {
  LasSpec s;
  s.count = 1000000000;
  const Bytes b = lasFile(s, kTwo);
  EXPECT_EQ(errorOf([&] { readAll(b.span(), "c.las"); }),
            "c.las: byte 107: the header's point count 1000000000 needs 1000000000 records of 20 "
            "bytes; the file holds 2");
  s.minor = 4;
  s.format = 6;
  const Bytes wide = lasFile(s, kTwo);
  EXPECT_EQ(errorOf([&] { readAll(wide.span(), "c.las"); }),
            "c.las: byte 247: the header's point count 1000000000 needs 1000000000 records of 30 "
            "bytes; the file holds 2");
}

TEST(Las, UnknownRecordFormat) {
  LasSpec s;
  Bytes b = lasFile(s, kTwo);
  b.data[104] = std::byte(11);
  EXPECT_EQ(errorOf([&] { readAll(b.span(), "u.las"); }),
            "u.las: byte 104: unknown point data record format 11 (LAS has 0-10)");
}

TEST(Las, CompressedFormatBitSaysLaz) {
  LasSpec s;
  s.format = 3;
  Bytes b = lasFile(s, kTwo);
  b.data[104] = std::byte(0x80 | 3);  // as LASzip marks it
  EXPECT_EQ(errorOf([&] { readAll(b.span(), "z.las"); }),
            "z.las: byte 104: point data format 131 is LAZ-compressed; decompress it to .las "
            "first (e.g. pdal translate in.laz out.las)");
}

TEST(Las, LazExtensionIsRefusedWithoutReading) {
  const auto path = test::scratchFile("las", "scan.laz");
  test::writeBytes(path, Bytes().text("LASF").span());
  EXPECT_EQ(errorOf([&] { PointReader::open(path.string()); }),
            path.string() +
                ": LAZ is compressed LAS, which lookout cannot read; decompress it to .las first "
                "(e.g. pdal translate in.laz out.las)");
}

TEST(Las, RecordShorterThanItsFormat) {
  LasSpec s;
  s.format = 2;
  Bytes b = lasFile(s, kTwo);
  b.patchLE<uint16_t>(105, 20);
  EXPECT_EQ(errorOf([&] { readAll(b.span(), "r.las"); }),
            "r.las: byte 105: point record length 20 is less than format 2's 26 bytes");
}

TEST(Las, HeaderProblemsNameTheirField) {
  LasSpec s;
  Bytes version = lasFile(s, kTwo);
  version.data[24] = std::byte(2);
  EXPECT_EQ(errorOf([&] { readAll(version.span(), "h.las"); }),
            "h.las: byte 24: LAS version 2.2 is not one lookout reads (1.0 to 1.4)");
  Bytes offset = lasFile(s, kTwo);
  offset.patchLE<uint32_t>(96, 100);
  EXPECT_EQ(errorOf([&] { readAll(offset.span(), "h.las"); }),
            "h.las: byte 96: point data offset 100 is inside the header (227 bytes)");
  const Bytes shortHeader = lasFile(s, kTwo);
  EXPECT_EQ(errorOf([&] { readAll(shortHeader.first(100), "h.las"); }),
            "h.las: byte 100: the LAS header ends after 100 bytes (it takes at least 227)");
  EXPECT_EQ(errorOf([&] { readAll(Bytes().text("LASX").zeros(300).span(), "h.las"); }),
            "h.las: byte 0: not a LAS file (it does not start with 'LASF')");
}

TEST(Las, ChunksNeverExceedTheirSize) {
  LasSpec s;
  std::vector<Rec> recs;
  for (int i = 0; i < 1001; ++i) recs.push_back({{i, 2 * i, -i}, uint16_t(i), uint8_t(i % 19)});
  const Bytes b = lasFile(s, recs);
  const auto chunks = readAll(b.span(), "n.las", 100);
  ASSERT_EQ(chunks.size(), 11u);
  for (size_t k = 0; k < chunks.size(); ++k) {
    EXPECT_EQ(chunks[k].size(), k < 10 ? 100u : 1u);
    EXPECT_EQ(chunks[k].classification.size(), chunks[k].size());
    EXPECT_FLOAT_EQ(chunks[k].points[0].y, float(2 * 100 * int(k)) * 0.01f);
  }
}

}  // namespace
}  // namespace lookout::scene
