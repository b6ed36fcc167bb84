// The observer's draw of every object (ObjectRenderer::recordObserverDraw) and its pipeline:
// it reads the spheres and the main camera's ObjectCullParams (a uniform: with the
// view-projection it would not fit 128 bytes of push constants).
#include "gpu/object_renderer.h"
#include "vk/check.h"
#include "vk/embedded_shaders.h"
#include "vk/graphics_pipeline.h"
#include "vk/vk_objects.h"

#include <cstring>
#include <stdexcept>

namespace lookout::gpu {

void ObjectRenderer::makeObserverPipeline() {
  observerCull_ =
      Buffer(ctx_, sizeof(ObjectCullParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Upload);
  observerPipeline_ = createMeshPipeline(ctx_, observerBindings_.layout(), depthFormat_,
                                         spirv::observerMeshVert(), spirv::observerMeshFrag());
}

uint32_t ObjectRenderer::recordObserverDraw(VkCommandBuffer cmd, const RenderTarget& target,
                                            const glm::mat4& viewProjection,
                                            const glm::vec3& observerEye,
                                            const ObjectFrameParams& mainParams) {
  if (target.colorFormat() != kTargetColorFormat || target.depthFormat() != depthFormat_)
    throw std::runtime_error(
        "ObjectRenderer: the render target's formats differ from the observer mesh pipeline's");
  // Host write before the submission: vkQueueSubmit makes it visible to the device.
  ObjectCullParams cull = objectCullParams(mainParams);
  cull.count = count_;
  cull.meshCount = meshCount_;
  std::memcpy(observerCull_.mapped, &cull, sizeof(cull));
  if (runs_.empty()) return 0;

  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, observerPipeline_);
  observerBindings_.bind(
      cmd, {bufferRange(spheres_), bufferRange(observerCull_, 0, sizeof(ObjectCullParams))});
  VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, vertices_.handle.ptr(), &zero);
  vkCmdBindIndexBuffer(cmd, indices_.handle, 0, VK_INDEX_TYPE_UINT32);
  ObserverMeshParams p{};
  p.viewProjection = viewProjection;
  p.observerEye = glm::vec4(observerEye, 1.0f);
  observerBindings_.pushConstants(cmd, &p, sizeof(p));
  for (const MeshRun& run : runs_) {
    const MeshRange& m = hostRanges_[run.mesh];
    vkCmdDrawIndexed(cmd, m.indexCount, run.count, m.firstIndex, m.vertexOffset, run.first);
  }
  return uint32_t(runs_.size());
}

}  // namespace lookout::gpu
