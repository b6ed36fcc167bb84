// The observer's pipeline for the objects: it reads the spheres and the main camera's
// ObjectCullParams (a uniform: with the view-projection it would not fit 128 bytes of push
// constants).
#include "gpu/object_observer_draw.h"

#include "gpu/render_target.h"
#include "vk/check.h"
#include "vk/embedded_shaders.h"
#include "vk/graphics_pipeline.h"
#include "vk/vk_objects.h"

#include <cstring>
#include <stdexcept>

namespace lookout::gpu {

ObjectObserverDraw::ObjectObserverDraw(const Context& ctx)
    : ctx_(ctx),
      depthFormat_(targetDepthFormat(ctx)),
      bindings_(ctx, VK_PIPELINE_BIND_POINT_GRAPHICS, VK_SHADER_STAGE_VERTEX_BIT,
                {{kBindingObjectSpheres, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                 {kBindingObserverObjectCull, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER}},
                sizeof(ObserverMeshParams)) {
  observerCull_ =
      Buffer(ctx_, sizeof(ObjectCullParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Upload);
  observerPipeline_ = createMeshPipeline(ctx_, bindings_.layout(), depthFormat_,
                                         spirv::observerMeshVert(), spirv::observerMeshFrag());
}

uint32_t ObjectObserverDraw::record(VkCommandBuffer cmd, const RenderTarget& target,
                                    const glm::mat4& viewProjection, const glm::vec3& observerEye,
                                    const Objects& objects, const ObjectCameraParams& mainParams) {
  if (target.colorFormat() != kTargetColorFormat || target.depthFormat() != depthFormat_)
    throw std::runtime_error(
        "ObjectObserverDraw: the render target's formats differ from the observer mesh pipeline's");
  // Host write before the submission: vkQueueSubmit makes it visible to the device.
  ObjectCullParams cull = objectCullParams(mainParams);
  cull.count = objects.count();
  cull.meshCount = objects.meshCount();
  std::memcpy(observerCull_.mapped, &cull, sizeof(cull));
  if (objects.runs().empty()) return 0;

  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, observerPipeline_);
  bindings_.bind(cmd, {bufferRange(objects.spheres()),
                       bufferRange(observerCull_, 0, sizeof(ObjectCullParams))});
  VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, objects.vertices().handle.ptr(), &zero);
  vkCmdBindIndexBuffer(cmd, objects.indices().handle, 0, VK_INDEX_TYPE_UINT32);
  ObserverMeshParams p{};
  p.viewProjection = viewProjection;
  p.observerEye = glm::vec4(observerEye, 1.0f);
  bindings_.pushConstants(cmd, &p, sizeof(p));
  for (const Objects::MeshRun& run : objects.runs()) {
    const MeshRange& m = objects.hostRanges()[run.mesh];
    vkCmdDrawIndexed(cmd, m.indexCount, run.count, m.firstIndex, m.vertexOffset, run.first);
  }
  return uint32_t(objects.runs().size());
}

}  // namespace lookout::gpu
