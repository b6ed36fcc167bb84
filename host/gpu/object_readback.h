// The objects cull's results brought back to the host: the stats and the draw counts (checked
// against each other after the fence) and, when asked, the commands the draw path reads.
#pragma once

#include "gpu/objects.h"
#include "gpu/pass.h"
#include "shared.h"
#include "vk/resources.h"

#include <cstdint>
#include <vector>

namespace lookout::gpu {

// What a frame's objects cull and draw did.
struct ObjectResult {
  ObjectStats stats{};     // objectsIn, kept, culled and each reason, as the GPU counted them
  uint32_t drawCount = 0;  // the sum of the GPU-written draw counts (== stats.kept)
  uint32_t drawCalls = 0;  // vkCmdDrawIndexedIndirect* calls recorded (0 in a frame with no view)
  DrawPath path = DrawPath::PerObjectFallback;
};

class ObjectReadback : public Pass {
 public:
  explicit ObjectReadback(const Context& ctx);
  // This frame's objects and path; with `commands`, they receive what the path draws from, as
  // the GPU wrote it: the drawCount packed commands (IndirectCount) or one per object
  // (PerObjectFallback). Both must outlive the frame.
  void set(const Objects& objects, DrawPath path, std::vector<DrawIndexedCmd>* commands);
  void record(VkCommandBuffer cmd) override;
  const char* label() const override { return "object readback"; }
  // Throws if the stats and the draw counts disagree.
  void collect() override;
  const ObjectResult& result() const { return result_; }  // after the fence; drawCalls 0

 private:
  const Context& ctx_;
  const Objects* objects_ = nullptr;
  DrawPath path_ = DrawPath::PerObjectFallback;
  std::vector<DrawIndexedCmd>* commands_ = nullptr;
  Buffer stats_, counts_, commandsReadback_;
  ObjectResult result_;
};

}  // namespace lookout::gpu
