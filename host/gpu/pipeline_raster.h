// The `pipeline` rasterizer: the survivors drawn as fixed-function points with
// vkCmdDrawIndirect, one DrawCmd per segment, chunk by chunk in segment order (so in input
// order). Points with their own colours read them in the vertex shader by the survivors' input
// index, bound at each chunk's range (vk/descriptors.h).
#pragma once

#include "gpu/point_raster.h"
#include "vk/descriptors.h"
#include "vk/owned.h"

#include <vector>

namespace lookout::gpu {

class PipelineRaster : public PointRaster {
 public:
  explicit PipelineRaster(const Context& ctx);
  const char* name() const override { return "pipeline"; }
  void bindCull(const RasterBindings& bindings) override;
  void recordInTarget(VkCommandBuffer cmd, const RenderTarget& target) override;
  // The point sizes the device can draw ([1, 1] without largePoints).
  float maxPointSize() const { return maxPointSize_; }

 private:
  const Context& ctx_;
  float maxPointSize_ = 1.0f;
  PipelineBindings bindings_;
  vk::Pipeline pipeline_;  // for the RenderTarget formats (render_target.h)
  RasterBindings cull_;
};

}  // namespace lookout::gpu
