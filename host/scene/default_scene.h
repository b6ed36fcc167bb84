// The lattice scene (`--scene lattice`, and the points of the default scene, object_scenes.h): a
// lattice of point-sampled spheres all around the article's camera (so about half of it is
// behind the camera and culled) and a small marker sphere on the point the article verifies,
// (-2, sqrt 2, 2), which lands on the image centre. Also PointScene, the type of every point
// scene.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace lookout::scene {

struct PointScene {
  std::string name;
  std::vector<glm::vec4> points;         // world space relative to `origin`, w = 1
  glm::vec3 boundsMin{0}, boundsMax{0};  // of `points` (relative to `origin`)
  // Where a file's coordinates are large (docs/conventions.md, "Large coordinates"), points are
  // file coordinates minus this, chosen from the file's bounds; 0 otherwise.
  glm::dvec3 origin{0.0};
  // The colour each point is drawn in, RGBA8 sRGB with R in bits 0-7 and A in bits 24-31, after
  // --color (scene/color_mode.h); empty: the GPU's depth ramp. Alpha is not drawn: points are
  // opaque.
  std::vector<uint32_t> colors;
  // The attributes as read from the file, each empty or one per point.
  std::vector<uint32_t> fileColors;  // same packing as colors
  std::vector<float> intensity;
  std::vector<uint8_t> classification;
};

struct LatticeSceneOptions {
  int latticeHalfCount = 6;     // spheres per axis = 2 * this
  float latticeSpacing = 4.0f;  // centres at +-2, +-6, ... (spacing 4)
  float sphereRadius = 0.5f;
  uint32_t pointsPerSphere = 480;  // 1728 spheres * 480 + marker ~ 0.83M points
  uint32_t markerPoints = 4000;
  float markerRadius = 0.08f;
  uint32_t seed = 1;
};

// Deterministic: the same options give the same points, bit for bit, on every platform (no
// std:: distributions, whose output is implementation-defined).
PointScene makeLatticeScene(const LatticeSceneOptions& options = {});

}  // namespace lookout::scene
