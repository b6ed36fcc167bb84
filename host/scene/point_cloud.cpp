#include "scene/point_cloud.h"

#include <cmath>
#include <new>

namespace lookout::scene {

namespace {

constexpr size_t kChunk = size_t(1) << 20;

bool isFinite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

void appendAttributes(PointScene& s, const PointChunk& c) {
  append(s.fileColors, c.colors);
  append(s.intensity, c.intensity);
  append(s.classification, c.classification);
}

// The bounds of the finite points of `points` (relative to their origin); false if none is.
bool finiteBounds(const std::vector<glm::vec4>& points, glm::vec3& lo, glm::vec3& hi) {
  bool any = false;
  for (const glm::vec4& p : points) {
    const glm::vec3 v(p);
    if (!isFinite(glm::dvec3(v))) continue;
    lo = any ? glm::min(lo, v) : v;
    hi = any ? glm::max(hi, v) : v;
    any = true;
  }
  return any;
}

// Where the positions had more precision than float: read them in double, then subtract the
// origin their bounds give.
void readThroughDouble(PointReader& r, PointScene& s) {
  r.keepFilePositions(true);
  std::vector<glm::dvec3> file;
  Bounds b;
  bool any = false;
  for (PointChunk c; r.next(c, kChunk);) {
    for (const glm::dvec3& p : c.filePositions) {
      if (!isFinite(p)) continue;
      b.min = any ? glm::min(b.min, p) : p;
      b.max = any ? glm::max(b.max, p) : p;
      any = true;
    }
    append(file, c.filePositions);
    append(s.points, c.points);
    appendAttributes(s, c);
  }
  s.origin = any ? chooseOrigin(b) : glm::dvec3(0.0);
  if (s.origin == glm::dvec3(0.0)) return;  // the points read are already relative to 0
  for (size_t i = 0; i < file.size(); ++i)
    s.points[i] = glm::vec4(glm::vec3(file[i] - s.origin), 1.0f);
}

void load(PointReader& r, PointScene& s) {
  s.points.reserve(size_t(r.info().checkedCount));
  if (r.info().bounds || r.info().floatPositions) {
    if (r.info().bounds) s.origin = chooseOrigin(*r.info().bounds);
    r.setOrigin(s.origin);
    for (PointChunk c; r.next(c, kChunk);) {
      append(s.points, c.points);
      appendAttributes(s, c);
    }
    if (r.info().bounds) return;
    // Float positions: the origin subtracted now, in double, is exact as if while reading.
    glm::vec3 lo, hi;
    if (!finiteBounds(s.points, lo, hi)) return;
    s.origin = chooseOrigin({glm::dvec3(lo), glm::dvec3(hi)});
    if (s.origin == glm::dvec3(0.0)) return;
    for (glm::vec4& p : s.points) p = glm::vec4(glm::vec3(glm::dvec3(p) - s.origin), 1.0f);
    return;
  }
  readThroughDouble(r, s);
}

}  // namespace

glm::dvec3 chooseOrigin(const Bounds& b) {
  const glm::dvec3 m = glm::max(glm::abs(b.min), glm::abs(b.max));
  if (std::fmax(m.x, std::fmax(m.y, m.z)) < kLargeCoordinate) return glm::dvec3(0.0);
  return glm::round(0.5 * b.min + 0.5 * b.max);  // min + max overflows near the end of double
}

LoadedPoints loadPointScene(const std::string& path, PointFileFormat format) {
  PointReader r = PointReader::open(path, format);
  LoadedPoints out;
  out.scene.name = path;
  try {
    load(r, out.scene);
  } catch (const std::bad_alloc&) {
    throw PointFileError::whole(
        path, "not enough memory to hold its " + std::to_string(r.pointsRead()) + "+ points");
  }
  finiteBounds(out.scene.points, out.scene.boundsMin, out.scene.boundsMax);
  out.info = r.info();
  out.warnings = r.warnings();
  return out;
}

}  // namespace lookout::scene
