#include "scene/default_scene.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace lookout::scene {

namespace {

// std::mt19937's sequence is fixed by the standard; mapping it to [0,1) by hand keeps the scene
// identical across standard libraries.
float unit(std::mt19937& rng) {
  return float(rng() >> 8) * (1.0f / 16777216.0f);
}

void addSphere(std::vector<glm::vec4>& out, glm::vec3 centre, float radius, uint32_t count,
               std::mt19937& rng) {
  for (uint32_t i = 0; i < count; ++i) {
    // Archimedes: z uniform in [-1, 1] and a uniform angle give a uniform point on the sphere.
    const float z = 2.0f * unit(rng) - 1.0f;
    const float phi = 6.28318530718f * unit(rng);
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    out.emplace_back(centre + radius * glm::vec3(r * std::cos(phi), r * std::sin(phi), z), 1.0f);
  }
}

}  // namespace

PointScene makeLatticeScene(const LatticeSceneOptions& o) {
  PointScene s;
  s.name = "default";
  std::mt19937 rng(o.seed);
  const int n = o.latticeHalfCount;
  s.points.reserve(size_t(8) * n * n * n * o.pointsPerSphere + o.markerPoints);
  for (int ix = -n; ix < n; ++ix)
    for (int iy = -n; iy < n; ++iy)
      for (int iz = -n; iz < n; ++iz) {
        const glm::vec3 c = o.latticeSpacing * (glm::vec3(ix, iy, iz) + 0.5f);
        addSphere(s.points, c, o.sphereRadius, o.pointsPerSphere, rng);
      }
  // The article's verified point: looking up 45 degrees from (-1,0,1), "directly at" it.
  addSphere(s.points, glm::vec3(-2.0f, std::sqrt(2.0f), 2.0f), o.markerRadius, o.markerPoints, rng);
  const float extent = o.latticeSpacing * float(n) + o.sphereRadius;
  s.boundsMin = glm::vec3(-extent);
  s.boundsMax = glm::vec3(extent);
  return s;
}

}  // namespace lookout::scene
