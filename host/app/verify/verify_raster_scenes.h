// The scenes `lookout verify --raster` draws: each aims at one way a rasterizer can go wrong
// (a point on the wrong side of a pixel edge, a tie broken differently, a clipped point drawn,
// a chunk seam losing points), small enough that all of them run in a few seconds.
#pragma once

#include "gpu/cull_params.h"
#include "gpu/view_settings.h"
#include "math/camera.h"

#include <string>
#include <vector>

namespace lookout::app {

struct RasterScene {
  std::string name;
  std::vector<glm::vec4> points;  // world space, w = 1
  gpu::ViewSettings view;         // pointSize is replaced by each of `sizes`
  gpu::CullParams params;
  std::vector<float> sizes;
  bool seams = false;  // cull and splat in chunks of a few segments (gpu::Points::setLimits)
};

// The same scenes for the same seed and camera, on every machine (no std distributions).
std::vector<RasterScene> makeRasterScenes(uint32_t seed, const Camera& cam);

}  // namespace lookout::app
