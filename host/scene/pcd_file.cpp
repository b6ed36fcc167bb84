// The PCD reader of PointReader: PCL's Point Cloud Data format, v0.7 (and 0.6, which lacks
// VIEWPOINT), as pointclouds.org documents it ("The PCD (Point Cloud Data) file format"). A
// header of text lines (VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS,
// DATA), then the points:
//   ascii              one point a line, the fields' values in order, COUNT values each
//   binary             records of the fields packed in order, little-endian
//   binary_compressed  uint32 compressed size, uint32 size, then LZF data that holds each field
//                      for every point before the next field (structure of arrays)
// Read: x y z (any numeric TYPE and SIZE), rgb or rgba (PCL's packed colour: the four bytes of a
// float or uint32, 0xAARRGGBB), intensity; every other field is skipped, any COUNT. A
// VIEWPOINT other than the identity is stated, not applied: the points are drawn in the file's
// coordinates. binary_compressed is decompressed whole at open (its layout needs it), so its
// memory is the uncompressed data, not a chunk.
#include "scene/parse_fields.h"
#include "scene/point_format.h"

#include <lzf.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <sstream>

namespace lookout::scene {

namespace {

using parse::loadLE;

struct Field {
  std::string name;
  unsigned size = 4;
  char type = 'F';
  unsigned count = 1;
  size_t offset = 0;  // in a binary record; in binary_compressed, of the field's block per point
};

enum class Encoding { Ascii, Binary, Compressed };

std::vector<std::string> words(std::string_view line) {
  std::vector<std::string> out;
  std::istringstream in{std::string(line)};
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool toUnsigned(const std::string& text, uint64_t& v) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  return ec == std::errc() && end == text.data() + text.size();
}

struct PcdPoints : PointReader::Format {
  std::vector<Field> fields;
  Encoding encoding = Encoding::Ascii;
  size_t recordSize = 0;
  uint64_t count = 0, done = 0;
  int xAt = -1, yAt = -1, zAt = -1, rgbAt = -1, intensityAt = -1;
  std::vector<std::byte> unpacked;  // binary_compressed: the whole decompressed data

  PointFileError atLine(const std::string& reason) const {
    return PointFileError::atLine(src.name(), src.lineNo(), reason);
  }
  PointFileError atByte(uint64_t byte, const std::string& reason) const {
    return PointFileError::atByte(src.name(), byte, reason);
  }

  explicit PcdPoints(ByteSource s) : Format(std::move(s)) {
    info.format = PointFileFormat::Pcd;
    readHeader();
    for (size_t i = 0; i < fields.size(); ++i) {
      const std::string& n = fields[i].name;
      if (n == "x") xAt = int(i);
      if (n == "y") yAt = int(i);
      if (n == "z") zAt = int(i);
      if (n == "rgb" || n == "rgba") rgbAt = int(i);
      if (n == "intensity") intensityAt = int(i);
    }
    if (xAt < 0 || yAt < 0 || zAt < 0)
      throw PointFileError::whole(src.name(), "the PCD header's FIELDS have no x y z");
    if (rgbAt >= 0 && fields[size_t(rgbAt)].size != 4)
      throw PointFileError::whole(src.name(), "PCD field '" + fields[size_t(rgbAt)].name +
                                                  "' has SIZE " +
                                                  std::to_string(fields[size_t(rgbAt)].size) +
                                                  "; a packed colour is 4 bytes");
    info.hasColors = rgbAt >= 0;
    info.hasIntensity = intensityAt >= 0;
    info.count = count;
    info.floatPositions = fields[size_t(xAt)].type == 'F' && fields[size_t(xAt)].size == 4;
    const char* names[] = {"ascii", "binary", "binary_compressed"};
    info.description = std::string("PCD ") + names[int(encoding)];
    if (encoding == Encoding::Binary) checkSize();
    if (encoding == Encoding::Compressed) decompress();
  }

