// The objects of a scene on the GPU: the meshes they are drawn with, every object's bounding
// sphere and mesh id, and what the objects cull writes (the VkDrawIndexedIndirectCommands the
// draw reads, the draw counts, the stats). Uploaded once; each pass binds the buffers it reads
// as it records (vk/descriptors.h); the objects cull, draw and readback of a frame read them
// (gpu/renderer.h).
//
// Two draw paths, which draw the same image:
// - IndirectCount: the kept objects' commands packed in input order plus a GPU-written draw
//   count, drawn with vkCmdDrawIndexedIndirectCount. Needs drawIndirectCount (Vulkan 1.2) and
//   drawIndirectFirstInstance (the command's firstInstance carries the object's index).
// - PerObjectFallback: one command per object in input order, instanceCount 1 if kept and 0 if
//   not, drawn with vkCmdDrawIndexedIndirect: drawCount = N (stride 20) with multiDrawIndirect
//   and drawIndirectFirstInstance, else one drawCount = 1 call per object with the object's index
//   pushed as a constant. Works on every Vulkan 1.3 device.
// Calls are split at maxDrawIndirectCount draws (read off the device).
#pragma once

#include "scene/meshes.h"
#include "shared.h"
#include "vk/owned.h"
#include "vk/resources.h"

#include <cstdint>
#include <span>
#include <vector>

namespace lookout::gpu {

enum class DrawPath { IndirectCount, PerObjectFallback };
const char* drawPathName(DrawPath path);

// The features the objects' passes may use, each ANDed with what the device has: a test turns
// one off to run the path a device without it would take.
struct ObjectOptions {
  bool useDrawIndirectCount = true;
  bool useMultiDrawIndirect = true;
  bool useFirstInstance = true;
  uint32_t maxDrawsPerCall = 0;  // 0: the device's maxDrawIndirectCount; else the smaller one
  // 0: the device's maxComputeWorkGroupCount[0]; else the smaller one (tests lower it to run
  // the shader's grid-stride loop without millions of objects).
  uint32_t maxWorkGroups = 0;
};

// The ranges of a library's meshes as cull_objects.comp reads them, in MeshId order.
std::vector<MeshRange> meshRanges(const scene::MeshLibrary& meshes);

class Objects {
 public:
  // Uploads the meshes (at least one). Throws VulkanError / std::runtime_error on failure.
  Objects(const Context& ctx, const scene::MeshLibrary& meshes, const ObjectOptions& options = {});

  // Uploads the objects: bounding spheres (c, r) and one mesh id each. NaN or Inf in a sphere is
  // allowed (culled and counted as non-finite). Throws std::invalid_argument, naming the object,
  // for a size mismatch, a mesh id out of range or a finite negative radius; std::runtime_error
  // if a buffer would exceed one storage binding (maxStorageBufferRange).
  void set(std::span<const glm::vec4> spheres, std::span<const uint32_t> meshIds);
  uint32_t count() const { return count_; }

  bool supports(DrawPath path) const;
  // Throws std::runtime_error when the path is not supported (the message says which feature).
  void checkPath(DrawPath path) const;
  uint32_t drawsPerCall() const { return drawsPerCall_; }  // draws per indirect call, at most
  uint32_t callCount() const;  // indirect calls for count() draws of at most drawsPerCall()
  bool multiDraw() const { return multiDraw_; }
  bool firstInstance() const { return firstInstance_; }  // firstInstance carries the index
  uint32_t maxWorkGroups() const { return maxWorkGroups_; }
  uint32_t meshCount() const { return meshCount_; }

  // The runs of consecutive objects with the same mesh (the observer draws one call per run).
  struct MeshRun {
    uint32_t first, count, mesh;
  };
  const std::vector<MeshRun>& runs() const { return runs_; }
  const std::vector<MeshRange>& hostRanges() const { return hostRanges_; }

  // What the passes bind.
  const Buffer& spheres() const { return spheres_; }
  const Buffer& meshIds() const { return meshIds_; }
  const Buffer& meshRanges() const { return meshRanges_; }
  const Buffer& tiles() const { return tiles_; }
  const Buffer& vertices() const { return vertices_; }
  const Buffer& indices() const { return indices_; }
  const Buffer& commands() const { return cmds_; }
  const Buffer& drawCounts() const { return drawCounts_; }
  const Buffer& stats() const { return stats_; }

 private:
  const Context& ctx_;
  Submitter uploads_;  // one-shot staging copies, outside any frame
  bool drawIndirectCount_ = false, multiDraw_ = false, firstInstance_ = false;
  uint32_t drawsPerCall_ = 1;
  uint32_t maxWorkGroups_ = 1;
  uint32_t meshCount_ = 0;
  uint32_t count_ = 0;

  Buffer vertices_, indices_, meshRanges_;
  Buffer spheres_, meshIds_, tiles_, cmds_, drawCounts_, stats_;
  std::vector<MeshRange> hostRanges_;
  std::vector<MeshRun> runs_;
};

}  // namespace lookout::gpu
