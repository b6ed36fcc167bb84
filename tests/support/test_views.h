// The camera and view of the GPU raster tests: the article's camera (support/article_camera.h)
// and a small view with a fixed depth ramp.
#pragma once

#include "support/article_camera.h"

#include "cpu/raster.h"
#include "gpu/compute_raster.h"
#include "gpu/renderer.h"
#include "gpu/view_settings.h"

#include <cstdint>

namespace lookout::test {

inline gpu::ViewSettings rasterView(uint32_t w, uint32_t h, float pointSize, float depthFar = 12) {
  gpu::ViewSettings v;
  v.width = w;
  v.height = h;
  v.pointSize = pointSize;
  v.depthNear = 0;
  v.depthFar = depthFar;
  return v;
}

// The CPU raster reference's input for a frame: the cull's gathered output, drawn with the
// view's projection and size and the device's subpixel grid and side clipping. It points into
// `out`, which must outlive it.
inline cpu::RasterInput referenceInput(const gpu::Context& ctx, const gpu::CullOutput& out,
                                       const gpu::ViewSettings& v) {
  cpu::RasterInput in;
  in.survivors = out.survivors;
  in.drawCmds = out.drawCmds;
  in.projection = gpu::projection(v);
  in.pointSize = v.pointSize;
  in.width = v.width;
  in.height = v.height;
  in.subpixels = gpu::ComputeRaster::subpixels(ctx);
  in.clipXY = ctx.pointsClippedAtSides;
  return in;
}

}  // namespace lookout::test
