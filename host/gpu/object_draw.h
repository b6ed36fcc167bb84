// The kept objects' meshes (mesh.vert/.frag) drawn into the camera's target, after the objects
// cull of the same frame, from the commands of the frame's draw path (gpu/objects.h), depth-tested
// against the points drawn before them.
#pragma once

#include "gpu/camera_pass.h"
#include "gpu/cull_params.h"
#include "gpu/objects.h"
#include "gpu/view_settings.h"
#include "vk/descriptors.h"
#include "vk/owned.h"

#include <cstdint>

namespace lookout::gpu {

class ObjectDraw : public TargetDraw {
 public:
  explicit ObjectDraw(const Context& ctx);
  // This frame's objects (they must outlive it), camera, path and view.
  void set(const Objects& objects, const ObjectCameraParams& params, DrawPath path,
           const ViewSettings& view);
  // Throws if the target's formats are not the pipeline's.
  void recordInTarget(VkCommandBuffer cmd, const RenderTarget& target) override;
  uint32_t calls() const { return calls_; }  // vkCmdDrawIndexedIndirect* calls of this frame

 private:
  VkFormat depthFormat_;
  // The spheres and mesh ids, read-only (so vertexPipelineStoresAndAtomics is not needed).
  PipelineBindings bindings_;
  vk::Pipeline pipeline_;
  const Objects* objects_ = nullptr;
  ObjectCameraParams params_;
  DrawPath path_ = DrawPath::PerObjectFallback;
  ViewSettings view_;
  uint32_t calls_ = 0;
};

}  // namespace lookout::gpu