  void readHeader() {
    std::vector<std::string> sizes, types, counts;
    std::optional<uint64_t> width, height, points;
    bool haveFields = false;
    for (std::string_view line; src.line(line);) {
      const std::vector<std::string> w = words(line.substr(0, line.find('#')));
      if (w.empty()) continue;
      const std::string& key = w[0];
      const std::vector<std::string> rest(w.begin() + 1, w.end());
      const auto number = [&]() {
        uint64_t v = 0;
        if (rest.size() != 1 || !toUnsigned(rest[0], v))
          throw atLine("PCD " + key + " needs one whole number");
        return v;
      };
      if (key == "VERSION") {
        if (rest.empty() ||
            (rest[0] != "0.7" && rest[0] != ".7" && rest[0] != "0.6" && rest[0] != ".6"))
          throw atLine("PCD VERSION " + (rest.empty() ? std::string() : rest[0]) +
                       " is not one lookout reads (0.6, 0.7)");
      } else if (key == "FIELDS" || key == "COLUMNS") {
        for (const std::string& n : rest) fields.push_back({n, 4, 'F', 1, 0});
        haveFields = !rest.empty();
      } else if (key == "SIZE") {
        sizes = rest;
      } else if (key == "TYPE") {
        types = rest;
      } else if (key == "COUNT") {
        counts = rest;
      } else if (key == "WIDTH") {
        width = number();
      } else if (key == "HEIGHT") {
        height = number();
      } else if (key == "POINTS") {
        points = number();
      } else if (key == "VIEWPOINT") {
        viewpoint(rest);
      } else if (key == "DATA") {
        if (rest.size() != 1 ||
            (rest[0] != "ascii" && rest[0] != "binary" && rest[0] != "binary_compressed"))
          throw atLine("PCD DATA must be ascii, binary or binary_compressed");
        encoding = rest[0] == "ascii"    ? Encoding::Ascii
                   : rest[0] == "binary" ? Encoding::Binary
                                         : Encoding::Compressed;
        if (!haveFields) throw atLine("the PCD header has no FIELDS before DATA");
        layout(sizes, types, counts);
        count = points ? *points : width.value_or(0) * height.value_or(1);
        return;
      } else {
        throw atLine("'" + key +
                     "' is not a PCD header line (VERSION, FIELDS, SIZE, TYPE, COUNT, "
                     "WIDTH, HEIGHT, VIEWPOINT, POINTS, DATA)");
      }
    }
    throw PointFileError::whole(src.name(), "the PCD header has no DATA line");
  }

  void viewpoint(const std::vector<std::string>& v) {
    const char* identity[] = {"0", "0", "0", "1", "0", "0", "0"};
    bool same = v.size() == 7;
    for (size_t i = 0; same && i < 7; ++i) {
      double value = 0;
      const auto [end, ec] = std::from_chars(v[i].data(), v[i].data() + v[i].size(), value);
      same = ec == std::errc() && value == std::atof(identity[i]);
    }
    if (!same) {
      std::string shown;
      for (const std::string& w : v) shown += (shown.empty() ? "" : " ") + w;
      warnings.push_back(src.name() + ": VIEWPOINT " + shown +
                         " (the sensor's pose) is not applied: the points are drawn in the "
                         "file's coordinates");
    }
  }

  void layout(const std::vector<std::string>& sizes, const std::vector<std::string>& types,
              const std::vector<std::string>& counts) {
    const auto wrongLength = [&](const char* what, size_t n) {
      return atLine("PCD " + std::string(what) + " has " + std::to_string(n) + " entries for " +
                    std::to_string(fields.size()) + " FIELDS");
    };
    if (sizes.size() != fields.size()) throw wrongLength("SIZE", sizes.size());
    if (types.size() != fields.size()) throw wrongLength("TYPE", types.size());
    if (!counts.empty() && counts.size() != fields.size())
      throw wrongLength("COUNT", counts.size());
    size_t at = 0;
    for (size_t i = 0; i < fields.size(); ++i) {
      Field& f = fields[i];
      uint64_t size = 0, n = 1;
      if (!toUnsigned(sizes[i], size) || (size != 1 && size != 2 && size != 4 && size != 8))
        throw atLine("PCD SIZE '" + sizes[i] + "' of '" + f.name + "' is not 1, 2, 4 or 8");
      if (types[i].size() != 1 || std::string_view("FIU").find(types[i][0]) == std::string::npos)
        throw atLine("PCD TYPE '" + types[i] + "' of '" + f.name + "' is not F, I or U");
      if (!counts.empty() && (!toUnsigned(counts[i], n) || n == 0 || n > 65536))
        throw atLine("PCD COUNT '" + counts[i] + "' of '" + f.name + "' is not 1..65536");
      if (types[i][0] == 'F' && size != 4 && size != 8)
        throw atLine("PCD field '" + f.name + "' is F with SIZE " + sizes[i] + " (F is 4 or 8)");
      f.size = unsigned(size);
      f.type = types[i][0];
      f.count = unsigned(n);
      f.offset = at;
      at += f.size * f.count;
    }
    recordSize = at;
  }

