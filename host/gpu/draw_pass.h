// The graphics pass: draws the cull's survivors (view-space vec4s) as points with
// vkCmdDrawIndirect into an offscreen colour + depth target (RenderTarget), then copies the
// colour image into a host-visible buffer.
#pragma once

#include "gpu/render_target.h"
#include "gpu/resources.h"
#include "shared.h"

#include <cstdint>
#include <span>

namespace lookout::gpu {

class DrawPass {
 public:
  DrawPass(const Context& ctx, uint32_t width, uint32_t height);
  ~DrawPass();
  DrawPass(const DrawPass&) = delete;
  DrawPass& operator=(const DrawPass&) = delete;

  // Records: clear to `background` (linear RGBA; the sRGB image stores it encoded), draw the
  // survivors with one DrawCmd per segment (in segment order, so in input order), copy the image
  // to the readback buffer and make it visible to the host. The caller barriers the cull's
  // writes before this.
  void record(VkCommandBuffer cmd, const Buffer& survivors, const Buffer& drawCmds,
              uint32_t drawCount, const DrawParams& params, const vec4& background) const;
  // Only the draw of the survivors, for a frame that begins and ends target() itself and draws
  // more into it (PointRenderer's mixed frame).
  void recordPoints(VkCommandBuffer cmd, const Buffer& survivors, const Buffer& drawCmds,
                    uint32_t drawCount, const DrawParams& params) const;
  const RenderTarget& target() const { return target_; }

  // RGBA8, sRGB-encoded, row 0 at the top, valid after the submission completed.
  std::span<const uint8_t> pixels() const { return target_.pixels(); }
  uint32_t width() const { return target_.width(); }
  uint32_t height() const { return target_.height(); }
  // The point sizes the device can draw ([1, 1] without largePoints).
  float maxPointSize() const { return maxPointSize_; }

 private:
  const Context& ctx_;
  RenderTarget target_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  float maxPointSize_ = 1.0f;
  void release();
};

}  // namespace lookout::gpu
