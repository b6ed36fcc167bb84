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

}  // namespace lookout
