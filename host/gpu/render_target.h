// An offscreen colour + depth target and its host-visible readback buffer: the part of a draw
// pass that is not about what is drawn. The camera's pass (CameraPass) and the observer's
// (ObserverPass) each own one. Dynamic rendering; no render pass objects, no swapchain.
#pragma once

#include "shared.h"
#include "vk/resources.h"
#include "vk/target_format.h"

#include <cstdint>
#include <span>

namespace lookout::gpu {

// The formats of every target, known before one is made: pipelines are built against them. The
// colour format is kTargetColorFormat (vk/target_format.h); the depth format the device's.
VkFormat targetDepthFormat(const Context& ctx);  // throws if the device has no depth format
// Whether a TargetFill can be copied into a target: its formats take transfer writes.
bool targetFillable(const Context& ctx);

// What the frame's first draw may leave for the target before its rendering scope: every
// pixel's colour (RGBA8 as stored) and, when a later draw tests depth, depth texels of the depth
// format, in buffers the draw's writes to are already made visible to copies. begin() copies
// them into the images in place of the clear.
struct TargetFill {
  // Set by the camera's view: a draw after the first tests depth, or the depth is read back.
  bool depthTestedLater = false;
  bool keepLast = false;  // set by the camera's view: load the last frame's images
  const Buffer* color = nullptr;
  const Buffer* depth = nullptr;  // needed when depthTestedLater
};

class RenderTarget {
 public:
  // Throws if the size is outside the device's image limits or it cannot render to the formats.
  RenderTarget(const Context& ctx, uint32_t width, uint32_t height);

  // Records: the layout transitions, vkCmdBeginRendering with the colour cleared to
  // `background` (linear RGBA, stored sRGB-encoded) and depth to 1 — or, with a fill, the copies
  // of its buffers into the images, loaded instead — and a viewport and scissor covering the
  // image. Draws recorded after this land in the target.
  void begin(VkCommandBuffer cmd, const vec4& background, const TargetFill& fill = {}) const;
  // Records: vkCmdEndRendering, the copy of the colour image into the readback buffer, and the
  // barrier that makes it visible to the host after the fence.
  void end(VkCommandBuffer cmd) const;

  // RGBA8, sRGB-encoded, row 0 at the top, valid after the submission completed.
  std::span<const uint8_t> pixels() const;
  uint32_t width() const { return color_.width; }
  uint32_t height() const { return color_.height; }
  VkFormat colorFormat() const { return color_.format; }
  VkFormat depthFormat() const { return depth_.format; }
  // After end(): in DEPTH_ATTACHMENT_OPTIMAL, last written by the fragment tests.
  const Image& depthImage() const { return depth_; }

 private:
  // The layout transitions before the rendering scope, and a fill's copies.
  void prepare(VkCommandBuffer cmd, const TargetFill& fill, bool keep) const;

  Image color_, depth_;
  Buffer readback_;
  mutable bool drawn_ = false;  // a frame was recorded: there is a last image to keep
};

}  // namespace lookout::gpu
