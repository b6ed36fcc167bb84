#include "app/bench/bench_scene.h"
#include "app/bench/bench_util.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lookout::app {

Camera benchCamera() {
  Camera c = makeCamera({-1, 0, 1}, {-2, 0, 2});
  pitch(c, kPi / 4);
  return c;
}

std::vector<glm::vec4> frustumPoints(uint64_t n, const Camera& camera, const BenchFrustum& f) {
  if (!(f.nearDepth > 0 && f.nearDepth < f.farDepth && f.fovYRadians > 0 && f.fovYRadians < kPi &&
        f.aspect > 0))
    throw std::invalid_argument("frustumPoints: not a frustum (depths " +
                                std::to_string(f.nearDepth) + ".." + std::to_string(f.farDepth) +
                                ")");
  const glm::dvec3 r = right(camera.R), u = up(camera.R), o = out(camera.R);
  const double ty = std::tan(f.fovYRadians / 2), tx = ty * f.aspect;
  const double n3 = f.nearDepth * f.nearDepth * f.nearDepth;
  const double f3 = f.farDepth * f.farDepth * f.farDepth;
  Pcg32 rng(9);
  std::vector<glm::vec4> points(n);
  for (glm::vec4& p : points) {
    // The inverse of the depth's distribution (density ~ z^2): z = cbrt(near^3 + s (far^3 -
    // near^3)).
    const double z = std::cbrt(n3 + rng.unit() * (f3 - n3));
    // Inside the image by a margin of 1% of its half-size, so float rounding keeps every point in.
    const double x = (2 * rng.unit() - 1) * 0.99 * z * tx;
    const double y = (2 * rng.unit() - 1) * 0.99 * z * ty;
    p = glm::vec4(glm::vec3(camera.eye + x * r + y * u + z * o), 1.0f);
  }
  return points;
}

}  // namespace lookout::app
