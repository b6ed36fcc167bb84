#include "gpu/view_settings.h"

#include <glm/ext/matrix_clip_space.hpp>

#include <cmath>

namespace lookout::gpu {

glm::mat4 projection(const ViewSettings& view) {
  const float aspect = float(view.width) / float(view.height);
  glm::mat4 P =
      glm::perspectiveLH_ZO(float(view.fovYRadians), aspect, view.nearPlane, view.farPlane);
  if (view.orthoWidth > 0) {
    const glm::dvec2 h = halfExtent(view, 0.0);
    P = glm::orthoLH_ZO(float(-h.x), float(h.x), float(-h.y), float(h.y), view.nearPlane,
                        view.farPlane);
  }
  P[1][1] = -P[1][1];
  return P;
}

glm::dvec2 halfExtent(const ViewSettings& view, double z) {
  const double aspect = double(view.width) / double(view.height);
  if (view.orthoWidth > 0) return {0.5 * view.orthoWidth, 0.5 * view.orthoWidth / aspect};
  const double tanY = std::tan(view.fovYRadians / 2);
  return {z * tanY * aspect, z * tanY};
}

DrawParams makeDrawParams(const ViewSettings& view) {
  DrawParams d{};
  d.projection = projection(view);
  d.depthRange = glm::vec4(view.depthNear, view.depthFar, 0, 0);
  d.pointSize = view.pointSize;
  return d;
}

}  // namespace lookout::gpu
