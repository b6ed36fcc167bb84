// The one place that pins shared.h's layouts: if a struct changes size or a member moves, the
// build fails here instead of the GPU reading garbage.
#include "shared.h"

#include <vulkan/vulkan.h>

#include <cstddef>

namespace lookout::gpu {

static_assert(sizeof(CullParams) == 112);
static_assert(offsetof(CullParams, Tr) == 0);
static_assert(offsetof(CullParams, eye) == 64);
static_assert(offsetof(CullParams, Out) == 80);
static_assert(offsetof(CullParams, count) == 96);
static_assert(sizeof(CullParams) <= 128, "push constants: 128 bytes is the guaranteed minimum");

static_assert(sizeof(DrawCmd) == sizeof(VkDrawIndirectCommand));
static_assert(offsetof(DrawCmd, vertexCount) == offsetof(VkDrawIndirectCommand, vertexCount));
static_assert(offsetof(DrawCmd, instanceCount) == offsetof(VkDrawIndirectCommand, instanceCount));
static_assert(offsetof(DrawCmd, firstVertex) == offsetof(VkDrawIndirectCommand, firstVertex));
static_assert(offsetof(DrawCmd, firstInstance) == offsetof(VkDrawIndirectCommand, firstInstance));

static_assert(sizeof(DrawIndexedCmd) == sizeof(VkDrawIndexedIndirectCommand));
static_assert(offsetof(DrawIndexedCmd, indexCount) ==
              offsetof(VkDrawIndexedIndirectCommand, indexCount));
static_assert(offsetof(DrawIndexedCmd, vertexOffset) ==
              offsetof(VkDrawIndexedIndirectCommand, vertexOffset));
static_assert(offsetof(DrawIndexedCmd, firstInstance) ==
              offsetof(VkDrawIndexedIndirectCommand, firstInstance));

static_assert(sizeof(CullStats) == 16);
static_assert(offsetof(CullStats, nonFinite) == 12);

static_assert(sizeof(DrawParams) == 96);
static_assert(offsetof(DrawParams, depthRange) == 64);
static_assert(offsetof(DrawParams, pointSize) == 80);
static_assert(sizeof(DrawParams) <= 128);

static_assert(sizeof(vec4) == 16 && sizeof(mat4) == 64, "GLM must not pad or align differently");

}  // namespace lookout::gpu
