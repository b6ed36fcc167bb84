// Random points and cameras for the GPU-vs-CPU tests, from a seed (std::mt19937's sequence is
// fixed by the standard; the mapping to floats is done by hand).
#pragma once

#include "gpu/renderer.h"
#include "math/camera.h"

#include <random>
#include <vector>

namespace lookout::test {

inline float uniform(std::mt19937& rng, float lo, float hi) {
  return lo + (hi - lo) * float(rng() >> 8) * (1.0f / 16777216.0f);
}

inline std::vector<glm::vec4> randomPoints(size_t n, uint32_t seed, float extent = 20.0f) {
  std::mt19937 rng(seed);
  std::vector<glm::vec4> points(n);
  for (auto& p : points)
    p = glm::vec4(uniform(rng, -extent, extent), uniform(rng, -extent, extent),
                  uniform(rng, -extent, extent), 1.0f);
  return points;
}

inline Camera randomCamera(uint32_t seed) {
  std::mt19937 rng(seed * 7919u + 13u);
  for (;;) {
    glm::dvec3 eye(uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5));
    glm::dvec3 target(uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5));
    if (glm::length(target - eye) > 0.1) return makeCamera(eye, target);
  }
}

}  // namespace lookout::test
