// The frame driver: one frame is one description (FrameDesc: the scene's parts, the camera, the
// rasterizer, the outputs asked for) run as a short list of passes (gpu/frame.h) in one
// submission. The passes, in order, each skipped when the frame does not have its part:
//   the node cull: an octree's node spheres        NodeCullPass    nodes
//     through the sphere and LOD tests
//   the point cull (one dispatch per chunk)        CullPass        points
//   the objects cull                               ObjectCullPass  objects
//   the camera's pass: the points through a        CameraPass      a view
//     PointRaster, then the kept objects' meshes
//   the observer's pass                            ObserverPass    an observer
//   the copies back: the cull's counts (and        PointReadback   points
//     survivors), the camera's depth and indices,  PixelReadback   depth or index asked
//     the objects' counts (and commands),          ObjectReadback  objects
//     the nodes' tests                             NodeReadback    nodes
// with the FrameClock's timestamps between the stages. A new pass is a class and a line in
// run(). The scene's parts are uploaded once, apart (gpu/points.h, gpu/objects.h, gpu/nodes.h);
// the passes, pipelines and images here are made on the first frame that needs them and reused.
#pragma once

#include "cull/cull_stats.h"
#include "gpu/camera_pass.h"
#include "gpu/cull_params.h"
#include "gpu/cull_pass.h"
#include "gpu/frame.h"
#include "gpu/node_cull_pass.h"
#include "gpu/node_readback.h"
#include "gpu/nodes.h"
#include "gpu/object_cull_pass.h"
#include "gpu/object_draw.h"
#include "gpu/object_observer_draw.h"
#include "gpu/object_readback.h"
#include "gpu/objects.h"
#include "gpu/observer_pass.h"
#include "gpu/pixel_readback.h"
#include "gpu/point_readback.h"
#include "gpu/points.h"
#include "gpu/rasters.h"
#include "gpu/view_settings.h"
#include "shared.h"

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace lookout::gpu {

// One frame, described whole: nothing of it carries over to the next but what Renderer caches.
struct FrameDesc {
  // The scene's parts; any may be null (a frame of objects only has no points, a frame of an
  // index's nodes only has neither).
  const Points* points = nullptr;
  const Objects* objects = nullptr;
  const Nodes* nodes = nullptr;
  // The camera: the points' cull and the objects' (made from one CullSettings), the objects'
  // draw path (Objects::supports), and the image; no view: a cull only, nothing drawn.
  CullParams cull{};
  ObjectCameraParams objectCull{};
  NodeCullParams nodeCull{};  // the nodes' sphere and LOD tests (count: from the nodes)
  DrawPath path = DrawPath::PerObjectFallback;
  std::optional<ViewSettings> view;
  // How: the point rasterizer and its work split (tests force one); the point cull's kernel (a
  // frame with a view runs the device's).
  RasterKind raster = RasterKind::Pipeline;
  RasterSplit split = RasterSplit::Device;
  CullKernel kernel = CullKernel::Stable;
  // The outputs besides the colour image (Renderer::pixels()), each filled after the fence:
  ReadbackRequest readback;                         // the camera's depth, the pixels' point index
  const ObserverView* observer = nullptr;           // the observer's image too (observerPixels())
  CullOutput* survivors = nullptr;                  // the cull's survivors and their indices
  std::vector<DrawIndexedCmd>* commands = nullptr;  // the objects cull's commands
  std::vector<NodeTest>* nodeTests = nullptr;       // the node cull's, one per node (with nodes)
  bool rasterWords = false;  // the compute rasterizer's words (rasterWords())
  // Draw over the last frame's image instead of clearing it (a file streamed chunk by chunk):
  // the same size and the same rasterizer as the last frame. The 32-bit compute fallback
  // cannot (its second pass would keep stale payloads): it throws.
  bool overLast = false;
};

// What one frame did.
struct FrameResult {
  CullStats stats;                  // the points' (all zero without points)
  uint32_t segments = 0;            // DrawCmds written (one per kPointsPerSegment points)
  uint32_t chunks = 0;              // dispatches
  uint64_t computeInvocations = 0;  // pipeline statistics query; 0 when unsupported
  GpuTimes gpu;
  double submitToFenceMs = 0;           // host wall time of the submission
  const char* raster = "";              // the rasterizer that drew the points ("" for none)
  std::optional<ObjectResult> objects;  // when the frame had objects
};

class Renderer {
 public:
  explicit Renderer(const Context& ctx);

  // Records, submits and waits for the frame; its outputs are valid until the next run().
  // Throws std::runtime_error when the objects' path or an explicit compute rasterizer is not
  // supported, std::invalid_argument for a description that asks what its parts cannot give.
  FrameResult run(const FrameDesc& frame);

  std::span<const uint8_t> pixels() const;          // RGBA8 sRGB, row 0 at the top
  std::span<const uint8_t> observerPixels() const;  // as pixels(); empty before an observer frame
  // The last frame's depth texels (depthFormat()) and the input index of each pixel's point,
  // when it asked for them (gpu/pixel_readback.h); else empty.
  std::span<const uint32_t> depthTexels() const;
  std::span<const uint32_t> pixelIndices() const;
  VkFormat depthFormat() const { return targetDepthFormat(ctx_); }
  // The compute rasterizer's words of the last frame (ComputeRaster::words) when it drew and
  // rasterWords was asked; else empty.
  std::span<const glm::uvec2> rasterWords() const;
  const char* rasterName() const { return raster_ ? raster_->name() : ""; }  // of the last frame

 private:
  void bind(const Points& points);
  Pass* nodeCull(const FrameDesc& f);
  Pass* pointCull(const FrameDesc& f);
  Pass* objectCull(const FrameDesc& f);
  Pass* camera(const FrameDesc& f);
  Pass* observer(const FrameDesc& f);
  Pass* pointReadback(const FrameDesc& f);
  Pass* pixelReadback(const FrameDesc& f);
  Pass* objectReadback(const FrameDesc& f);
  Pass* nodeReadback(const FrameDesc& f);

  const Context& ctx_;
  Submitter submitter_;
  FrameClock clock_;
  Buffer params_;  // the points' CullParams, host-written each frame
  CullKernelCode stable_;
  uint64_t boundVersion_ = 0;  // of the Points the passes below are bound to
  CullPass cull_;
  PointReadback pointReadback_;
  Rasters rasters_;
  PointRaster* raster_ = nullptr;  // the last frame's
  PointDraw draw_;
  std::unique_ptr<CameraPass> camera_;
  std::unique_ptr<PixelReadback> pixelReadback_;
  ReadbackRequest readback_;  // the last frame's
  bool rasterWords_ = false;
  std::unique_ptr<ObserverPass> observer_;
  std::unique_ptr<ObjectCullPass> objectCull_;
  std::unique_ptr<ObjectDraw> objectDraw_;
  std::unique_ptr<ObjectReadback> objectReadback_;
  std::unique_ptr<ObjectObserverDraw> objectObserver_;
  std::unique_ptr<NodeCullPass> nodeCull_;
  std::unique_ptr<NodeReadback> nodeReadback_;
};

}  // namespace lookout::gpu
