// The observer's draw: every input point (world space) coloured by the main camera's cull
// decision, then the main camera's lines (gpu/observer_view.h) on top, into the observer's own
// RenderTarget. Recorded into the same command buffer as the main camera's frame.
#pragma once

#include "gpu/observer_view.h"
#include "gpu/render_target.h"
#include "gpu/resources.h"
#include "shared.h"

#include <cstdint>
#include <span>

namespace lookout::gpu {

class ObjectRenderer;
struct ObjectFrameParams;

// The objects the observer also draws (a scene with objects): every one of them, coloured by the
// main camera's objects cull on `params`.
struct ObserverObjects {
  ObjectRenderer& renderer;
  const ObjectFrameParams& params;
};

class ObserverPass {
 public:
  ObserverPass(const Context& ctx, uint32_t width, uint32_t height);
  ~ObserverPass();
  ObserverPass(const ObserverPass&) = delete;
  ObserverPass& operator=(const ObserverPass&) = delete;

  // At most this many line vertices (ObserverView::lines) are drawn.
  static constexpr uint32_t kMaxLineVertices = 256;

  // Writes `camera` (the main camera's CullParams) and the lines into host-visible buffers, so
  // the previous submission must have completed; records the draws of `count` points of
  // `points` (a vertex buffer of world-space vec4s), with `objects` every object's mesh
  // (ObjectRenderer::recordObserverDraw, depth-tested against the points), and the lines on top,
  // then the copy to the host.
  void record(VkCommandBuffer cmd, const Buffer& points, uint32_t count, const CullParams& camera,
              const ObserverView& observer, const ObserverObjects* objects = nullptr);

  std::span<const uint8_t> pixels() const { return target_.pixels(); }  // as RenderTarget's
  uint32_t width() const { return target_.width(); }
  uint32_t height() const { return target_.height(); }

 private:
  const Context& ctx_;
  RenderTarget target_;
  Buffer params_;  // the main camera's CullParams (uniform)
  Buffer lines_;   // line vertices
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pointsPipeline_ = VK_NULL_HANDLE, linesPipeline_ = VK_NULL_HANDLE;
  float maxPointSize_ = 1.0f;
  void release();
};

}  // namespace lookout::gpu
