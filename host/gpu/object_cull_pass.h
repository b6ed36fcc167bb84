// The objects cull as a pass of the frame (shaders/cull_objects.comp): every object's bounding
// sphere against the camera with the article's tolerance (keep iff (c - eye).Out > t - r), in
// three dispatches (count, scan, write) that leave the commands of the frame's draw path, the
// draw counts and the stats in the objects' buffers (gpu/objects.h). Its own barriers: the
// previous frame's reads of those buffers -> its writes, and its writes -> the indirect draw's
// and the copies' reads.
#pragma once

#include "gpu/cull_params.h"
#include "gpu/objects.h"
#include "gpu/pass.h"
#include "vk/descriptors.h"
#include "vk/owned.h"

namespace lookout::gpu {

class ObjectCullPass : public Pass {
 public:
  explicit ObjectCullPass(const Context& ctx);
  // This frame's objects (they must outlive it), camera and path. Throws when the path is not
  // supported (Objects::checkPath).
  void set(const Objects& objects, const ObjectCameraParams& params, DrawPath path);
  void record(VkCommandBuffer cmd) override;
  const char* label() const override { return "object cull"; }

 private:
  PipelineBindings bindings_;  // every buffer of the objects' but the vertices and indices
  vk::Pipeline pipeline_;
  const Objects* objects_ = nullptr;
  ObjectCameraParams params_;
  DrawPath path_ = DrawPath::PerObjectFallback;
};

}  // namespace lookout::gpu
