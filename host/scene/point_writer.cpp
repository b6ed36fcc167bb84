#include "scene/point_writer.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace lookout::scene {

namespace {

constexpr double kLasScale = 0.001;
constexpr uint16_t kLasHeader = 227;

template <class T>
void putLE(std::vector<uint8_t>& out, T value) {
  using U = std::conditional_t<
      sizeof(T) == 1, uint8_t,
      std::conditional_t<sizeof(T) == 2, uint16_t,
                         std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>>;
  const U u = std::bit_cast<U>(value);
  for (size_t i = 0; i < sizeof(T); ++i) out.push_back(uint8_t(u >> (8 * i)));
}

void put(std::FILE* f, const std::vector<uint8_t>& bytes) {
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size())
    throw std::runtime_error(std::string("write failed: ") + std::strerror(errno));
}

void putText(std::vector<uint8_t>& out, const char* text, size_t width) {
  const size_t n = std::strlen(text);
  for (size_t i = 0; i < width; ++i) out.push_back(i < n ? uint8_t(text[i]) : 0);
}

std::vector<uint8_t> lasHeader(uint64_t count, bool colors, const glm::dvec3& offset,
                               const glm::dvec3& lo, const glm::dvec3& hi) {
  std::vector<uint8_t> h;
  putText(h, "LASF", 4);
  putLE<uint16_t>(h, 0);  // file source ID
  putLE<uint16_t>(h, 0);  // global encoding
  putText(h, "", 16);     // project GUID
  h.push_back(1);         // version 1.2
  h.push_back(2);
  putText(h, "lookout gen-points", 32);
  putText(h, "lookout", 32);
  putLE<uint16_t>(h, 1);     // creation day of year
  putLE<uint16_t>(h, 2026);  // year
  putLE<uint16_t>(h, kLasHeader);
  putLE<uint32_t>(h, kLasHeader);  // point data right after the header: no VLRs
  putLE<uint32_t>(h, 0);
  h.push_back(colors ? 2 : 0);
  putLE<uint16_t>(h, colors ? 26 : 20);
  putLE<uint32_t>(h, uint32_t(count));
  putLE<uint32_t>(h, uint32_t(count));  // all first returns
  for (int i = 0; i < 4; ++i) putLE<uint32_t>(h, 0);
  for (int a = 0; a < 3; ++a) putLE<double>(h, kLasScale);
  for (int a = 0; a < 3; ++a) putLE<double>(h, offset[a]);
  for (int a = 0; a < 3; ++a) {
    putLE<double>(h, hi[a]);
    putLE<double>(h, lo[a]);
  }
  return h;
}

}  // namespace

WriteFormat writeFormatFor(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".f32") return WriteFormat::F32;
  if (ext == ".ply") return WriteFormat::Ply;
  if (ext == ".las") return WriteFormat::Las;
  throw std::invalid_argument("--out: '" + path + "' must end in .f32, .ply or .las");
}

PointWriter::PointWriter(std::FILE* f, WriteFormat format, uint64_t count, bool colors,
                         bool doublePositions, const glm::dvec3& lasOffset)
    : f_(f),
      format_(format),
      count_(count),
      colors_(colors && format != WriteFormat::F32),
      double_(doublePositions),
      offset_(lasOffset) {
  if (format_ == WriteFormat::Las) {
    if (count > UINT32_MAX)
      throw std::invalid_argument("--count: LAS 1.2 holds at most 4294967295 points; use .f32");
    put(f_, lasHeader(count, colors_, offset_, min_, max_));
  } else if (format_ == WriteFormat::Ply) {
    const char* type = double_ ? "double" : "float";
    std::string h =
        "ply\nformat binary_little_endian 1.0\ncomment lookout gen-points\n"
        "comment axes: left-handed, y up (lookout's world)\nelement vertex " +
        std::to_string(count) + "\n";
    for (const char* axis : {"x", "y", "z"})
      h += std::string("property ") + type + " " + axis + "\n";
    if (colors_) h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    h += "end_header\n";
    put(f_, std::vector<uint8_t>(h.begin(), h.end()));
  }
}

void PointWriter::write(std::span<const WrittenPoint> points) {
  std::vector<uint8_t> out;
  out.reserve(points.size() * 32);
  for (const WrittenPoint& p : points) {
    const glm::dvec3& v = p.position;
    min_ = written_ == 0 ? v : glm::min(min_, v);
    max_ = written_ == 0 ? v : glm::max(max_, v);
    ++written_;
    switch (format_) {
      case WriteFormat::F32:
        for (int a = 0; a < 3; ++a) putLE<float>(out, float(v[a]));
        break;
      case WriteFormat::Ply:
        for (int a = 0; a < 3; ++a)
          double_ ? putLE<double>(out, v[a]) : putLE<float>(out, float(v[a]));
        if (colors_)
          for (int c = 0; c < 3; ++c) out.push_back(uint8_t(p.color >> (8 * c)));
        break;
      case WriteFormat::Las:
        for (int a = 0; a < 3; ++a)
          putLE<int32_t>(out, int32_t(std::llround((v[a] - offset_[a]) / kLasScale)));
        putLE<uint16_t>(out, p.intensity);
        out.push_back(0x09);  // return 1 of 1
        out.push_back(p.classification & 0x1F);
        out.push_back(0);         // scan angle rank
        out.push_back(0);         // user data
        putLE<uint16_t>(out, 0);  // point source ID
        if (colors_)
          for (int c = 0; c < 3; ++c)
            putLE<uint16_t>(out, uint16_t(((p.color >> (8 * c)) & 255) * 257));
        break;
    }
  }
  put(f_, out);
}

void PointWriter::finish() {
  if (written_ != count_)
    throw std::logic_error("PointWriter: " + std::to_string(written_) + " points written of " +
                           std::to_string(count_));
  if (format_ != WriteFormat::Las) return;
  if (std::fseek(f_, 0, SEEK_SET) != 0)
    throw std::runtime_error(std::string("seek failed: ") + std::strerror(errno));
  put(f_, lasHeader(count_, colors_, offset_, min_, max_));
}

}  // namespace lookout::scene
