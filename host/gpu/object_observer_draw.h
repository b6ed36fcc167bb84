// The observer's view of EVERY object (observer_mesh.vert/.frag), each coloured by the main
// camera's decision (the same classification as cull_objects.comp: kept warm, culled dim blue;
// non-finite ones are not drawn). Needs no cull: direct vkCmdDrawIndexed calls, one per run of
// consecutive objects with the same mesh, firstInstance = the run's first object. Recorded by
// the observer's pass (gpu/observer_pass.h) into its target.
#pragma once

#include "gpu/cull_params.h"
#include "gpu/objects.h"
#include "vk/descriptors.h"
#include "vk/owned.h"
#include "vk/resources.h"

#include <cstdint>

namespace lookout::gpu {

class RenderTarget;

class ObjectObserverDraw {
 public:
  explicit ObjectObserverDraw(const Context& ctx);
  // Between target.begin() and target.end(). Writes the main camera's ObjectCullParams (from
  // `mainParams`) to a host-visible uniform, so the previous submission that read it must have
  // completed. Returns the draw calls recorded. Throws if the target's formats are not the
  // pipeline's.
  uint32_t record(VkCommandBuffer cmd, const RenderTarget& target, const glm::mat4& viewProjection,
                  const glm::vec3& observerEye, const Objects& objects,
                  const ObjectCameraParams& mainParams);

 private:
  const Context& ctx_;
  VkFormat depthFormat_;
  Buffer observerCull_;        // the main camera's ObjectCullParams (uniform)
  PipelineBindings bindings_;  // the spheres and the uniform
  vk::Pipeline observerPipeline_;
};

}  // namespace lookout::gpu
