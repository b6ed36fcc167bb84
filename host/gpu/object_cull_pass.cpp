#include "gpu/object_cull_pass.h"

#include "vk/embedded_shaders.h"
#include "vk/vk_objects.h"

#include <algorithm>

namespace lookout::gpu {

namespace {

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

}  // namespace

ObjectCullPass::ObjectCullPass(const Context& ctx)
    : bindings_(ctx, VK_PIPELINE_BIND_POINT_COMPUTE, VK_SHADER_STAGE_COMPUTE_BIT,
                {{kBindingObjectSpheres, kStorage},
                 {kBindingObjectMeshIds, kStorage},
                 {kBindingMeshRanges, kStorage},
                 {kBindingObjectTiles, kStorage},
                 {kBindingObjectCmds, kStorage},
                 {kBindingObjectDrawCounts, kStorage},
                 {kBindingObjectStats, kStorage}},
                sizeof(ObjectCullParams)) {
  pipeline_ = makeComputePipeline(ctx, bindings_.layout(), spirv::cullObjectsComp());
}

void ObjectCullPass::set(const Objects& objects, const ObjectCameraParams& params, DrawPath path) {
  objects.checkPath(path);
  objects_ = &objects;
  params_ = params;
  path_ = path;
}

void ObjectCullPass::record(VkCommandBuffer cmd) {
  const Objects& o = *objects_;
  const uint32_t count = o.count();
  // The previous frame's reads (indirect commands, copies) and writes (cull, copies into the
  // readback buffers) -> this frame's cull and copy writes: write-after-read needs the execution
  // dependency, write-after-write the memory one.
  memoryBarrier(cmd,
                VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                    VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                    VK_ACCESS_2_TRANSFER_WRITE_BIT);

  ObjectCullParams p = objectCullParams(params_);
  p.count = count;
  p.compaction =
      path_ == DrawPath::IndirectCount ? kObjectCompactionPacked : kObjectCompactionPerObject;
  p.drawsPerCall = o.drawsPerCall();
  p.firstInstanceIsIndex = o.firstInstance() ? 1u : 0u;
  p.meshCount = o.meshCount();
  // Round up so the last partial tile runs (the shader bounds-checks); cap at the device's limit
  // and let the shader's grid-stride loop cover the rest.
  const uint64_t tiles = (uint64_t(count) + kObjectTileSize - 1) / kObjectTileSize;
  const uint32_t groups = uint32_t(std::min<uint64_t>(tiles, o.maxWorkGroups()));

  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  bindings_.bind(cmd,
                 {bufferRange(o.spheres()), bufferRange(o.meshIds()), bufferRange(o.meshRanges()),
                  bufferRange(o.tiles()), bufferRange(o.commands()), bufferRange(o.drawCounts()),
                  bufferRange(o.stats())});
  p.pass = kObjectPassCount;
  bindings_.pushConstants(cmd, &p, sizeof(p));
  if (groups > 0) vkCmdDispatch(cmd, groups, 1, 1);
  // Count's per-tile counts (shader write) -> Scan's reads of them and its writes of the offsets.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  // Always runs, also for 0 objects: it writes the stats and the draw counts.
  p.pass = kObjectPassScan;
  bindings_.pushConstants(cmd, &p, sizeof(p));
  vkCmdDispatch(cmd, 1, 1, 1);
  if (groups > 0) {
    // Scan's tile offsets (shader write) -> Write's reads of them.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    p.pass = kObjectPassWrite;
    bindings_.pushConstants(cmd, &p, sizeof(p));
    vkCmdDispatch(cmd, groups, 1, 1);
  }
  // The cull's writes of the commands, draw counts and stats -> the indirect draw's reads of the
  // commands and counts, and the copies of all three back to the host.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

}  // namespace lookout::gpu
