// The `pipeline` rasterizer: the survivors drawn as fixed-function points with
// vkCmdDrawIndirect, one DrawCmd per segment, in segment order (so in input order).
#pragma once

#include "gpu/owned.h"
#include "gpu/point_raster.h"

namespace lookout::gpu {

class PipelineRaster : public PointRaster {
 public:
  explicit PipelineRaster(const Context& ctx);
  const char* name() const override { return "pipeline"; }
  void recordInTarget(VkCommandBuffer cmd, const RenderTarget& target) override;
  // The point sizes the device can draw ([1, 1] without largePoints).
  float maxPointSize() const { return maxPointSize_; }

 private:
  const Context& ctx_;
  float maxPointSize_ = 1.0f;
  vk::PipelineLayout layout_;
  vk::Pipeline pipeline_;  // for the RenderTarget formats (render_target.h)
};

}  // namespace lookout::gpu
