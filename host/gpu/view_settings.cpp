#include "gpu/view_settings.h"

#include <glm/ext/matrix_clip_space.hpp>

namespace lookout::gpu {

glm::mat4 projection(const ViewSettings& view) {
  const float aspect = float(view.width) / float(view.height);
  glm::mat4 P =
      glm::perspectiveLH_ZO(float(view.fovYRadians), aspect, view.nearPlane, view.farPlane);
  P[1][1] = -P[1][1];
  return P;
}

DrawParams makeDrawParams(const ViewSettings& view) {
  DrawParams d{};
  d.projection = projection(view);
  d.depthRange = glm::vec4(view.depthNear, view.depthFar, 0, 0);
  d.pointSize = view.pointSize;
  return d;
}

}  // namespace lookout::gpu
