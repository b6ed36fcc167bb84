// The `compute` rasterizer: the cull's segment DrawCmds are its work list. A compute pass keeps,
// for every pixel, the nearest covering point as one word (depth << 32 | payload, shared.h
// "Compute raster"), with one 64-bit atomicMin per covered pixel, or, on a device without 64-bit
// buffer atomics (or when asked, so tests run it), in two 32-bit passes that leave the same
// words. A compute resolve turns the words into every pixel's colour and (when a later draw tests
// depth) depth, which the camera's target copies in place of its clear; so the meshes drawn after
// are depth-tested against the points as with the `pipeline` rasterizer, and no fragment work
// is spent on the points at all.
#pragma once

#include "gpu/chunks.h"
#include "gpu/point_raster.h"
#include "vk/descriptors.h"
#include "vk/owned.h"

#include <span>
#include <vector>

namespace lookout::gpu {

class ComputeRaster : public PointRaster {
 public:
  // `packed`: the 64-bit kernel (throws if the device lacks it); else the 32-bit fallback.
  ComputeRaster(const Context& ctx, bool packed, RasterSplit split = RasterSplit::Device);
  const char* name() const override { return packed_ ? "compute" : "compute32"; }
  // Binds to the cull's buffers when they or the chunks change (a new set of points).
  void bindCull(const RasterBindings& bindings) override;
  // Also copy the words back for the host (words(), after the fence): `lookout verify --raster`.
  void keepWords(bool keep) { keepWords_ = keep; }

  // The frame's draw; makes the words' buffer for its size (the previous frame has finished).
  void set(const PointDraw& draw) override;
  // Clear the words, the splat (per chunk), with keepWords the copy back, and the resolve into
  // the fill's buffers. It must be the frame's first draw (`fill` is non-null).
  void recordBeforeTarget(VkCommandBuffer cmd, TargetFill* fill) override;
  // Nothing: the fill drew the points.
  void recordInTarget(VkCommandBuffer cmd, const RenderTarget& target) override;
  // One uvec2 per pixel (x: payload, y: depth bits), row 0 at the top, after a keepWords frame.
  std::span<const glm::uvec2> words() const;

  // The largest image whose words fit one storage binding on this device.
  static bool fits(const Context& ctx, uint32_t width, uint32_t height);
  // 2^subPixelPrecisionBits: the grid the device's rasterizer snaps framebuffer positions to.
  static float subpixels(const Context& ctx);

 private:
  RasterParams params(uint32_t pass, const Chunk* chunk) const;
  void bindSplat(VkCommandBuffer cmd, const Chunk& chunk);
  void prepareImage();

  const Context& ctx_;
  bool packed_;
  bool keepWords_ = false;
  bool segmentPerInvocation_ = false;  // the splat's work split (raster_common.glsl)
  bool cpuDevice_ = false;             // the resolve's grid (kResolveGroupsOnCpu)
  float maxPointSize_ = 1.0f;
  PipelineBindings splatBindings_, resolveBindings_;
  vk::Pipeline splat_, resolve_;
  RasterBindings cull_;
  uint32_t maxGroups_ = 1;
  uint32_t width_ = 0, height_ = 0;
  Buffer pixels_, pixelsReadback_;
  Buffer colors_, depths_;  // the resolve's texels, copied into the target
};

}  // namespace lookout::gpu
