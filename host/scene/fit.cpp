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

Fit fitCamera(const Bounds& bounds, const Camera& direction, double fovYRadians, double aspect) {
  Fit f;
  f.target = 0.5 * (bounds.min + bounds.max);
  f.radius = 0.5 * glm::length(bounds.max - bounds.min);
  if (!(f.radius > 0.0)) f.radius = 1.0;
  const double halfY = 0.5 * fovYRadians;
  const double halfX = std::atan(std::tan(halfY) * aspect);
  f.distance = f.radius / std::sin(std::min(halfY, halfX));
  f.camera = direction;
  f.camera.eye = f.target - f.distance * glm::dvec3(out(direction.R));
  return f;
}

}  // namespace lookout::scene
