// The objects mode, one frame end to end: cull every object's bounding sphere on the GPU with
// the article's tolerance (cull_objects.comp: keep iff (c - eye).Out > t - r), write the
// VkDrawIndexedIndirectCommands the draw reads, draw the meshes (mesh.vert/.frag) into an
// offscreen colour + depth image (its own RenderTarget), and copy the image, the stats, the draw
// counts and (when asked) the commands back. Pipelines, buffers and the descriptor set are made
// once and reused. The record*() calls put the same cull and draw into a caller's command buffer
// and RenderTarget instead (PointRenderer's mixed frame: points and objects in one image).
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

#include "gpu/point_renderer.h"  // ViewSettings, projection()
#include "gpu/render_target.h"
#include "gpu/resources.h"
#include "math/camera.h"
#include "scene/meshes.h"
#include "shared.h"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace lookout::gpu {

enum class DrawPath { IndirectCount, PerObjectFallback };
const char* drawPathName(DrawPath path);

// The features the renderer may use, each ANDed with what the device has: a test turns one off
// to run the path a device without it would take.
struct ObjectRendererOptions {
  bool useDrawIndirectCount = true;
  bool useMultiDrawIndirect = true;
  bool useFirstInstance = true;
  uint32_t maxDrawsPerCall = 0;  // 0: the device's maxDrawIndirectCount; else the smaller one
  // 0: the device's maxComputeWorkGroupCount[0]; else the smaller one (tests lower it to run
  // the shader's grid-stride loop without millions of objects).
  uint32_t maxWorkGroups = 0;
};

using ObjectTimes = GpuTimes;  // gpu/frame_timer.h

struct ObjectFrame {
  ObjectStats stats{};     // objectsIn, kept, culled and each reason, as the GPU counted them
  uint32_t drawCount = 0;  // the sum of the GPU-written draw counts (== stats.kept)
  uint32_t drawCalls = 0;  // vkCmdDrawIndexedIndirect* calls recorded (0 for cull())
  ObjectTimes gpu;
  double submitToFenceMs = 0;  // host wall time of the submission
};

// The ranges of a library's meshes as cull_objects.comp reads them, in MeshId order.
std::vector<MeshRange> meshRanges(const scene::MeshLibrary& meshes);

class ObjectRenderer {
 public:
  // Uploads the meshes (at least one). Throws VulkanError / std::runtime_error on failure.
  ObjectRenderer(const Context& ctx, const scene::MeshLibrary& meshes,
                 const ObjectRendererOptions& options = {});
  ~ObjectRenderer();
  ObjectRenderer(const ObjectRenderer&) = delete;
  ObjectRenderer& operator=(const ObjectRenderer&) = delete;

  // Uploads the objects: bounding spheres (c, r) and one mesh id each. NaN or Inf in a sphere is
  // allowed (culled and counted as non-finite). Throws std::invalid_argument, naming the object,
  // for a size mismatch, a mesh id out of range or a finite negative radius; std::runtime_error
  // if a buffer would exceed one storage binding (maxStorageBufferRange).
  void setObjects(std::span<const glm::vec4> spheres, std::span<const uint32_t> meshIds);
  uint32_t objectCount() const { return count_; }

  bool supports(DrawPath path) const;
  uint32_t drawsPerCall() const { return drawsPerCall_; }  // draws per indirect call, at most

  // Cull only. commands (optional): what the path draws from, as the GPU wrote it: the
  // drawCount packed commands (IndirectCount) or one per object (PerObjectFallback). Throws
  // std::runtime_error when the path is not supported (see supports()).
  ObjectFrame cull(const ObjectFrameParams& params, DrawPath path,
                   std::vector<DrawIndexedCmd>* commands = nullptr);
  // Cull, then draw into a view.width x view.height image (pixels()).
  ObjectFrame render(const ObjectFrameParams& params, const ViewSettings& view, DrawPath path,
                     std::vector<DrawIndexedCmd>* commands = nullptr);
  std::span<const uint8_t> pixels() const;  // RGBA8 sRGB, row 0 at the top; empty before render
  uint32_t width() const;                   // of the last render's image; 0 before
  uint32_t height() const;

