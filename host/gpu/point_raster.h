// The seam where a frame turns the cull's survivors into pixels. A rasterizer reads the cull's
// output as it is (the survivors, view-space vec4s, and one DrawCmd per segment) and lands each
// point on the pixels the conventions give (docs/conventions.md), with the depth the meshes are
// tested against. `pipeline` (gpu/pipeline_raster.h) draws the DrawCmds with
// vkCmdDrawIndirect; a second implementation fills the same two calls.
#pragma once

#include "gpu/camera_pass.h"
#include "gpu/chunks.h"
#include "shared.h"
#include "vk/resources.h"

#include <cstdint>
#include <vector>

namespace lookout::gpu {

// The cull's buffers a rasterizer reads, bound again when the points (so the chunks) change.
struct RasterBindings {
  const Buffer* survivors = nullptr;      // vec4 per point, a segment's survivors at its front
  const Buffer* drawCmds = nullptr;       // DrawCmd per segment
  const Buffer* survivorIndex = nullptr;  // input index per survivor (written with colours)
  const Buffer* colors = nullptr;         // RGBA8 per input point; null: the depth ramp
  std::vector<Chunk> chunks;
  uint32_t maxGroups = 1;
};

// What the cull wrote for this frame and how to draw it.
struct PointDraw {
  const Buffer* survivors = nullptr;  // vec4 per point, a segment's survivors at its front
  const Buffer* drawCmds = nullptr;   // DrawCmd per segment
  uint32_t segments = 0;
  DrawParams params{};
  uint32_t width = 0, height = 0;  // the target's
  vec4 background{0, 0, 0, 1};     // linear RGBA, what the target is cleared to
  // Draw over the last frame's points instead of clearing them (a file streamed chunk by chunk
  // into one image): the same size, the same rasterizer.
  bool overLast = false;
};

// A rasterizer is a TargetDraw (gpu/camera_pass.h) of this frame's PointDraw: work outside the
// rendering scope in recordBeforeTarget (none for `pipeline`; the cull's writes are already
// visible to indirect, vertex and copy reads; `compute` draws everything there and fills the
// target), the points' colour and depth in recordInTarget.
enum class RasterKind {
  Auto,       // compute where the device and the frame allow it, else pipeline
  Pipeline,   // fixed-function points from vkCmdDrawIndirect (gpu/pipeline_raster.h)
  Compute,    // the compute rasterizer, 64-bit atomics (gpu/compute_raster.h)
  Compute32,  // the compute rasterizer's 32-bit two-pass fallback
};
const char* rasterKindName(RasterKind kind);  // "auto", "pipeline", "compute", "compute32"

// The compute rasterizer's work split: the device's (a segment per invocation on a CPU device,
// a slot per invocation elsewhere), or one of the two forced, so tests run both on any device.
enum class RasterSplit { Device, SegmentPerInvocation, SlotPerInvocation };

class PointRaster : public TargetDraw {
 public:
  virtual const char* name() const = 0;
  virtual void bindCull(const RasterBindings& bindings) = 0;
  // Before the frame is recorded (a rasterizer may make buffers for the size here).
  virtual void set(const PointDraw& draw) { draw_ = draw; }

 protected:
  PointDraw draw_;
};

}  // namespace lookout::gpu
