// Inside PointReader (point_reader.h): what every file format's reader shares, and the function
// that opens each. Not for use outside host/scene.
#pragma once

#include "scene/byte_source.h"
#include "scene/point_reader.h"

#include <cfloat>
#include <cmath>
#include <memory>

namespace lookout::scene {

struct PointReader::Format {
  ByteSource src;
  PointFileInfo info;
  std::vector<std::string> warnings;
  glm::dvec3 origin{0.0};
  bool keepFile = false;
  uint64_t read = 0;

  explicit Format(ByteSource s) : src(std::move(s)) {}
  virtual ~Format() = default;
  // Appends at most maxPoints points (and their attributes) to an empty chunk.
  virtual void readInto(PointChunk& chunk, size_t maxPoints) = 0;

  // Appends p - origin; false (and nothing appended) if that is finite in double but not in
  // float, for the caller to name where.
  bool addPosition(PointChunk& c, const glm::dvec3& p) {
    const glm::dvec3 d = p - origin;
    for (int a = 0; a < 3; ++a)
      if (std::isfinite(d[a]) && std::fabs(d[a]) > double(FLT_MAX)) return false;
    c.points.emplace_back(float(d.x), float(d.y), float(d.z), 1.0f);
    if (keepFile) c.filePositions.push_back(p);
    return true;
  }
};

std::unique_ptr<PointReader::Format> openTextPoints(ByteSource src);
std::unique_ptr<PointReader::Format> openPlyPoints(ByteSource src);
std::unique_ptr<PointReader::Format> openF32Points(ByteSource src);
std::unique_ptr<PointReader::Format> openLasPoints(ByteSource src);
std::unique_ptr<PointReader::Format> openPcdPoints(ByteSource src);

}  // namespace lookout::scene
