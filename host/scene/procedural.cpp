#include "scene/procedural.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <new>
#include <random>
#include <stdexcept>

namespace lookout::scene {

namespace {

// As in default_scene.cpp: mt19937's sequence is standard, the float mapping is ours.
float unit(std::mt19937& rng) {
  return float(rng() >> 8) * (1.0f / 16777216.0f);
}

}  // namespace

PointScene makeGroundGrid(const GroundGridOptions& o) {
  PointScene s;
  s.name = "grid";
  const int lines = int(std::floor(o.extent / o.spacing));
  const uint32_t along = uint32_t(2.0f * o.extent * float(o.pointsPerUnit));
  for (int k = -lines; k <= lines; ++k) {
    const float at = float(k) * o.spacing;
    for (uint32_t i = 0; i <= along; ++i) {
      const float u = -o.extent + float(i) / float(o.pointsPerUnit);
      s.points.emplace_back(u, o.height, at, 1.0f);  // a line along x
      s.points.emplace_back(at, o.height, u, 1.0f);  // a line along z
    }
  }
  s.boundsMin = glm::vec3(-o.extent, o.height, -o.extent);
  s.boundsMax = glm::vec3(o.extent, o.height, o.extent);
  return s;
}

PointScene makePointCloud(const PointCloudOptions& o) {
  PointScene s;
  s.name = "cloud";
  std::mt19937 rng(o.seed);
  s.points.reserve(o.count);
  for (uint64_t i = 0; i < o.count; ++i) {
    // A uniform direction, and a radius that puts more points near the centre (r = R u^2).
    const float z = 2.0f * unit(rng) - 1.0f;
    const float phi = 6.28318530718f * unit(rng);
    const float rxy = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float u = unit(rng);
    const float r = o.radius * u * u;
    s.points.emplace_back(r * rxy * std::cos(phi), r * rxy * std::sin(phi), r * z, 1.0f);
  }
  s.boundsMin = glm::vec3(-o.radius);
  s.boundsMax = glm::vec3(o.radius);
  return s;
}

std::optional<PointScene> makeNamedScene(const std::string& name) {
  if (name == "lattice") return makeLatticeScene();
  if (name == "grid") return makeGroundGrid();
  if (name == "cloud") return makePointCloud();
  if (name.rfind("cloud:", 0) == 0) {
    const std::string n = name.substr(6);
    uint64_t count = 0;
    const auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), count);
    if (ec != std::errc() || end != n.data() + n.size() || count == 0 ||
        count > (uint64_t(1) << 32))
      throw std::invalid_argument("--scene: cloud:N needs N in 1..4294967296, got '" + n + "'");
    PointCloudOptions o;
    o.count = count;
    try {
      return makePointCloud(o);
    } catch (const std::bad_alloc&) {
      throw std::runtime_error("--scene cloud:" + n + ": cannot allocate " +
                               std::to_string(count * sizeof(glm::vec4)) + " bytes for " + n +
                               " points");
    }
  }
  return std::nullopt;
}

const char* sceneNames() {
  return "lattice, grid, cloud, cloud:N";
}

}  // namespace lookout::scene
