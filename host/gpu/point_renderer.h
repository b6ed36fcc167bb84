// One frame of the GPU path, end to end: reset the counters, cull (compute), draw the survivors
// indirectly (graphics), copy the image and the counters back. Device objects are made once and
// reused across frames; points are uploaded once per setPoints.
#pragma once

#include "gpu/cull_pass.h"
#include "gpu/draw_pass.h"
#include "math/camera.h"
#include "shared.h"

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace lookout::gpu {

// What the camera decides for a frame, as the GPU reads it (float): Tr, eye, Out, t.
CullParams makeCullParams(const Camera& camera, float tolerance, uint32_t count);

struct ViewSettings {
  uint32_t width = 1280, height = 720;
  double fovYRadians = 1.0471975511965976;  // 60 degrees
  float nearPlane = 0.05f, farPlane = 500.0f;
  float pointSize = 2.0f;
  float depthNear = 0.0f, depthFar = 50.0f;  // view z mapped to the colour ramp's ends
};
// Perspective, left-handed, depth 0..1, with y flipped so +Up appears up in the image (Vulkan's
// framebuffer y points down).
glm::mat4 projection(const ViewSettings& view);
DrawParams makeDrawParams(const ViewSettings& view);

struct GpuTimes {
  bool valid = false;  // false when the queue has no timestamps
  double cullMs = 0, drawMs = 0, copyMs = 0;
};

struct FrameResult {
  DrawCmd drawCmd{};
  CullStats stats{};  // pointsIn, kept (== drawCmd.vertexCount), culled, nonFinite
  GpuTimes gpu;
  double submitToFenceMs = 0;  // host wall time of the submission
};

class PointRenderer {
 public:
  explicit PointRenderer(const Context& ctx);
  ~PointRenderer();
  PointRenderer(const PointRenderer&) = delete;
  PointRenderer& operator=(const PointRenderer&) = delete;

  // Uploads the points (w must be 1). Throws if they exceed one storage binding
  // (maxStorageBufferRange) or device memory; splitting into chunks is the cull issue's work.
  void setPoints(std::span<const glm::vec4> points);
  uint32_t pointCount() const { return count_; }

  // Cull only; the survivors (view space) and their input indices come back too, as many as
  // drawCmd.vertexCount, in the order the GPU appended them.
  FrameResult cull(const CullParams& params, std::vector<glm::vec4>* survivors,
                   std::vector<uint32_t>* survivorIndex);
  // Cull, then draw the survivors into a width x height image (pixels()).
  FrameResult render(const CullParams& params, const ViewSettings& view);
  std::span<const uint8_t> pixels() const;  // RGBA8 sRGB, row 0 at the top

 private:
  FrameResult run(const CullParams& params, const ViewSettings* view,
                  std::vector<glm::vec4>* survivors, std::vector<uint32_t>* survivorIndex);
  void recordCull(VkCommandBuffer cmd, const CullParams& params);

  const Context& ctx_;
  Submitter submitter_;
  CullPass cull_;
  std::unique_ptr<DrawPass> draw_;
  Buffer points_, survivors_, survivorIndex_, drawCmd_, stats_;
  Buffer results_;            // host copy of drawCmd_ and stats_
  Buffer survivorsReadback_;  // host copies of survivors_ and survivorIndex_, made on first cull()
  Buffer indexReadback_;
  uint32_t count_ = 0;
  VkQueryPool timestamps_ = VK_NULL_HANDLE;
};

}  // namespace lookout::gpu
