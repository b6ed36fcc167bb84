// The camera and view of the GPU raster tests: the article's camera (eye (-1, 0, 1) toward
// (-2, 0, 2), pitched up 45 degrees) and a small view with a fixed depth ramp.
#pragma once

#include "gpu/view_settings.h"
#include "math/angles.h"
#include "math/camera.h"
#include "math/move.h"

#include <cstdint>

namespace lookout::test {

inline Camera articleCamera() {
  Camera cam = makeCamera({-1, 0, 1}, {-2, 0, 2});
  pitch(cam, kPi / 4);
  return cam;
}

inline gpu::ViewSettings rasterView(uint32_t w, uint32_t h, float pointSize, float depthFar = 12) {
  gpu::ViewSettings v;
  v.width = w;
  v.height = h;
  v.pointSize = pointSize;
  v.depthNear = 0;
  v.depthFar = depthFar;
  return v;
}

}  // namespace lookout::test
