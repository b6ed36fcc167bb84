// `lookout verify --raster`: the compute rasterizer's words (shared.h "Compute raster") against
// the CPU reference (host/cpu/raster.h) on the scenes of app/verify/verify_raster_scenes.h, in
// every compute kernel the device has, pixel for pixel. Exit 1 on any difference.
#pragma once

#include "app/cli/gpu_session.h"
#include "math/camera.h"

#include <cstdint>

namespace lookout::app {

int verifyRaster(uint32_t seed, const Camera& cam, const DeviceArgs& device);

}  // namespace lookout::app
