#include "gpu/rasters.h"

#include "gpu/render_target.h"

namespace lookout::gpu {

const char* rasterKindName(RasterKind kind) {
  switch (kind) {
    case RasterKind::Auto:
      return "auto";
    case RasterKind::Pipeline:
      return "pipeline";
    case RasterKind::Compute:
      return "compute";
    case RasterKind::Compute32:
      return "compute32";
  }
  return "?";
}

Rasters::Rasters(const Context& ctx) : ctx_(ctx), pipeline_(ctx) {}

void Rasters::bind(const RasterBindings& bindings) {
  bindings_ = bindings;
  pipeline_.bindCull(bindings_);
  if (compute_) compute_->bindCull(bindings_);
}

PointRaster& Rasters::choose(RasterKind kind, RasterSplit split, uint32_t points,
                             const ViewSettings& view) {
  if (kind == RasterKind::Pipeline) return pipeline_;
  if (kind == RasterKind::Auto) {
    // No points: the pipeline draws nothing for free, the compute rasterizer would still clear
    // and resolve the whole image.
    if (points == 0) return pipeline_;
    if (!targetFillable(ctx_) || !ComputeRaster::fits(ctx_, view.width, view.height))
      return pipeline_;
    kind = ctx_.features.int64Atomics ? RasterKind::Compute : RasterKind::Compute32;
  }
  return compute(kind, split);
}

ComputeRaster& Rasters::compute(RasterKind kind, RasterSplit split) {
  if (!compute_ || computeKind_ != kind || computeSplit_ != split) {
    compute_.reset();  // the old one first: a throw below leaves no half-made rasterizer
    auto raster = std::make_unique<ComputeRaster>(ctx_, kind == RasterKind::Compute, split);
    raster->bindCull(bindings_);
    compute_ = std::move(raster);
    computeKind_ = kind;
    computeSplit_ = split;
  }
  return *compute_;
}

}  // namespace lookout::gpu
