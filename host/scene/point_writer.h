// Point files written in a stream, for `lookout gen-points`: .f32 (float32 x y z), binary
// little-endian PLY (float or, for large coordinates, double x y z; uchar red green blue) and
// LAS 1.2 (point format 0, or 2 with colours; scale 0.001). Memory use is the caller's chunk:
// the header goes first with the count, and LAS's bounds are written over it at the end.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

namespace lookout::scene {

enum class WriteFormat { F32, Ply, Las };

// By the extension of `path` (.f32 .ply .las); throws std::invalid_argument naming --out.
WriteFormat writeFormatFor(const std::string& path);

struct WrittenPoint {
  glm::dvec3 position;
  uint32_t color = 0;  // RGBA8 (alpha unused)
  uint16_t intensity = 0;
  uint8_t classification = 0;
};

class PointWriter {
 public:
  // Writes the header for `count` points. `colors`: PLY and LAS carry RGB. `doublePositions`:
  // PLY x y z as double (coordinates too large for float to keep their detail).
  PointWriter(std::FILE* f, WriteFormat format, uint64_t count, bool colors, bool doublePositions,
              const glm::dvec3& lasOffset);
  void write(std::span<const WrittenPoint> points);
  // Rewrites what the header could not know at the start (LAS bounds); checks the count.
  void finish();

 private:
  std::FILE* f_;
  WriteFormat format_;
  uint64_t count_, written_ = 0;
  bool colors_, double_;
  glm::dvec3 offset_;
  glm::dvec3 min_{0.0}, max_{0.0};
};

}  // namespace lookout::scene
