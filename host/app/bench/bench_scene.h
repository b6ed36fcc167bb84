// The scene of `lookout bench`'s render rows: the article's camera (eye (-1,0,1) looking at
// (-2,0,2), pitched up 45 degrees) and points uniform in the volume of its view frustum, so every
// point lands in the image, as issue 9's measurements state (the cull's cube is mostly outside
// the view).
#pragma once

#include "math/angles.h"
#include "math/camera.h"

#include <cstdint>
#include <vector>

namespace lookout::app {

Camera benchCamera();

// The frustum the points fill: vertical field of view, width / height, view depths.
struct BenchFrustum {
  double fovYRadians = kPi / 3;
  double aspect = 16.0 / 9.0;
  double nearDepth = 1.0, farDepth = 40.0;
};

// `n` points (w = 1), uniform in the volume of `camera`'s frustum `f`: the view depth has density
// proportional to depth^2 over [nearDepth, farDepth], the image position is uniform. Deterministic
// (PCG32): the same points on every run and platform. Precondition: 0 < nearDepth < farDepth,
// 0 < fovYRadians < pi, aspect > 0.
std::vector<glm::vec4> frustumPoints(uint64_t n, const Camera& camera, const BenchFrustum& f);

}  // namespace lookout::app
