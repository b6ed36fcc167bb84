// One frame of the GPU path, end to end: write the camera's CullParams, cull (compute, one
// dispatch per chunk), draw the survivors (one DrawCmd per segment), copy the image and the
// per-segment counts back. Device objects are made once and reused across frames; points are
// uploaded once per setPoints.
#pragma once

#include "cull/cull_stats.h"
#include "gpu/chunks.h"
#include "gpu/cull_params.h"
#include "gpu/cull_pass.h"
#include "gpu/draw_pass.h"
#include "gpu/frame_timer.h"
#include "math/camera.h"
#include "shared.h"

#include <memory>
#include <span>
#include <vector>

namespace lookout::gpu {

class ObserverPass;
struct ObserverView;
class ObjectRenderer;
struct ObjectFrameParams;
struct ObjectFrame;
enum class DrawPath;
struct ObjectLayer;  // point_renderer.cpp: the objects of a mixed frame

struct ViewSettings {
  uint32_t width = 1280, height = 720;
  double fovYRadians = kPi / 3;  // 60 degrees
  float nearPlane = 0.05f, farPlane = 500.0f;
  float pointSize = 2.0f;
  float depthNear = 0.0f, depthFar = 50.0f;  // view z mapped to the colour ramp's ends
  // The clear colour, linear RGBA (the sRGB image stores it encoded); default near-black.
  glm::vec4 background{0.004f, 0.004f, 0.012f, 1.0f};
};
// Perspective, left-handed, depth 0..1, with y flipped so +Up appears up in the image (Vulkan's
// framebuffer y points down).
glm::mat4 projection(const ViewSettings& view);
DrawParams makeDrawParams(const ViewSettings& view);

struct FrameResult {
  CullStats stats;
  uint32_t segments = 0;            // DrawCmds written (one per kPointsPerSegment points)
  uint32_t chunks = 0;              // dispatches
  uint64_t computeInvocations = 0;  // pipeline statistics query; 0 when unsupported
  GpuTimes gpu;
  double submitToFenceMs = 0;  // host wall time of the submission
};

// The cull's output brought back to the host and gathered from the segments, in input order.
struct CullOutput {
  std::vector<glm::vec4> survivors;  // view space
  std::vector<uint32_t> indices;     // input index of each survivor
  std::vector<DrawCmd> drawCmds;     // as the GPU wrote them, one per segment
};

class PointRenderer {
 public:
  explicit PointRenderer(const Context& ctx);
  ~PointRenderer();
  PointRenderer(const PointRenderer&) = delete;
  PointRenderer& operator=(const PointRenderer&) = delete;

  // Tests lower the limits to put chunk seams every few segments; default: the device's.
  void setLimits(const CullLimits& limits);
  // Uploads the points (w = 1). Throws, before any allocation, if they need more than the
  // device's memory, its largest allocation or buffer, or 2^32 points.
  void setPoints(std::span<const glm::vec4> points);
  uint32_t pointCount() const { return count_; }
  const std::vector<Chunk>& chunks() const { return chunks_; }

  // Cull only. With `output`, the survivors and their indices come back, gathered in input
  // order. `kernel` other than Stable is for the bench (their output is not gathered).
  FrameResult cull(const CullParams& params, CullOutput* output = nullptr,
                   CullKernel kernel = CullKernel::Stable);
  // Cull, then draw the survivors into a width x height image (pixels()).
  FrameResult render(const CullParams& params, const ViewSettings& view);
  // The same, and in the same submission the observer's view of every input point coloured by
  // this frame's decision, with the main camera's lines (observerPixels(), observer.view's size).
  FrameResult render(const CullParams& params, const ViewSettings& view,
                     const ObserverView& observer);
  // Points and objects in one image with one depth buffer (a mixed scene), in one submission:
  // the point cull, the objects' cull (objects.recordCull), then in one RenderTarget the points
  // and the kept objects, each depth-tested against the other. `objectFrame` receives the
  // objects' counts and drawCalls. Throws std::runtime_error when `path` is not supported.
  FrameResult render(const CullParams& params, const ViewSettings& view, ObjectRenderer& objects,
                     const ObjectFrameParams& objectParams, DrawPath path,
                     ObjectFrame& objectFrame);
  // The mixed frame above and, in the same submission, the observer's view: every input point
  // and every object (kept or culled, coloured by this frame's decisions) and the lines.
  FrameResult render(const CullParams& params, const ViewSettings& view,
                     const ObserverView& observer, ObjectRenderer& objects,
                     const ObjectFrameParams& objectParams, DrawPath path,
                     ObjectFrame& objectFrame);
  std::span<const uint8_t> pixels() const;          // RGBA8 sRGB, row 0 at the top
  std::span<const uint8_t> observerPixels() const;  // as pixels(); empty before an observer frame

 private:
  FrameResult run(const CullParams& params, const ViewSettings* view, CullOutput* output,
                  CullKernel kernel, const ObserverView* observer = nullptr,
                  const ObjectLayer* objects = nullptr);
  uint32_t segmentCount() const;

  const Context& ctx_;
  CullLimits limits_;
  Submitter submitter_;
  CullPass cull_;
  std::unique_ptr<DrawPass> draw_;
  std::unique_ptr<ObserverPass> observer_;
  Buffer params_;  // CullParams, host-written each frame
  Buffer points_, survivors_, survivorIndex_, drawCmds_, segmentStats_;
  Buffer countsReadback_;  // drawCmds_ then segmentStats_
  Buffer survivorsReadback_, indexReadback_;
  std::vector<Chunk> chunks_;
  uint32_t count_ = 0;
  VkQueryPool timestamps_ = VK_NULL_HANDLE;
  VkQueryPool statistics_ = VK_NULL_HANDLE;
};

}  // namespace lookout::gpu
