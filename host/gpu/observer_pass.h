// The observer's draw: every input point (world space) coloured by the main camera's cull
// decision, then the main camera's lines (gpu/observer_view.h) on top, into the observer's own
// RenderTarget. Recorded into the same command buffer as the main camera's frame.
#pragma once

#include "gpu/cull_params.h"
#include "gpu/observer_view.h"
#include "gpu/pass.h"
#include "gpu/render_target.h"
#include "shared.h"
#include "vk/descriptors.h"
#include "vk/owned.h"
#include "vk/resources.h"

#include <cstdint>
#include <optional>
#include <span>

namespace lookout::gpu {

class ObjectObserverDraw;
class Objects;

// The objects the observer also draws (a scene with objects): every one of them, drawn by `draw`
// and coloured by the main camera's objects cull on `params`.
struct ObserverObjects {
  ObjectObserverDraw* draw;
  const Objects* objects;
  ObjectCameraParams params;
};

class ObserverPass : public Pass {
 public:
  ObserverPass(const Context& ctx, uint32_t width, uint32_t height);

  // At most this many line vertices (ObserverView::lines) are drawn: the camera's diagram
  // needs under 100, an article figure with its labels (scene/figures.h) a few thousand.
  static constexpr uint32_t kMaxLineVertices = 8192;

  // This frame: `count` points of `points` (a vertex buffer of world-space vec4s) coloured by
  // `camera` (the main camera's CullParams), with `objects` every object's mesh
  // (ObjectObserverDraw, depth-tested against the points), and the lines on top.
  // `points` and `observer` must outlive the frame.
  void set(const Buffer& points, uint32_t count, const CullParams& camera,
           const ObserverView& observer, const ObserverObjects* objects = nullptr);
  // Writes the camera and the lines into host-visible buffers, so the previous submission must
  // have completed; records the draws and the copy to the host. It reads the input points
  // (written before this frame) and its own buffers only.
  void record(VkCommandBuffer cmd) override;
  const char* label() const override { return "observer pass"; }

  std::span<const uint8_t> pixels() const { return target_.pixels(); }  // as RenderTarget's
  uint32_t width() const { return target_.width(); }
  uint32_t height() const { return target_.height(); }

 private:
  RenderTarget target_;
  Buffer params_;              // the main camera's CullParams (uniform)
  Buffer lines_;               // line vertices
  PipelineBindings bindings_;  // the uniform; one layout for both pipelines
  vk::Pipeline pointsPipeline_, linesPipeline_;
  float maxPointSize_ = 1.0f;

  const Buffer* points_ = nullptr;
  uint32_t count_ = 0;
  CullParams camera_{};
  const ObserverView* observer_ = nullptr;
  std::optional<ObserverObjects> objects_;
};

}  // namespace lookout::gpu