  void checkSize() {
    const auto size = src.size();
    if (!size || recordSize == 0) return;
    const uint64_t fit = (*size - src.offset()) / recordSize;
    if (count > fit)
      throw atByte(src.offset(), "the PCD header's " + std::to_string(count) + " points need " +
                                     std::to_string(count * recordSize) +
                                     " bytes of records; the file holds " + std::to_string(fit) +
                                     " points");
    info.checkedCount = count;
  }

  void decompress() {
    const uint64_t start = src.offset();
    const auto sizes = src.take(8);
    if (sizes.size() < 8) throw atByte(start, "the binary_compressed PCD ends before its sizes");
    const uint32_t packed = loadLE<uint32_t>(&sizes[0]), unpackedSize = loadLE<uint32_t>(&sizes[4]);
    if (uint64_t(unpackedSize) != count * recordSize)
      throw atByte(start + 4, "the uncompressed size " + std::to_string(unpackedSize) +
                                  " is not POINTS x the record size (" +
                                  std::to_string(count * recordSize) + ")");
    const auto data = src.take(packed);
    if (data.size() < packed)
      throw atByte(start + 8, "the compressed data ends after " + std::to_string(data.size()) +
                                  " of its " + std::to_string(packed) + " bytes");
    unpacked.resize(unpackedSize);
    if (unpackedSize > 0 &&
        lzf_decompress(data.data(), packed, unpacked.data(), unpackedSize) != unpackedSize)
      throw atByte(start + 8, "the LZF data does not decompress to " +
                                  std::to_string(unpackedSize) + " bytes");
    // Each field's block is every point's values of it, after the blocks of the fields before.
    size_t at = 0;
    for (Field& f : fields) {
      f.offset = at;
      at += size_t(count) * f.size * f.count;
    }
    info.checkedCount = count;
  }

  static double value(const std::byte* p, const Field& f) {
    switch (f.type) {
      case 'F':
        return f.size == 4 ? double(std::bit_cast<float>(loadLE<uint32_t>(p)))
                           : std::bit_cast<double>(loadLE<uint64_t>(p));
      case 'I':
        switch (f.size) {
          case 1:
            return double(int8_t(std::to_integer<uint8_t>(*p)));
          case 2:
            return double(int16_t(loadLE<uint16_t>(p)));
          case 4:
            return double(int32_t(loadLE<uint32_t>(p)));
          default:
            return double(int64_t(loadLE<uint64_t>(p)));
        }
      default:
        switch (f.size) {
          case 1:
            return double(std::to_integer<uint8_t>(*p));
          case 2:
            return double(loadLE<uint16_t>(p));
          case 4:
            return double(loadLE<uint32_t>(p));
          default:
            return double(loadLE<uint64_t>(p));
        }
    }
  }

  static uint32_t colorOf(uint32_t bits) {  // 0xAARRGGBB, alpha not drawn
    return packRgba(bits >> 16 & 255, bits >> 8 & 255, bits & 255);
  }

