// The two point rasterizers (gpu/point_raster.h) and the choice between them for a frame: the
// pipeline one, made once, and the compute one, made on first use in the kind and work split a
// frame asks for and made again when a frame asks for another (its kind is kept beside it).
#pragma once

#include "gpu/compute_raster.h"
#include "gpu/pipeline_raster.h"
#include "gpu/point_raster.h"
#include "gpu/view_settings.h"

#include <cstdint>
#include <memory>

namespace lookout::gpu {

class Rasters {
 public:
  explicit Rasters(const Context& ctx);
  // The cull's buffers of the frame's points, bound by every rasterizer, also one made later.
  void bind(const RasterBindings& bindings);
  // The rasterizer for a frame of `points` points in `view`. Auto: the compute rasterizer,
  // 64-bit where the device has the atomics, else 32-bit, unless there are no points or the
  // image exceeds what its bindings hold. Throws when an explicit compute kind cannot run.
  PointRaster& choose(RasterKind kind, RasterSplit split, uint32_t points,
                      const ViewSettings& view);
  // The compute rasterizer, for its extras (its words); null before one is made.
  ComputeRaster* compute() const { return compute_.get(); }

 private:
  ComputeRaster& compute(RasterKind kind, RasterSplit split);

  const Context& ctx_;
  RasterBindings bindings_;
  PipelineRaster pipeline_;
  std::unique_ptr<ComputeRaster> compute_;
  RasterKind computeKind_ = RasterKind::Compute;  // of compute_: Compute or Compute32
  RasterSplit computeSplit_ = RasterSplit::Device;
};

}  // namespace lookout::gpu
