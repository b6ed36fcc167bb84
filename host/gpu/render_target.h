// An offscreen colour + depth target and its host-visible readback buffer: the part of a draw
// pass that is not about what is drawn. The camera's view (DrawPass) and the observer's view
// (ObserverPass) each own one. Dynamic rendering; no render pass objects, no swapchain.
#pragma once

#include "gpu/resources.h"
#include "shared.h"

#include <cstdint>
#include <span>

namespace lookout::gpu {

// The formats of every target, known before one is made: pipelines are built against them.
inline constexpr VkFormat kTargetColorFormat = VK_FORMAT_R8G8B8A8_SRGB;
VkFormat targetDepthFormat(const Context& ctx);  // throws if the device has no depth format

class RenderTarget {
 public:
  // Throws if the size is outside the device's image limits or it cannot render to the formats.
  RenderTarget(const Context& ctx, uint32_t width, uint32_t height);

  // Records: the layout transitions, vkCmdBeginRendering with the colour cleared to
  // `background` (linear RGBA; the sRGB image stores it encoded) and depth to 1, and a viewport
  // and scissor covering the image. Draws recorded after this land in the target.
  void begin(VkCommandBuffer cmd, const vec4& background) const;
  // Records: vkCmdEndRendering, the copy of the colour image into the readback buffer, and the
  // barrier that makes it visible to the host after the fence.
  void end(VkCommandBuffer cmd) const;

  // RGBA8, sRGB-encoded, row 0 at the top, valid after the submission completed.
  std::span<const uint8_t> pixels() const;
  uint32_t width() const { return color_.width; }
  uint32_t height() const { return color_.height; }
  VkFormat colorFormat() const { return color_.format; }
  VkFormat depthFormat() const { return depth_.format; }

 private:
  Image color_, depth_;
  Buffer readback_;
};

}  // namespace lookout::gpu