  // One point from the bytes of each field's first value.
  void add(PointChunk& c, const std::byte* x, const std::byte* y, const std::byte* z,
           const std::byte* rgb, const std::byte* intensity, uint64_t where) {
    const glm::dvec3 p(value(x, fields[size_t(xAt)]), value(y, fields[size_t(yAt)]),
                       value(z, fields[size_t(zAt)]));
    if (!addPosition(c, p))
      throw atByte(where, "position minus the origin is out of range for float");
    if (rgb) c.colors.push_back(colorOf(loadLE<uint32_t>(rgb)));
    if (intensity) c.intensity.push_back(float(value(intensity, fields[size_t(intensityAt)])));
  }

  void readInto(PointChunk& c, size_t maxPoints) override {
    const uint64_t n = std::min<uint64_t>(maxPoints, count - done);
    if (n == 0) return;
    c.points.reserve(n);
    if (encoding == Encoding::Ascii) return readAscii(c, n);
    if (encoding == Encoding::Compressed) {
      const auto at = [&](int field, uint64_t i) -> const std::byte* {
        if (field < 0) return nullptr;
        const Field& f = fields[size_t(field)];
        return unpacked.data() + f.offset + i * f.size * f.count;
      };
      for (uint64_t k = 0; k < n; ++k, ++done)
        add(c, at(xAt, done), at(yAt, done), at(zAt, done), at(rgbAt, done), at(intensityAt, done),
            done);
      return;
    }
    const uint64_t start = src.offset();
    const auto b = src.take(size_t(n) * recordSize);
    for (uint64_t k = 0; k < n; ++k, ++done) {
      if ((k + 1) * recordSize > b.size())
        throw atByte(start + k * recordSize, "point " + std::to_string(done) + " of " +
                                                 std::to_string(count) +
                                                 " is cut off by the end of the file");
      const std::byte* r = b.data() + k * recordSize;
      const auto at = [&](int field) {
        return field < 0 ? nullptr : r + fields[size_t(field)].offset;
      };
      add(c, at(xAt), at(yAt), at(zAt), at(rgbAt), at(intensityAt), start + k * recordSize);
    }
  }

  // ascii: each value written into a one-record buffer as the binary reader would find it.
  void readAscii(PointChunk& c, uint64_t n) {
    std::vector<std::byte> record(recordSize);
    for (uint64_t k = 0; k < n; ++k, ++done) {
      std::string_view line;
      do {
        if (!src.line(line))
          throw atLine("the file ends after " + std::to_string(done) + " of its " +
                       std::to_string(count) + " points");
      } while (line.find_first_not_of(" \t\r") == std::string_view::npos);
      const std::vector<std::string> w = words(line);
      size_t at = 0;
      for (const Field& f : fields)
        for (unsigned i = 0; i < f.count; ++i, ++at) {
          if (at >= w.size())
            throw atLine("expected " + std::to_string(recordSize ? valueCount() : 0) +
                         " values, found " + std::to_string(w.size()));
          encode(w[at], f, record.data() + f.offset + i * f.size);
        }
      const auto ptr = [&](int field) {
        return field < 0 ? nullptr : record.data() + fields[size_t(field)].offset;
      };
      add(c, ptr(xAt), ptr(yAt), ptr(zAt), ptr(rgbAt), ptr(intensityAt), src.offset());
    }
  }

  size_t valueCount() const {
    size_t n = 0;
    for (const Field& f : fields) n += f.count;
    return n;
  }

  void encode(const std::string& text, const Field& f, std::byte* out) {
    if (f.type == 'F') {
      double v = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size())
        throw atLine("'" + text + "' (field '" + f.name + "') is not a number");
      if (f.size == 4) {
        const uint32_t bits = std::bit_cast<uint32_t>(float(v));
        std::memcpy(out, &bits, 4);
      } else {
        std::memcpy(out, &v, 8);
      }
      return;
    }
    int64_t v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size())
      throw atLine("'" + text + "' (field '" + f.name + "') is not a whole number");
    const uint64_t bits = uint64_t(v);
    for (unsigned i = 0; i < f.size; ++i) out[i] = std::byte(bits >> (8 * i) & 255);
  }
};

}  // namespace

std::unique_ptr<PointReader::Format> openPcdPoints(ByteSource src) {
  return std::make_unique<PcdPoints>(std::move(src));
}

}  // namespace lookout::scene
