#include "gpu/camera_pass.h"

namespace lookout::gpu {

CameraPass::CameraPass(const Context& ctx, uint32_t width, uint32_t height)
    : target_(ctx, width, height) {}

void CameraPass::set(const vec4& background, std::initializer_list<TargetDraw*> draws,
                     bool overLast) {
  background_ = background;
  overLast_ = overLast;
  draws_.clear();
  for (TargetDraw* d : draws)
    if (d) draws_.push_back(d);
}

void CameraPass::record(VkCommandBuffer cmd) {
  TargetFill fill;
  fill.depthTestedLater = draws_.size() > 1 || readDepth_;
  fill.keepLast = overLast_;
  for (size_t i = 0; i < draws_.size(); ++i)
    draws_[i]->recordBeforeTarget(cmd, i == 0 ? &fill : nullptr);
  target_.begin(cmd, background_, fill);
  for (TargetDraw* d : draws_) d->recordInTarget(cmd, target_);
  target_.end(cmd);
}

}  // namespace lookout::gpu
