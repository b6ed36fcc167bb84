#include "support/article_camera.h"

#include "math/angles.h"
#include "math/move.h"

namespace lookout::test {

Camera articleCamera() {
  Camera cam = makeCamera({-1, 0, 1}, {-2, 0, 2});
  pitch(cam, kPi / 4);
  return cam;
}

glm::dvec3 worldFromView(const Camera& cam, glm::dvec3 v) {
  return cam.eye + v.x * right(cam.R) + v.y * up(cam.R) + v.z * out(cam.R);
}

}  // namespace lookout::test
