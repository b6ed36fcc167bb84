// The objects: every object's bounding sphere culled on the GPU with the article's tolerance
// (cull_objects.comp: keep iff (c - eye).Out > t - r), the VkDrawIndexedIndirectCommands the draw
// reads, and the kept objects' meshes (mesh.vert/.frag). Buffers and pipelines are made once
// and reused; the buffers are bound as each pass records (vk/descriptors.h). The cull, the draw
// and the copies back are passes (cullPass(), draw(), readbackPass()): cull() and render() run
// them in a frame of their own, PointRenderer puts them in a mixed frame (points and objects in
// one image).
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

#include "gpu/camera_view.h"
#include "gpu/cull_params.h"
#include "gpu/frame.h"
#include "gpu/view_settings.h"
#include "math/camera.h"
#include "scene/meshes.h"
#include "shared.h"
#include "vk/descriptors.h"
#include "vk/owned.h"
#include "vk/resources.h"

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

struct ObjectFrame {
  ObjectStats stats{};     // objectsIn, kept, culled and each reason, as the GPU counted them
  uint32_t drawCount = 0;  // the sum of the GPU-written draw counts (== stats.kept)
  uint32_t drawCalls = 0;  // vkCmdDrawIndexedIndirect* calls recorded (0 for cull())
  GpuTimes gpu;
  double submitToFenceMs = 0;  // host wall time of the submission
};

// The ranges of a library's meshes as cull_objects.comp reads them, in MeshId order.
std::vector<MeshRange> meshRanges(const scene::MeshLibrary& meshes);

class ObjectRenderer {
 public:
  // Uploads the meshes (at least one). Throws VulkanError / std::runtime_error on failure.
  ObjectRenderer(const Context& ctx, const scene::MeshLibrary& meshes,
                 const ObjectRendererOptions& options = {});

  // Uploads the objects: bounding spheres (c, r) and one mesh id each. NaN or Inf in a sphere is
  // allowed (culled and counted as non-finite). Throws std::invalid_argument, naming the object,
  // for a size mismatch, a mesh id out of range or a finite negative radius; std::runtime_error
  // if a buffer would exceed one storage binding (maxStorageBufferRange).
  void setObjects(std::span<const glm::vec4> spheres, std::span<const uint32_t> meshIds);
  uint32_t objectCount() const { return count_; }

  bool supports(DrawPath path) const;
  // Throws std::runtime_error when the path is not supported (the message says which feature).
  void checkPath(DrawPath path) const;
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

  // --- the passes of a frame ---
  // This frame's decision, path and (for draw()) view; with `commands`, readbackPass() also
  // copies the commands back. Throws when the path is not supported.
  void setFrame(const ObjectFrameParams& params, DrawPath path, const ViewSettings& view,
                bool commands = false);
  // The cull (count, scan, write), with its own barriers: the previous frame's reads of its
  // buffers -> its writes, and its writes of the commands, counts and stats -> the indirect
  // draw's reads and the copies.
  Pass& cullPass() { return cull_; }
  // The kept objects' meshes, in the camera's target, after cullPass() in the same frame.
  TargetDraw& draw() { return draw_; }
  // The copies of the stats, draw counts (and commands) to the host; after the fence frame()
  // has the counts (checked against each other) and the draw calls recorded.
  Pass& readbackPass() { return readback_; }
  const ObjectFrame& frame() const { return frame_; }
  const std::vector<DrawIndexedCmd>& commands() const { return commands_; }  // when asked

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

 private:
  struct CullStep : Pass {
    ObjectRenderer* r = nullptr;
    void record(VkCommandBuffer cmd) override { r->recordCull(cmd); }
  };
  struct DrawStep : TargetDraw {
    ObjectRenderer* r = nullptr;
    void recordInTarget(VkCommandBuffer cmd, const RenderTarget& target) override {
      r->recordDraw(cmd, target);
    }
  };
  struct ReadbackStep : Pass {
    ObjectRenderer* r = nullptr;
    void record(VkCommandBuffer cmd) override { r->recordReadback(cmd); }
    void collect() override { r->collect(); }
  };
  void recordCull(VkCommandBuffer cmd) const;
  void recordDraw(VkCommandBuffer cmd, const RenderTarget& target);
  void recordReadback(VkCommandBuffer cmd) const;
  void collect();
  ObjectFrame run(const ObjectFrameParams& params, const ViewSettings* view, DrawPath path,
                  std::vector<DrawIndexedCmd>* commands);
  uint32_t callCount() const;  // indirect calls for count_ draws of at most drawsPerCall_
  void makeObserverPipeline();

  const Context& ctx_;
  bool drawIndirectCount_ = false, multiDraw_ = false, firstInstance_ = false;
  uint32_t drawsPerCall_ = 1;
  uint32_t maxWorkGroups_ = 1;
  uint32_t meshCount_ = 0;
  uint32_t count_ = 0;
  Submitter submitter_;
  FrameClock clock_;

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
  VkFormat depthFormat_ = VK_FORMAT_UNDEFINED;

  // The cull reads and writes every buffer; the meshes' vertex shaders read the spheres and mesh
  // ids (read-only, so vertexPipelineStoresAndAtomics is not needed), the observer's the spheres
  // and the main camera's ObjectCullParams.
  PipelineBindings cullBindings_, drawBindings_, observerBindings_;
  vk::Pipeline cullPipeline_, drawPipeline_;
  vk::Pipeline observerPipeline_;

  // This frame (setFrame) and what it produced.
  ObjectFrameParams params_;
  DrawPath path_ = DrawPath::PerObjectFallback;
  ViewSettings view_;
  bool wantCommands_ = false;
  uint32_t drawCalls_ = 0;
  ObjectFrame frame_;
  std::vector<DrawIndexedCmd> commands_;
  CullStep cull_;
  DrawStep draw_;
  ReadbackStep readback_;
  std::unique_ptr<CameraView> image_;  // render()'s image, made at the first render's size
};

}  // namespace lookout::gpu