  // --- the same frame recorded into a caller's command buffer (one submission, one target) ---
  // Throws std::runtime_error when the path is not supported (the message says which feature).
  void checkPath(DrawPath path) const;
  // The cull, with its own barriers: the previous frame's reads of its buffers -> its writes, and
  // its writes of the commands, counts and stats -> the indirect draw's reads and the copies.
  void recordCull(VkCommandBuffer cmd, const ObjectFrameParams& params, DrawPath path) const;
  // The draw of the kept objects, between target.begin() and target.end(), after recordCull in
  // the same command buffer. Returns the indirect calls recorded. Throws if the target's formats
  // are not the pipeline's.
  uint32_t recordDraw(VkCommandBuffer cmd, const RenderTarget& target,
                      const ObjectFrameParams& params, const ViewSettings& view,
                      DrawPath path) const;
  // The copies of the stats and draw counts (and, with `commands`, the commands; call
  // prepareCommandsReadback() before recording) to host-visible buffers. The caller records the
  // copy -> host barrier after them.
  void prepareCommandsReadback();
  // The observer's view of EVERY object (observer_mesh.vert/.frag), each coloured by the main
  // camera's decision on `mainParams` (the same classification as cull_objects.comp: kept warm,
  // culled dim blue; non-finite ones are not drawn), between target.begin() and target.end().
  // Needs no cull: direct vkCmdDrawIndexed calls, one per run of consecutive objects with the
  // same mesh, firstInstance = the run's first object. Writes the main camera's ObjectCullParams
  // to a host-visible uniform, so the previous submission that read it must have completed.
  // Returns the draw calls recorded. Throws if the target's formats are not the pipeline's.
  uint32_t recordObserverDraw(VkCommandBuffer cmd, const RenderTarget& target,
                              const glm::mat4& viewProjection, const glm::vec3& observerEye,
                              const ObjectFrameParams& mainParams);
  void recordReadback(VkCommandBuffer cmd, bool commands = false) const;
  // After the submission's fence: the counts (checked against each other), drawCalls and the
  // times left 0.
  ObjectFrame readback(DrawPath path, std::vector<DrawIndexedCmd>* commands = nullptr) const;

 private:
  ObjectFrame run(const ObjectFrameParams& params, const ViewSettings* view, DrawPath path,
                  std::vector<DrawIndexedCmd>* commands);
  void bindDescriptors();
  uint32_t callCount() const;  // indirect calls for count_ draws of at most drawsPerCall_
  void release();

  const Context& ctx_;
  bool drawIndirectCount_ = false, multiDraw_ = false, firstInstance_ = false;
  uint32_t drawsPerCall_ = 1;
  uint32_t maxWorkGroups_ = 1;
  uint32_t meshCount_ = 0;
  uint32_t count_ = 0;
  Submitter submitter_;

  Buffer vertices_, indices_, meshRanges_;
  Buffer spheres_, meshIds_, tiles_, cmds_, drawCounts_, stats_;
  Buffer statsReadback_, countsReadback_, cmdsReadback_;
  // The observer draw: the mesh ranges on the host, the runs of consecutive objects with the same
  // mesh (first object, count, mesh id), and the main camera's ObjectCullParams (uniform).
  std::vector<MeshRange> hostRanges_;
  struct MeshRun {
    uint32_t first, count, mesh;
  };
  std::vector<MeshRun> runs_;
  Buffer observerCull_;
  std::unique_ptr<RenderTarget> target_;  // render()'s image, made at the first render's size
  VkFormat depthFormat_ = VK_FORMAT_UNDEFINED;

  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  VkPipelineLayout cullLayout_ = VK_NULL_HANDLE, drawLayout_ = VK_NULL_HANDLE;
  VkPipeline cullPipeline_ = VK_NULL_HANDLE, drawPipeline_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout observerSetLayout_ = VK_NULL_HANDLE;  // set 1: the uniform
  VkDescriptorPool observerPool_ = VK_NULL_HANDLE;
  VkDescriptorSet observerSet_ = VK_NULL_HANDLE;
  VkPipelineLayout observerLayout_ = VK_NULL_HANDLE;
  VkPipeline observerPipeline_ = VK_NULL_HANDLE;
  VkQueryPool timestamps_ = VK_NULL_HANDLE;
};

}  // namespace lookout::gpu
