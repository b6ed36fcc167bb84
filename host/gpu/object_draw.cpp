#include "gpu/object_draw.h"

#include "vk/embedded_shaders.h"
#include "vk/graphics_pipeline.h"
#include "vk/vk_objects.h"

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cstddef>
#include <stdexcept>

namespace lookout::gpu {

namespace {

constexpr VkDeviceSize kCmdSize = sizeof(DrawIndexedCmd);

}  // namespace

ObjectDraw::ObjectDraw(const Context& ctx)
    : depthFormat_(targetDepthFormat(ctx)),
      bindings_(ctx, VK_PIPELINE_BIND_POINT_GRAPHICS, VK_SHADER_STAGE_VERTEX_BIT,
                {{kBindingObjectSpheres, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                 {kBindingObjectMeshIds, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                sizeof(MeshDrawParams)) {
  pipeline_ = createMeshPipeline(ctx, bindings_.layout(), depthFormat_, spirv::meshVert(),
                                 spirv::meshFrag());
}

void ObjectDraw::set(const Objects& objects, const ObjectCameraParams& params, DrawPath path,
                     const ViewSettings& view) {
  objects_ = &objects;
  params_ = params;
  path_ = path;
  view_ = view;
  calls_ = 0;
}

void ObjectDraw::recordInTarget(VkCommandBuffer cmd, const RenderTarget& target) {
  const Objects& o = *objects_;
  const uint32_t count = o.count();
  // The pipeline was made for RenderTarget's formats (the same choice: sRGB colour, the first
  // depth format the device has of D32, X8_D24, D16).
  if (target.colorFormat() != kTargetColorFormat || target.depthFormat() != depthFormat_)
    throw std::runtime_error(
        "ObjectDraw: the render target's formats differ from the mesh pipeline's");
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  bindings_.bind(cmd, {bufferRange(o.spheres()), bufferRange(o.meshIds())});
  VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, o.vertices().handle.ptr(), &zero);
  vkCmdBindIndexBuffer(cmd, o.indices().handle, 0, VK_INDEX_TYPE_UINT32);
  MeshDrawParams d{};
  d.projection = projection(view_);
  d.TrRight = glm::row(params_.Tr, 0);
  d.TrUp = glm::row(params_.Tr, 1);
  d.TrOut = glm::row(params_.Tr, 2);
  d.depthNear = view_.depthNear;
  d.depthFar = view_.depthFar > view_.depthNear ? view_.depthFar : view_.depthNear + 1.0f;
  d.objectBase = 0;
  // Far meshes fade to the background; the default one (whatever its alpha: --background
  // transparent) is sent as 0 so its exact value is kept.
  if (glm::vec3(view_.background) != glm::vec3(ViewSettings{}.background)) {
    const glm::vec4 c = glm::clamp(view_.background, 0.0f, 1.0f);
    d.fogColor = glm::packUnorm4x8(glm::vec4(glm::vec3(c), 1.0f));
  }
  bindings_.pushConstants(cmd, &d, sizeof(d));

  uint32_t calls = 0;
  const uint32_t L = o.drawsPerCall();
  const uint32_t stride = uint32_t(kCmdSize);
  if (path_ == DrawPath::IndirectCount) {
    // Call k draws commands [k L, k L + L) and reads its count from drawCounts[k]: the GPU
    // decides how many of the maxDrawCount slots are real.
    for (uint32_t k = 0; k < o.callCount(); ++k, ++calls) {
      const uint32_t first = k * L;
      vkCmdDrawIndexedIndirectCount(cmd, o.commands().handle, first * kCmdSize,
                                    o.drawCounts().handle, k * sizeof(uint32_t),
                                    std::min(L, count - first), stride);
    }
  } else if (o.multiDraw() && o.firstInstance()) {
    // One command per object; the culled ones have instanceCount 0 and draw nothing.
    for (uint32_t k = 0; k < o.callCount(); ++k, ++calls) {
      const uint32_t first = k * L;
      vkCmdDrawIndexedIndirect(cmd, o.commands().handle, first * kCmdSize,
                               std::min(L, count - first), stride);
    }
  } else {
    // No multi-draw (drawCount must be 0 or 1, VUID-vkCmdDrawIndexedIndirect-drawCount-02718),
    // or no firstInstance: one call per object. Without firstInstance the object's index is
    // pushed instead (objectBase), and firstInstance in the commands is 0.
    for (uint32_t i = 0; i < count; ++i, ++calls) {
      if (!o.firstInstance()) {
        d.objectBase = i;
        vkCmdPushConstants(cmd, bindings_.layout(), VK_SHADER_STAGE_VERTEX_BIT,
                           offsetof(MeshDrawParams, objectBase), sizeof(uint32_t), &d.objectBase);
      }
      vkCmdDrawIndexedIndirect(cmd, o.commands().handle, i * kCmdSize, 1, stride);
    }
  }
  calls_ = calls;
}

}  // namespace lookout::gpu
