#include "cpu/cull.h"

#include <cmath>

namespace lookout::cpu {

float signedDistance(const glm::vec4& p, const gpu::CullParams& params) {
  const glm::vec4& e = params.eye;
  const glm::vec4& o = params.Out;
  return (p.x - e.x) * o.x + (p.y - e.y) * o.y + (p.z - e.z) * o.z;
}

bool finite(const glm::vec4& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

bool keep(const glm::vec4& p, const gpu::CullParams& params) {
  return finite(p) && signedDistance(p, params) > params.Out.w;
}

CullResult cullPoints(std::span<const glm::vec4> points, const gpu::CullParams& params) {
  CullResult r;
  r.stats.pointsIn = uint32_t(points.size());
  for (uint32_t i = 0; i < points.size(); ++i) {
    const glm::vec4& p = points[i];
    if (keep(p, params)) {
      r.keptIndices.push_back(i);
      r.survivors.push_back(params.Tr * glm::vec4(glm::vec3(p), 1.0f));
    } else if (!finite(p)) {
      ++r.stats.nonFinite;
    }
  }
  r.stats.kept = uint32_t(r.survivors.size());
  r.stats.culled = r.stats.pointsIn - r.stats.kept;
  return r;
}

}  // namespace lookout::cpu
