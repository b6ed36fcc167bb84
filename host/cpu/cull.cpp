#include "cpu/cull.h"

#include <cmath>

namespace lookout::cpu {

float planeDistance(const glm::vec4& p, const gpu::CullParams& params, const glm::vec4& n) {
  const glm::vec4& e = params.eye;
  return (p.x - e.x) * n.x + (p.y - e.y) * n.y + (p.z - e.z) * n.z;
}

Verdict classify(const glm::vec4& p, const gpu::CullParams& params) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return Verdict::NonFinite;
  const float d = planeDistance(p, params, params.Out);
  if (d > params.Out.w) {
    if (params.cullMode == gpu::kCullModeFrustum) {
      if (d >= params.farPlane.x) return Verdict::BeyondFar;
      for (const glm::vec4& side : params.sides)
        if (planeDistance(p, params, side) < -side.w) return Verdict::OutsideSides;
    }
    return Verdict::Kept;
  }
  return Verdict::Behind;
}

CullResult cullPoints(std::span<const glm::vec4> points, const gpu::CullParams& params,
                      uint32_t firstIndex) {
  CullResult r;
  r.stats.pointsIn = points.size();
  for (uint32_t i = 0; i < points.size(); ++i) {
    const glm::vec4& p = points[i];
    switch (classify(p, params)) {
      case Verdict::Kept:
        r.keptIndices.push_back(firstIndex + i);
        r.survivors.push_back(params.Tr * glm::vec4(glm::vec3(p), 1.0f));
        break;
      case Verdict::NonFinite:
        ++r.stats.nonFinite;
        break;
      case Verdict::Behind:
        ++r.stats.behind;
        break;
      case Verdict::BeyondFar:
        ++r.stats.beyondFar;
        break;
      case Verdict::OutsideSides:
        ++r.stats.outsideSides;
        break;
    }
  }
  r.stats.kept = r.survivors.size();
  r.stats.culled = r.stats.pointsIn - r.stats.kept;
  return r;
}

}  // namespace lookout::cpu
