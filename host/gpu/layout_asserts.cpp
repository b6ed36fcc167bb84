// The one place that pins shared.h's layouts: if a struct changes size or a member moves, the
// build fails here instead of the GPU reading garbage.
#include "shared.h"

#include <vulkan/vulkan.h>

#include <cstddef>

namespace lookout::gpu {

static_assert(sizeof(CullParams) == 192);
static_assert(offsetof(CullParams, Tr) == 0);
static_assert(offsetof(CullParams, eye) == 64);
static_assert(offsetof(CullParams, Out) == 80);
static_assert(offsetof(CullParams, sides) == 96);
static_assert(offsetof(CullParams, farPlane) == 160);
static_assert(offsetof(CullParams, cullMode) == 176);
static_assert(sizeof(CullParams) % 16 == 0, "std140 uniform: whole vec4s");

static_assert(sizeof(CullChunk) == 16);
static_assert(sizeof(CullChunk) <= 128, "push constants: 128 bytes is the guaranteed minimum");
static_assert(offsetof(CullChunk, firstSegment) == 8);

static_assert(sizeof(SegmentStats) == 16);
static_assert(offsetof(SegmentStats, outsideSides) == 12);
static_assert((kPointsPerSegment & (kPointsPerSegment - 1)) == 0,
              "a power of two, so every subgroup size up to it divides it");
static_assert(kPointsPerSegment <= 255,
              "a segment's count of each removal reason is tallied in a byte (cull_classify.glsl)");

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

static_assert(sizeof(DrawParams) == 96);
static_assert(offsetof(DrawParams, depthRange) == 64);
static_assert(offsetof(DrawParams, pointSize) == 80);
static_assert(sizeof(DrawParams) <= 128);
static_assert(sizeof(ObserverDrawParams) == 80);
static_assert(sizeof(RasterParams) == 128, "push constants: 128 bytes is the guaranteed minimum");
static_assert(offsetof(RasterParams, depthRange) == 64);
static_assert(offsetof(RasterParams, pointSize) == 80);
static_assert(offsetof(RasterParams, subpixels) == 108);
static_assert(offsetof(RasterParams, clipXY) == 112);
static_assert(offsetof(ObserverDrawParams, pointSize) == 64);
static_assert(sizeof(ObserverMeshParams) == 80);
static_assert(offsetof(ObserverMeshParams, observerEye) == 64);

static_assert(sizeof(NodeCullParams) == 112);
static_assert(sizeof(NodeCullParams) <= 128, "push constants: 128 bytes is the guaranteed minimum");
static_assert(offsetof(NodeCullParams, Out) == offsetof(ObjectCullParams, Out));
static_assert(offsetof(NodeCullParams, sides) == offsetof(ObjectCullParams, sides));
static_assert(offsetof(NodeCullParams, count) == 96);
static_assert(offsetof(NodeCullParams, lodPixels) == 108);
static_assert(sizeof(NodeTest) == 16);
static_assert(offsetof(NodeTest, nearest) == 8);
static_assert(offsetof(NodeTest, span) == 12);

static_assert(sizeof(vec4) == 16 && sizeof(mat4) == 64, "GLM must not pad or align differently");

// Objects mode.
static_assert(kObjectTileSize == kObjectCullWorkgroupSize * kObjectsPerInvocation);
static_assert(kObjectsPerInvocation <= 32, "cull_objects.comp keeps the decisions in a uint mask");
static_assert(kObjectTileSize < 65536, "cull_objects.comp packs two tile counts in 16 bits each");
static_assert(sizeof(MeshRange) == 16);
static_assert(offsetof(MeshRange, vertexOffset) == 8);
static_assert(sizeof(ObjectTile) == 16);
static_assert(offsetof(ObjectTile, offset) == 8);
static_assert(sizeof(ObjectStats) == 32);
static_assert(offsetof(ObjectStats, nonFinite) == 12);
static_assert(offsetof(ObjectStats, outsideSides) == 24);
static_assert(offsetof(ObjectTile, frustumRemoved) == 12);
static_assert(sizeof(ObjectCullParams) == 128,
              "push constants: 128 bytes is the guaranteed minimum");
static_assert(offsetof(ObjectCullParams, Out) == 16);
static_assert(offsetof(ObjectCullParams, sides) == 32);
static_assert(offsetof(ObjectCullParams, count) == 96);
static_assert(offsetof(ObjectCullParams, meshCount) == 116);
static_assert(offsetof(ObjectCullParams, cullMode) == 120);
static_assert(sizeof(MeshDrawParams) == 128, "push constants: 128 bytes is the guaranteed minimum");
static_assert(offsetof(MeshDrawParams, TrRight) == 64);
static_assert(offsetof(MeshDrawParams, TrOut) == 96);
static_assert(offsetof(MeshDrawParams, depthNear) == 112);
static_assert(offsetof(MeshDrawParams, objectBase) == 120);
static_assert(offsetof(DrawIndexedCmd, instanceCount) ==
              offsetof(VkDrawIndexedIndirectCommand, instanceCount));
static_assert(offsetof(DrawIndexedCmd, firstIndex) ==
              offsetof(VkDrawIndexedIndirectCommand, firstIndex));

}  // namespace lookout::gpu
