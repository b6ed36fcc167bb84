// The points of a scene on the GPU, and the frame that shows them: the points are uploaded once
// (setPoints); each frame writes the camera's CullParams and runs a short list of passes
// (gpu/frame.h) in one submission: the cull (one dispatch per chunk), the objects' cull when the
// scene has objects, the camera's view (the points through a PointRaster, then the kept
// objects' meshes, one depth buffer), the observer's view when asked, and the copies back.
#pragma once

#include "cull/cull_stats.h"
#include "gpu/camera_view.h"
#include "gpu/chunks.h"
#include "gpu/cull_params.h"
#include "gpu/cull_pass.h"
#include "gpu/frame.h"
#include "gpu/observer_pass.h"
#include "gpu/point_raster.h"
#include "gpu/view_readback.h"
#include "gpu/view_settings.h"
#include "shared.h"

#include <memory>
#include <span>
#include <vector>

namespace lookout::gpu {

class ObjectRenderer;
struct ObjectFrame;
enum class DrawPath;

struct FrameResult {
  CullStats stats;
  uint32_t segments = 0;            // DrawCmds written (one per kPointsPerSegment points)
  uint32_t chunks = 0;              // dispatches
  uint64_t computeInvocations = 0;  // pipeline statistics query; 0 when unsupported
  GpuTimes gpu;
  double submitToFenceMs = 0;  // host wall time of the submission
  const char* raster = "";     // the rasterizer that drew the points ("" for a cull only)
};

// The cull's output brought back to the host and gathered from the segments, in input order.
struct CullOutput {
  std::vector<glm::vec4> survivors;        // view space
  std::vector<uint32_t> indices;           // input index of each survivor
  std::vector<DrawCmd> drawCmds;           // as the GPU wrote them, one per segment
  std::vector<SegmentStats> segmentStats;  // likewise: each segment's removals by reason
};

// The objects of a mixed frame: culled on `params` in the same submission and drawn into the
// same image, depth-tested against the points. `result` receives their counts and draw calls.
struct ObjectLayer {
  ObjectRenderer& renderer;
  ObjectFrameParams params;
  DrawPath path;
  ObjectFrame& result;
};

// What a frame has besides the camera's view of the points.
struct FrameLayers {
  const ObserverView* observer = nullptr;  // also the observer's view (observerPixels())
  const ObjectLayer* objects = nullptr;    // objects in the same image
};

class PointRenderer {
 public:
  explicit PointRenderer(const Context& ctx);

  // Tests lower the limits to put chunk seams every few segments; default: the device's.
  void setLimits(const CullLimits& limits);
  // Uploads the points (w = 1). Throws, before any allocation, if they need more than the
  // device's memory, its largest allocation or buffer, or 2^32 points.
  void setPoints(std::span<const glm::vec4> points);
  uint32_t pointCount() const { return count_; }
  // The points' own colours (RGBA8 sRGB, R in the low byte; one per point, after setPoints),
  // drawn instead of the depth ramp by both rasterizers; empty: the depth ramp again.
  void setColors(std::span<const uint32_t> colors);
  const std::vector<Chunk>& chunks() const { return chunks_; }
  // The cull's buffers and limits, for other kernels of the cull interface (the bench's).
  CullBindings cullBindings() const;
  uint32_t maxGroups() const { return limits_.maxGroups; }

  // Cull only, in one of the stable kernel's work splits. With `output`, the survivors and
  // their indices come back, gathered in input order.
  FrameResult cull(const CullParams& params, CullOutput* output = nullptr,
                   CullKernel kernel = CullKernel::Stable);
  // Cull, then draw into a view.width x view.height image (pixels()), with the layers asked for
  // in the same submission. Throws std::runtime_error when the objects' path is not supported.
  FrameResult render(const CullParams& params, const ViewSettings& view,
                     const FrameLayers& layers = {});
  std::span<const uint8_t> pixels() const;          // RGBA8 sRGB, row 0 at the top
  std::span<const uint8_t> observerPixels() const;  // as pixels(); empty before an observer frame
  // The rasterizer of the next frames (default Pipeline). Auto: the compute rasterizer, 64-bit
  // where the device has the atomics, else 32-bit, unless there are no points or the image or
  // the points exceed what its bindings hold. Throws when an explicit compute kind cannot run.
  // `split` forces the compute rasterizer's work split (tests run both).
  void setRaster(RasterKind kind, RasterSplit split = RasterSplit::Device);
  const char* rasterName() const { return raster_->name(); }  // of the last frame
  // The next frames draw over the last one's image instead of clearing it (a file streamed
  // chunk by chunk, each chunk a setPoints and a render): same size, same rasterizer. The
  // 32-bit compute fallback cannot (its second pass would keep stale payloads): it throws.
  void drawOverLast(bool over) { overLast_ = over; }
  // The compute rasterizer's words of the last frame (ComputeRaster::words) when keepWords is
  // set; empty with the pipeline rasterizer.
  void keepRasterWords(bool keep);
  std::span<const glm::uvec2> rasterWords() const;
  // What the next frames read back of the camera's view besides its colour (gpu/view_readback.h):
  // the final depth texels (depthFormat()) and the input index of each pixel's point, valid
  // after render() until the next one; empty when not asked.
  void setReadback(ReadbackRequest request) { request_ = request; }
  std::span<const uint32_t> depthTexels() const;
  std::span<const uint32_t> pixelIndices() const;
  VkFormat depthFormat() const { return targetDepthFormat(ctx_); }

 private:
  // The copies of the counts (and, for cull(..., output), the survivors) to the host; after the
  // fence, the stats added up and the output gathered.
  struct Readback : Pass {
    PointRenderer* r = nullptr;
    CullOutput* output = nullptr;
    ViewReadback* view = nullptr;  // the camera's depth and indices, when asked
    CullStats stats;
    void record(VkCommandBuffer cmd) override;
    void collect() override;
  };
  uint32_t segmentCount() const;
  RasterBindings rasterBindings() const;
  void writeParams(const CullParams& params);
  FrameResult result(double submitToFenceMs) const;

  const Context& ctx_;
  CullLimits limits_;
  Submitter submitter_;
  FrameClock clock_;
  CullKernelCode stable_;
  CullPass cull_;
  PointRaster* chooseRaster(const ViewSettings& view);
  RasterKind rasterKind_ = RasterKind::Pipeline;
  RasterSplit rasterSplit_ = RasterSplit::Device;
  bool keepWords_ = false;
  bool overLast_ = false;
  std::unique_ptr<PointRaster> pipeline_, compute_;  // made on first use
  PointRaster* raster_ = nullptr;
  std::unique_ptr<CameraView> view_;
  std::unique_ptr<ObserverPass> observer_;
  ReadbackRequest request_;
  std::unique_ptr<ViewReadback> viewReadback_;  // made on the first frame that asks
  Readback readback_;
  Buffer params_;  // CullParams, host-written each frame
  Buffer points_, survivors_, survivorIndex_, drawCmds_, segmentStats_;
  Buffer colors_;  // RGBA8 per point, when pointColors_
  bool pointColors_ = false;
  Buffer countsReadback_;  // drawCmds_ then segmentStats_
  Buffer survivorsReadback_, indexReadback_;
  std::vector<Chunk> chunks_;
  uint32_t count_ = 0;
};

}  // namespace lookout::gpu
