// The LAS reader of PointReader: ASPRS LAS 1.0-1.4, uncompressed, point data record formats
// 0-10. Positions are the records' integers times the header's scale plus its offset, in
// double; bounds come from the header. Of each record: intensity, classification (the low 5
// bits of byte 15 in formats 0-5, byte 16 in 6-10) and, in formats 2, 3, 5, 7, 8 and 10, RGB.
// LAS colours are 16-bit: the top 8 bits are the colour (exact whether a writer scaled 8-bit
// values by 256 or by 257), unless the first chunk's are all <= 255 (8-bit values stored as
// they are, as some writers do). Variable length records, GPS time, waveforms and extra bytes are
// skipped.
#include "scene/parse_fields.h"
#include "scene/point_format.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <optional>

namespace lookout::scene {

namespace {

using parse::loadLE;

constexpr size_t kFormats = 11;
// The record sizes of the formats (LAS 1.4 R15, tables 7-17); a record may be longer (extra
// bytes).
constexpr uint16_t kCoreSize[kFormats] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
// Where RGB starts in a record, 0 for none.
constexpr uint16_t kRgbAt[kFormats] = {0, 0, 20, 28, 0, 28, 0, 30, 30, 0, 30};
// The smallest header of each minor version (1.3 adds the waveform start, 1.4 the EVLRs and
// 64-bit counts).
constexpr uint16_t kHeaderSize[5] = {227, 227, 227, 235, 375};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

double f64(const std::byte* p) {
  return std::bit_cast<double>(loadLE<uint64_t>(p));
}

struct LasPoints : PointReader::Format {
  uint8_t pointFormat = 0;
  uint16_t recordLength = 0;
  uint64_t count = 0;
  uint64_t done = 0;
  glm::dvec3 scale{1.0}, offset{0.0};
  std::vector<uint16_t> rgb16;   // one chunk's colours as stored
  std::optional<bool> eightBit;  // decided by the first chunk with colours
  bool outsideWarned = false;

  // Within the header's bounds, give or take half a scale step (writers round them).
  bool withinBounds(const glm::dvec3& p) const {
    const glm::dvec3 slack = 0.5 * glm::abs(scale);
    return glm::all(glm::lessThanEqual(info.bounds->min - slack, p)) &&
           glm::all(glm::lessThanEqual(p, info.bounds->max + slack));
  }

  PointFileError at(uint64_t byte, const std::string& reason) const {
    return PointFileError::atByte(src.name(), byte, reason);
  }

