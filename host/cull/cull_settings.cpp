#include "cull/cull_settings.h"

#include <cmath>

namespace lookout {

const char* cullModeName(CullMode mode) {
  return mode == CullMode::Frustum ? "frustum" : "behind";
}

std::array<glm::dvec3, 4> frustumSidePlanes(const Camera& camera, double fovY, double aspect) {
  const double tanY = std::tan(fovY / 2), tanX = tanY * aspect;
  const glm::dvec3 o = out(camera.R), r = right(camera.R), u = up(camera.R);
  return {tanX * o - r, tanX * o + r, tanY * o - u, tanY * o + u};
}

std::array<glm::dvec4, 4> frustumSides(const Camera& camera, const CullSettings& settings,
                                       bool unit) {
  std::array<glm::dvec4, 4> sides;
  if (settings.orthoWidth > 0) {
    const double hx = 0.5 * settings.orthoWidth, hy = hx / settings.aspect;
    const glm::dvec3 r = right(camera.R), u = up(camera.R);
    sides = {glm::dvec4(-r, hx), glm::dvec4(r, hx), glm::dvec4(-u, hy), glm::dvec4(u, hy)};
    return sides;
  }
  const auto n = frustumSidePlanes(camera, settings.fovY, settings.aspect);
  for (int k = 0; k < 4; ++k) sides[k] = glm::dvec4(unit ? glm::normalize(n[k]) : n[k], 0.0);
  return sides;
}

}  // namespace lookout
