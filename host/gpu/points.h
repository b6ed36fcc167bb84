// The points of a scene on the GPU and what the cull makes of them: the input positions (w = 1),
// their colours, and the cull's outputs (the survivors in view space, each one's input index, a
// DrawCmd and a SegmentStats per segment), split into the chunks one dispatch and one binding
// hold (gpu/chunks.h). Uploaded once; every frame's passes read them (gpu/renderer.h).
#pragma once

#include "gpu/chunks.h"
#include "gpu/cull_pass.h"
#include "gpu/point_raster.h"
#include "shared.h"
#include "vk/resources.h"

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace lookout::gpu {

class Points {
 public:
  explicit Points(const Context& ctx);

  // Tests lower the limits to put chunk seams every few segments; default: the device's.
  void setLimits(const CullLimits& limits);
  // Uploads the points (w = 1). Throws, before any allocation, if they need more than the
  // device's memory, its largest allocation or buffer, or 2^32 points.
  void set(std::span<const glm::vec4> points);
  // The same for `count` points that `fill(first, out)` writes (w = 1) straight into the upload,
  // piece by piece (out[i] is point first + i): a caller's own layout needs no host copy.
  using PointFill = std::function<void(uint64_t first, std::span<glm::vec4> out)>;
  void set(uint64_t count, const PointFill& fill);
  // The points' own colours (RGBA8 sRGB, R in the low byte; one per point, after set()), drawn
  // instead of the depth ramp by both rasterizers; empty: the depth ramp again.
  void setColors(std::span<const uint32_t> colors);
  // The same, `fill(first, out)` writing the colours of points first .. first + out.size().
  using ColorFill = std::function<void(uint64_t first, std::span<uint32_t> out)>;
  void setColors(const ColorFill& fill);

  uint32_t count() const { return count_; }
  uint32_t segmentCount() const;
  bool hasColors() const { return hasColors_; }
  const std::vector<Chunk>& chunks() const { return chunks_; }
  uint32_t maxGroups() const { return limits_.maxGroups; }
  // A new value whenever a buffer, the chunks or the colours change: what was bound to the
  // last one must be bound again. Unique across all Points.
  uint64_t version() const { return version_; }

  // The buffers as the cull reads and writes them, with `params` (the camera's CullParams); as
  // the rasterizers and the index readback read them.
  CullBindings cullBindings(const Buffer& params) const;
  RasterBindings rasterBindings() const;
  const Buffer& positions() const { return points_; }  // also a vertex buffer (the observer's)
  const Buffer& survivors() const { return survivors_; }
  const Buffer& survivorIndex() const { return survivorIndex_; }
  const Buffer& drawCmds() const { return drawCmds_; }
  const Buffer& segmentStats() const { return segmentStats_; }

 private:
  void changed();

  const Context& ctx_;
  Submitter uploads_;  // one-shot staging copies, outside any frame
  CullLimits limits_;
  Buffer points_, survivors_, survivorIndex_, drawCmds_, segmentStats_;
  Buffer colors_;  // RGBA8 per point, when hasColors_
  bool hasColors_ = false;
  std::vector<Chunk> chunks_;
  uint32_t count_ = 0;
  uint64_t version_ = 0;
};

}  // namespace lookout::gpu