  explicit LasPoints(ByteSource s) : Format(std::move(s)) {
    info.format = PointFileFormat::Las;
    const auto head = src.take(kHeaderSize[0]);
    if (head.size() < 4 || parse::asText(head.first(4)) != "LASF")
      throw at(0, "not a LAS file (it does not start with 'LASF')");
    if (head.size() < kHeaderSize[0])
      throw at(head.size(), "the LAS header ends after " + std::to_string(head.size()) +
                                " bytes (it takes at least 227)");
    const auto u8 = [&](size_t i) { return std::to_integer<uint8_t>(head[i]); };
    const unsigned major = u8(24), minor = u8(25);
    if (major != 1 || minor > 4)
      throw at(24, "LAS version " + std::to_string(major) + "." + std::to_string(minor) +
                       " is not one lookout reads (1.0 to 1.4)");
    const uint16_t headerSize = loadLE<uint16_t>(&head[94]);
    if (headerSize < kHeaderSize[minor])
      throw at(94, "header size " + std::to_string(headerSize) + " is less than LAS 1." +
                       std::to_string(minor) + "'s " + std::to_string(kHeaderSize[minor]));
    const uint32_t pointsAt = loadLE<uint32_t>(&head[96]);
    if (pointsAt < headerSize)
      throw at(96, "point data offset " + std::to_string(pointsAt) + " is inside the header (" +
                       std::to_string(headerSize) + " bytes)");
    readFormat(u8(104), loadLE<uint16_t>(&head[105]));
    count = loadLE<uint32_t>(&head[107]);
    size_t countAt = 107;
    for (int a = 0; a < 3; ++a) {
      scale[a] = f64(&head[131 + 8 * a]);
      offset[a] = f64(&head[155 + 8 * a]);
      // Every position is record * scale + offset: these must be finite (and scale non-zero),
      // and so must the farthest position they reach.
      const double reach = std::fabs(scale[a]) * 2147483648.0;
      if (!(std::isfinite(scale[a]) && scale[a] != 0.0 && std::isfinite(reach)))
        throw at(131 + 8 * a, std::string("the ") + "xyz"[a] + " scale factor " + number(scale[a]) +
                                  " is not a finite non-zero number");
      if (!(std::isfinite(offset[a]) && std::isfinite(std::fabs(offset[a]) + reach)))
        throw at(155 + 8 * a, std::string("the ") + "xyz"[a] + " offset " + number(offset[a]) +
                                  " is not finite (with the scale, a position would overflow)");
    }
    readBounds(head);
    if (minor == 4) {
      const auto more = src.take(kHeaderSize[4] - kHeaderSize[0]);
      if (more.size() < kHeaderSize[4] - kHeaderSize[0])
        throw at(src.offset(), "the LAS 1.4 header ends early");
      // 1.4 keeps the count in 64 bits at 247; the legacy 32-bit one is 0 for formats 6-10.
      const uint64_t wide = loadLE<uint64_t>(&more[247 - kHeaderSize[0]]);
      if (wide != 0 || count == 0) {
        count = wide;
        countAt = 247;
      }
    }
    if (src.skip(pointsAt - src.offset()) < pointsAt - src.offset())
      throw at(src.offset(),
               "the file ends before its point data, at byte " + std::to_string(pointsAt));
    checkSize(pointsAt, countAt);
    info.count = count;
    info.lasScale = scale;
    info.lasOffset = offset;
    info.description = "LAS " + std::to_string(major) + "." + std::to_string(minor) +
                       ", point format " + std::to_string(pointFormat);
    info.hasIntensity = info.hasClassification = true;
    info.hasColors = kRgbAt[pointFormat] != 0;
  }

  // The header's bounds are used for the origin only where the records can reach them (offset
  // +- 2^31 scale): a header that lies about them would put the origin far from every point.
  // All zeros is a writer that never filled them in; NaN fails the comparisons.
  void readBounds(std::span<const std::byte> head) {
    const Bounds b{{f64(&head[187]), f64(&head[203]), f64(&head[219])},
                   {f64(&head[179]), f64(&head[195]), f64(&head[211])}};
    if (b.min == glm::dvec3(0.0) && b.max == glm::dvec3(0.0)) return;
    const glm::dvec3 reach = glm::abs(scale) * 2147483648.0;
    if (glm::all(glm::lessThanEqual(b.min, b.max)) &&
        glm::all(glm::lessThanEqual(offset - reach, b.min)) &&
        glm::all(glm::lessThanEqual(b.max, offset + reach))) {
      info.bounds = b;
      return;
    }
    warnings.push_back(src.name() + ": the header's bounds (" + number(b.min.x) + ", " +
                       number(b.min.y) + ", " + number(b.min.z) + ") to (" + number(b.max.x) +
                       ", " + number(b.max.y) + ", " + number(b.max.z) +
                       ") are not where its records can be; the origin comes from the points");
  }

  void readFormat(uint8_t id, uint16_t length) {
    // LASzip marks its files by setting bit 7 (and 6) of the format.
    if (id & 0xC0)
      throw at(104, "point data format " + std::to_string(id) +
                        " is LAZ-compressed; decompress it to .las first (e.g. pdal translate "
                        "in.laz out.las)");
    if (id >= kFormats)
      throw at(104, "unknown point data record format " + std::to_string(id) + " (LAS has 0-10)");
    if (length < kCoreSize[id])
      throw at(105, "point record length " + std::to_string(length) + " is less than format " +
                        std::to_string(id) + "'s " + std::to_string(kCoreSize[id]) + " bytes");
    pointFormat = id;
    recordLength = length;
  }

