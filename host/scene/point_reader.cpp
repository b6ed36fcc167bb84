// PointReader: the choice of format, the chunk loop, and the .f32 reader (raw little-endian
// float32 x y z triples, no header).
#include "scene/point_reader.h"

#include "scene/parse_fields.h"
#include "scene/point_format.h"

#include <algorithm>
#include <bit>
#include <filesystem>

namespace lookout::scene {

void PointChunk::clear() {
  points.clear();
  filePositions.clear();
  colors.clear();
  intensity.clear();
  classification.clear();
}

namespace {

constexpr size_t kTriple = 3 * sizeof(float);

struct F32Points : PointReader::Format {
  explicit F32Points(ByteSource s) : Format(std::move(s)) {
    info.format = PointFileFormat::F32;
    info.description = "raw float32 x y z";
    info.floatPositions = true;
    if (const auto size = src.size()) {
      if (const uint64_t trailing = *size % kTriple; trailing != 0) throw trailingBytes(*size);
      info.count = info.checkedCount = *size / kTriple;
    }
  }

  PointFileError trailingBytes(uint64_t size) const {
    const uint64_t trailing = size % kTriple;
    return PointFileError::atByte(src.name(), size - trailing,
                                  "size " + std::to_string(size) +
                                      " bytes is not a multiple of 12 (float32 x y z): " +
                                      std::to_string(trailing) + " trailing bytes");
  }

  void readInto(PointChunk& c, size_t maxPoints) override {
    const uint64_t start = src.offset();
    const std::span<const std::byte> b = src.take(maxPoints * kTriple);
    if (b.size() % kTriple != 0) throw trailingBytes(start + b.size());
    c.points.reserve(b.size() / kTriple);
    for (size_t i = 0; i < b.size(); i += kTriple) {
      const glm::dvec3 p(std::bit_cast<float>(parse::loadLE<uint32_t>(&b[i])),
                         std::bit_cast<float>(parse::loadLE<uint32_t>(&b[i + 4])),
                         std::bit_cast<float>(parse::loadLE<uint32_t>(&b[i + 8])));
      if (!addPosition(c, p))
        throw PointFileError::atByte(src.name(), start + i,
                                     "position minus the origin is out of range for float");
    }
  }
};

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return ext;
}

bool startsWith(std::span<const std::byte> b, std::string_view magic) {
  return b.size() >= magic.size() && parse::asText(b.first(magic.size())) == magic;
}

std::unique_ptr<PointReader::Format> openSource(ByteSource src, PointFileFormat format,
                                                const std::string& ext) {
  if (format == PointFileFormat::Auto) {
    const std::span<const std::byte> head = src.peek(5);
    format = ext == ".ply"                                              ? PointFileFormat::Ply
             : ext == ".f32"                                            ? PointFileFormat::F32
             : ext == ".las"                                            ? PointFileFormat::Las
             : ext == ".pcd"                                            ? PointFileFormat::Pcd
             : startsWith(head, "ply\n") || startsWith(head, "ply\r\n") ? PointFileFormat::Ply
             : startsWith(head, "LASF")                                 ? PointFileFormat::Las
                                                                        : PointFileFormat::Text;
  }
  switch (format) {
    case PointFileFormat::Ply:
      return openPlyPoints(std::move(src));
    case PointFileFormat::F32:
      return std::make_unique<F32Points>(std::move(src));
    case PointFileFormat::Las:
      return openLasPoints(std::move(src));
    case PointFileFormat::Pcd:
      return openPcdPoints(std::move(src));
    default:
      return openTextPoints(std::move(src));
  }
}

}  // namespace

PointReader::PointReader(std::unique_ptr<Format> f) : f_(std::move(f)) {}
PointReader::PointReader(PointReader&&) noexcept = default;
PointReader& PointReader::operator=(PointReader&&) noexcept = default;
PointReader::~PointReader() = default;

PointReader PointReader::open(const std::string& path, PointFileFormat format) {
  const std::string ext = lowerExtension(path);
  // No LASzip in Debian bookworm: say so before opening, whatever the file holds.
  if (ext == ".laz" && format == PointFileFormat::Auto)
    throw PointFileError::whole(path,
                                "LAZ is compressed LAS, which lookout cannot read; decompress it "
                                "to .las first (e.g. pdal translate in.laz out.las)");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw PointFileError::whole(path, "is a directory, not a file");
  return PointReader(openSource(ByteSource::file(path), format, ext));
}

PointReader PointReader::fromMemory(std::span<const std::byte> bytes, const std::string& name,
                                    PointFileFormat format) {
  return PointReader(openSource(ByteSource::memory(bytes, name), format, lowerExtension(name)));
}

const PointFileInfo& PointReader::info() const {
  return f_->info;
}
const std::vector<std::string>& PointReader::warnings() const {
  return f_->warnings;
}
void PointReader::setOrigin(const glm::dvec3& origin) {
  f_->origin = origin;
}
void PointReader::keepFilePositions(bool keep) {
  f_->keepFile = keep;
}
uint64_t PointReader::pointsRead() const {
  return f_->read;
}
size_t PointReader::bufferBytes() const {
  return f_->src.bufferBytes();
}

bool PointReader::next(PointChunk& chunk, size_t maxPoints) {
  chunk.clear();
  f_->readInto(chunk, std::max<size_t>(maxPoints, 1));
  f_->read += chunk.size();
  return chunk.size() > 0;
}

}  // namespace lookout::scene
