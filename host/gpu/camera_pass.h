// The camera's image as a pass: whatever the frame draws into it (the points through a
// PointRaster, the kept objects' meshes), in one RenderTarget with one depth buffer, cleared to
// the background, then copied back for the host. Draws run in the order given; inside one
// rendering scope their attachment writes are ordered by rasterization order, so the meshes are
// depth-tested against the points with no barrier between them.
#pragma once

#include "gpu/pass.h"
#include "gpu/render_target.h"

#include <cstdint>
#include <initializer_list>
#include <span>
#include <vector>

namespace lookout::gpu {

// Something drawn into a camera's target. Work that cannot run inside a rendering scope (a
// compute rasterizer's) goes in recordBeforeTarget; the frame's first draw is handed the
// target's TargetFill (render_target.h) there, and may fill every pixel in place of the clear.
class TargetDraw {
 public:
  virtual ~TargetDraw() = default;
  virtual void recordBeforeTarget(VkCommandBuffer, TargetFill* /*first draw only*/) {}
  virtual void recordInTarget(VkCommandBuffer cmd, const RenderTarget& target) = 0;
};

class CameraPass : public Pass {
 public:
  // Throws if the size is outside the device's image limits.
  CameraPass(const Context& ctx, uint32_t width, uint32_t height);

  // This frame's background (linear RGBA) and draws; a null draw is skipped. `overLast`: the
  // target keeps the last frame's image and depth instead of clearing them (unless the first
  // draw fills it).
  void set(const vec4& background, std::initializer_list<TargetDraw*> draws, bool overLast = false);
  void record(VkCommandBuffer cmd) override;
  const char* label() const override { return "camera pass"; }
  // The depth is read after the frame (gpu/pixel_readback.h): the first draw must leave every
  // point's depth in the target even when no later draw tests it.
  void readDepth(bool read) { readDepth_ = read; }
  const RenderTarget& target() const { return target_; }

  // RGBA8, sRGB-encoded, row 0 at the top, valid after the frame's fence.
  std::span<const uint8_t> pixels() const { return target_.pixels(); }
  uint32_t width() const { return target_.width(); }
  uint32_t height() const { return target_.height(); }

 private:
  RenderTarget target_;
  vec4 background_{0, 0, 0, 1};
  bool overLast_ = false;
  bool readDepth_ = false;
  std::vector<TargetDraw*> draws_;
};

}  // namespace lookout::gpu
