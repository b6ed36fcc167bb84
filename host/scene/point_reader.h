// A point file read in chunks, in file order: what `lookout render` and `lookout cull` load a
// scene from (scene/point_cloud.h) and what a streaming path reads a file larger than memory
// through. The formats and their rules are in point_file.h and docs/conventions.md ("Point
// files").
//
//   PointReader r = PointReader::open(path);     // reads the header only
//   r.setOrigin(chosen);                        // before the first chunk (default 0)
//   for (PointChunk c; r.next(c, 1 << 20);) ...  // at most 2^20 points a chunk
//
// Memory: for .f32, binary PLY and LAS the reader holds one chunk of records and its output,
// whatever the file's size; text and ASCII PLY hold one chunk and one buffer of lines (at most
// 16 MiB a line). The header is checked against the file's size where it is known (a regular
// file): a count the file cannot hold is an error at open(), before any point is read.
//
// Errors are PointFileError (point_file.h), one line naming the file and the line or byte.
// Tolerated oddities (an unknown PLY header line) are warnings(), one line each, for the caller
// to print.
#pragma once

#include "scene/point_file.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lookout::scene {

// Colours pack as RGBA8 sRGB, R in bits 0-7, A in bits 24-31.
inline uint32_t packRgba(uint32_t r, uint32_t g, uint32_t b, uint32_t a = 255) {
  return r | g << 8 | b << 16 | a << 24;
}

struct PointChunk {
  std::vector<glm::vec4> points;          // file position - origin, w = 1
  std::vector<glm::dvec3> filePositions;  // the file's positions, if keepFilePositions(true)
  // Each empty where the file has no such attribute, else one per point.
  std::vector<uint32_t> colors;
  std::vector<float> intensity;
  std::vector<uint8_t> classification;

  size_t size() const { return points.size(); }
  void clear();
};

struct Bounds {
  glm::dvec3 min{0.0}, max{0.0};
};

struct PointFileInfo {
  PointFileFormat format = PointFileFormat::Text;
  std::string description;        // "PLY binary_big_endian", "LAS 1.4, point format 7", ...
  std::optional<uint64_t> count;  // from the header (PLY, LAS) or the size (.f32)
  std::optional<Bounds> bounds;   // from the header (LAS)
  // A count checked against the file's size, safe to allocate for up front; 0 if unknown.
  uint64_t checkedCount = 0;
  // From the header (PLY, LAS); for text, known once the first chunk is read (the header line
  // or the first row decides).
  bool hasColors = false, hasIntensity = false, hasClassification = false;
  // The positions are float32 in the file (.f32, PLY float x/y/z): subtracting an origin chosen
  // after reading them, in double, gives what subtracting it while reading would.
  bool floatPositions = false;
  // A LAS header's scale and offset (position = integer * scale + offset); an index keeps them.
  std::optional<glm::dvec3> lasScale, lasOffset;
};

class PointReader {
 public:
  // Opens the file and reads its header. Auto picks the format by extension (.ply .f32 .las;
  // .laz is an error: compressed), else by magic ("ply", "LASF"), else text.
  static PointReader open(const std::string& path, PointFileFormat format = PointFileFormat::Auto);
  // The same on bytes in memory (which must outlive the reader); `name` is what errors name.
  static PointReader fromMemory(std::span<const std::byte> bytes, const std::string& name,
                                PointFileFormat format = PointFileFormat::Auto);
  PointReader(PointReader&&) noexcept;
  PointReader& operator=(PointReader&&) noexcept;
  ~PointReader();

  const PointFileInfo& info() const;
  const std::vector<std::string>& warnings() const;
  // Subtracted (in double) from every position read after this call.
  void setOrigin(const glm::dvec3& origin);
  void keepFilePositions(bool keep);
  // Replaces `chunk` with the next at most maxPoints (>= 1) points; false when none are left.
  // The attribute vectors keep their emptiness for the whole file.
  bool next(PointChunk& chunk, size_t maxPoints);
  uint64_t pointsRead() const;
  // The memory the reader itself holds for the file (its read buffer), apart from the chunk.
  size_t bufferBytes() const;

  struct Format;  // one per file format (point_reader.cpp, text_points.cpp, ply_file.cpp, ...)

 private:
  explicit PointReader(std::unique_ptr<Format> f);
  std::unique_ptr<Format> f_;
};

}  // namespace lookout::scene
