#include "index/quantize.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lookout::index {

namespace {

bool fitsInt32(double steps) {
  return steps < 2147483647.0;
}

}  // namespace

Quantization chooseQuantization(const scene::Bounds& tight,
                                const std::optional<glm::dvec3>& lasScale,
                                const std::optional<glm::dvec3>& lasOffset) {
  Quantization q;
  if (lasScale && lasOffset && glm::all(glm::greaterThan(*lasScale, glm::dvec3(0.0)))) {
    // The LAS's integers are int32 already, so its own scale and offset always fit.
    q.scale = *lasScale;
    q.offset = *lasOffset;
    q.exact = true;
    q.source = "the LAS's own";
    return q;
  }
  const glm::dvec3 extent = tight.max - tight.min;
  const double largest = std::max({extent.x, extent.y, extent.z});
  // The finest power of ten with the extent within 2^30 steps; 1e-9 at the finest, far below
  // what a float32 or a printed coordinate holds.
  double step = 1e-9;
  while (largest / step > 1073741824.0) step *= 10.0;
  q.scale = glm::dvec3(step);
  q.offset = tight.min;
  q.source = "chosen from the extent";
  return q;
}

Box rootCube(const scene::Bounds& tight, const Quantization& q) {
  const glm::dvec3 extent = tight.max - tight.min;
  const double side =
      std::max({extent.x, extent.y, extent.z}) + std::max({q.scale.x, q.scale.y, q.scale.z});
  return Box{tight.min, tight.min + glm::dvec3(side)};
}

int32_t quantize(const Quantization& q, int axis, double v) {
  const double steps = std::round((v - q.offset[axis]) / q.scale[axis]);
  if (!fitsInt32(std::fabs(steps)))
    throw std::runtime_error("coordinate " + std::to_string(v) + " is more than 2^31 steps of " +
                             std::to_string(q.scale[axis]) + " from the offset " +
                             std::to_string(q.offset[axis]));
  return int32_t(steps);
}

}  // namespace lookout::index
