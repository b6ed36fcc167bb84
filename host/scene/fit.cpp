#include "scene/fit.h"

#include "scene/color_mode.h"

#include <algorithm>
#include <cmath>

namespace lookout::scene {

std::optional<Bounds> robustBounds(const std::vector<glm::vec4>& points,
                                   const std::vector<glm::vec4>& spheres) {
  std::optional<Bounds> b;
  std::vector<float> axis[3];
  const size_t n = points.size(), k = std::min(n, kPercentileSample);
  for (size_t j = 0; j < k; ++j) {
    const glm::vec4& p = points[size_t(uint64_t(j) * n / k)];
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) continue;
    for (int a = 0; a < 3; ++a) axis[a].push_back(p[a]);
  }
  if (!axis[0].empty()) {
    b.emplace();
    for (int a = 0; a < 3; ++a) {
      b->min[a] = percentile(axis[a], kFitPercentile);
      b->max[a] = percentile(axis[a], 1.0 - kFitPercentile);
    }
  }
  for (const glm::vec4& s : spheres) {
    const glm::dvec3 c(s), r(std::fabs(double(s.w)));
    if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(r.x)))
      continue;
    if (!b) b = Bounds{c - r, c + r};
    b->min = glm::min(b->min, c - r);
    b->max = glm::max(b->max, c + r);
  }
  return b;
}

namespace {

// Keeps an evenly spread sample of at most kPercentileSample positions.
struct Sample {
  std::vector<glm::dvec3> kept;
  uint64_t seen = 0, stride = 0;  // stride 0: a reservoir (count unknown)
  uint64_t rng = 0x9E3779B97F4A7C15ull;

  void add(const glm::dvec3& p) {
    const uint64_t i = seen++;
    if (stride) {
      if (i % stride == 0 && kept.size() < kPercentileSample) kept.push_back(p);
      return;
    }
    if (kept.size() < kPercentileSample) {
      kept.push_back(p);
      return;
    }
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;  // Knuth's MMIX LCG
    const uint64_t j = (rng >> 11) % (i + 1);
    if (j < kept.size()) kept[size_t(j)] = p;
  }
};

}  // namespace

FileBounds scanBounds(PointReader& reader, size_t chunkPoints) {
  FileBounds out;
  Sample sample;
  if (const auto n = reader.info().count)
    sample.stride = std::max<uint64_t>(1, *n / kPercentileSample + (*n % kPercentileSample != 0));
  reader.keepFilePositions(true);
  for (PointChunk c; reader.next(c, chunkPoints);) {
    for (const glm::dvec3& p : c.filePositions) {
      ++out.points;
      if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) continue;
      out.all.min = out.finite ? glm::min(out.all.min, p) : p;
      out.all.max = out.finite ? glm::max(out.all.max, p) : p;
      ++out.finite;
      sample.add(p);
    }
  }
  std::vector<float> axis[3];
  const glm::dvec3 centre = 0.5 * (out.all.min + out.all.max);  // float keeps the detail near it
  for (const glm::dvec3& p : sample.kept)
    for (int a = 0; a < 3; ++a) axis[a].push_back(float(p[a] - centre[a]));
  for (int a = 0; a < 3; ++a) {
    out.robust.min[a] = centre[a] + percentile(axis[a], kFitPercentile);
    out.robust.max[a] = centre[a] + percentile(axis[a], 1.0 - kFitPercentile);
  }
  return out;
}

Fit fitCamera(const Bounds& bounds, const Camera& direction, double fovYRadians, double aspect) {
  return fitSphere(0.5 * (bounds.min + bounds.max), 0.5 * glm::length(bounds.max - bounds.min),
                   direction, fovYRadians, aspect);
}

Fit fitSphere(const glm::dvec3& centre, double radius, const Camera& direction, double fovYRadians,
              double aspect) {
  Fit f;
  f.target = centre;
  f.radius = radius;
  if (!(f.radius > 0.0)) f.radius = 1.0;
  const double halfY = 0.5 * fovYRadians;
  const double halfX = std::atan(std::tan(halfY) * aspect);
  f.distance = f.radius / std::sin(std::min(halfY, halfX));
  f.camera = direction;
  f.camera.eye = f.target - f.distance * glm::dvec3(out(direction.R));
  return f;
}

}  // namespace lookout::scene

namespace lookout::scene {

Fit fitVertices(const std::vector<glm::vec3>& vertices, const glm::vec4& sphere,
                const Camera& direction, double fovYRadians, double aspect) {
  Fit f = fitSphere(glm::dvec3(sphere), double(sphere.w), direction, fovYRadians, aspect);
  if (vertices.empty()) return f;
  const glm::dvec3 o = out(direction.R), u = up(direction.R), r = right(direction.R);
  const double ty = std::tan(0.5 * fovYRadians) / 1.03, tx = ty * aspect;
  glm::dvec3 target = f.target;
  double d = 0.0;
  // Two rounds of: the distance for this target, then the target moved by the image's offset
  // at that distance; the last round's distance is kept.
  for (int round = 0; round < 3; ++round) {
    d = 0.0;
    for (const glm::vec3& v : vertices) {
      const glm::dvec3 p = glm::dvec3(v) - target;
      const double x = glm::dot(p, r), y = glm::dot(p, u), z = glm::dot(p, o);
      d = std::max(d, std::max(std::fabs(x) / tx, std::fabs(y) / ty) - z);
    }
    if (round == 2) break;
    double lx = INFINITY, hx = -INFINITY, ly = INFINITY, hy = -INFINITY;
    for (const glm::vec3& v : vertices) {
      const glm::dvec3 p = glm::dvec3(v) - target;
      const double depth = std::max(glm::dot(p, o) + d, 1e-9 * d);
      const double x = glm::dot(p, r) / depth, y = glm::dot(p, u) / depth;
      lx = std::min(lx, x), hx = std::max(hx, x), ly = std::min(ly, y), hy = std::max(hy, y);
    }
    target += d * (0.5 * (lx + hx) * r + 0.5 * (ly + hy) * u);
  }
  if (!(d > 0.0) || !std::isfinite(d)) return f;
  f.target = target;
  f.distance = d;
  f.camera.eye = target - d * o;
  return f;
}

}  // namespace lookout::scene