  void checkSize(uint64_t pointsAt, size_t countAt) {
    const auto size = src.size();
    if (!size) return;
    const uint64_t fit = (*size - pointsAt) / recordLength;
    if (count <= fit) {
      info.checkedCount = count;
      return;
    }
    if ((*size - pointsAt) % recordLength != 0)
      throw at(pointsAt + fit * recordLength,
               "point " + std::to_string(fit) + " of " + std::to_string(count) +
                   " is cut off by the end of the file (records of " +
                   std::to_string(recordLength) + " bytes)");
    throw at(countAt, "the header's point count " + std::to_string(count) + " needs " +
                          std::to_string(count) + " records of " + std::to_string(recordLength) +
                          " bytes; the file holds " + std::to_string(fit));
  }

  void readInto(PointChunk& c, size_t maxPoints) override {
    const uint64_t n = std::min<uint64_t>(maxPoints, count - done);
    if (n == 0) return;
    const uint64_t start = src.offset();
    const auto b = src.take(size_t(n) * recordLength);
    const size_t classAt = pointFormat < 6 ? 15 : 16;
    const uint8_t classMask = pointFormat < 6 ? 0x1F : 0xFF;
    const size_t rgbAt = kRgbAt[pointFormat];
    c.points.reserve(n);
    for (size_t k = 0; k < n; ++k, ++done) {
      const uint64_t recordAt = start + k * recordLength;
      if ((k + 1) * recordLength > b.size())
        throw at(recordAt, "point " + std::to_string(done) + " of " + std::to_string(count) +
                               " is cut off by the end of the file (records of " +
                               std::to_string(recordLength) + " bytes)");
      const std::byte* r = b.data() + k * recordLength;
      glm::dvec3 p;
      for (int a = 0; a < 3; ++a)
        p[a] = double(std::bit_cast<int32_t>(loadLE<uint32_t>(r + 4 * a))) * scale[a] + offset[a];
      if (info.bounds && !outsideWarned && !withinBounds(p)) {
        outsideWarned = true;
        warnings.push_back(src.name() + ": point " + std::to_string(done) +
                           " lies outside the header's bounds (the header is not to be trusted)");
      }
      if (!addPosition(c, p))
        throw at(recordAt, "position minus the origin is out of range for float");
      c.intensity.push_back(float(loadLE<uint16_t>(r + 12)));
      c.classification.push_back(uint8_t(std::to_integer<uint8_t>(r[classAt]) & classMask));
      if (rgbAt)
        for (int ch = 0; ch < 3; ++ch) rgb16.push_back(loadLE<uint16_t>(r + rgbAt + 2 * ch));
    }
    if (rgbAt) toColors(c.colors);
  }

  // The chunk's 16-bit channels to 8 bits: the top byte of each, unless the file's first chunk
  // never exceeds 255, as where a writer stored 8-bit colours in the 16-bit fields.
  void toColors(std::vector<uint32_t>& colors) {
    if (!eightBit)
      eightBit = std::all_of(rgb16.begin(), rgb16.end(), [](uint16_t v) { return v <= 255; });
    const int shift = *eightBit ? 0 : 8;
    for (size_t i = 0; i + 2 < rgb16.size(); i += 3)
      colors.push_back(packRgba(rgb16[i] >> shift, rgb16[i + 1] >> shift, rgb16[i + 2] >> shift));
    rgb16.clear();
  }
};

}  // namespace

std::unique_ptr<PointReader::Format> openLasPoints(ByteSource src) {
  return std::make_unique<LasPoints>(std::move(src));
}

}  // namespace lookout::scene
