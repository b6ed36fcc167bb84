// What a frame reads back of the camera's pixels besides their colour, for --depth-out, --shade
// edl and --index-out: the final depth attachment (after the points and the meshes) copied to a
// host-visible buffer, and, when asked, every pixel's winning point by its input index
// (shaders/raster_index.comp: the survivors splatted again and matched against that depth, so
// it works the same after either rasterizer, and a mesh in front leaves no index). A pass after
// the camera's pass (gpu/camera_pass.h) in the frame.
#pragma once

#include "gpu/camera_pass.h"
#include "gpu/pass.h"
#include "gpu/point_raster.h"
#include "vk/descriptors.h"
#include "vk/owned.h"
#include "vk/resources.h"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace lookout::gpu {

struct ReadbackRequest {
  bool depth = false;  // the depth texels (also implied by index)
  bool index = false;  // the input index per pixel; the cull must write the survivors' indices
  bool any() const { return depth || index; }
};

class PixelReadback : public Pass {
 public:
  explicit PixelReadback(const Context& ctx);
  // The cull's buffers, again when the points (so the chunks) change.
  void bindCull(const RasterBindings& bindings);
  // This frame's camera pass (its target is read after it recorded) and how its points were drawn.
  void set(const CameraPass& camera, const PointDraw& draw, ReadbackRequest request);
  void record(VkCommandBuffer cmd) override;
  const char* label() const override { return "pixel readback"; }
  void collect() override;

  // After the fence, row 0 at the top: the depth attachment's texels as copied (depthFormat():
  // D32_SFLOAT bits, or X8_D24 with the depth in the low 24 bits), and the input index of the
  // point that won each pixel (kRasterEmpty where none did, or a mesh is in front).
  std::span<const uint32_t> depthTexels() const;
  std::span<const uint32_t> indices() const;
  VkFormat depthFormat() const { return depthFormat_; }

 private:
  void makeIndexPass();
  RasterParams params(const Chunk& chunk, uint32_t pass) const;
  void recordIndexPass(VkCommandBuffer cmd, uint32_t pass);

  const Context& ctx_;
  VkFormat depthFormat_;
  const CameraPass* camera_ = nullptr;
  PointDraw draw_;
  ReadbackRequest request_;
  uint32_t width_ = 0, height_ = 0;
  Buffer depths_, indices_;  // host-visible: the copy's and the index pass's (uvec2 per pixel)
  std::vector<uint32_t> indexCopy_;  // the indices alone, after the fence
  bool segmentPerInvocation_ = false;
  std::unique_ptr<PipelineBindings> bindings_;  // made on the first --index-out frame
  vk::Pipeline pipeline_;
  RasterBindings cull_;
};

}  // namespace lookout::gpu
