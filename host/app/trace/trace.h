// `--trace DIR` on render and cull: each stage's inputs and outputs for one frame, as files a
// learner opens directly (docs/trace.md walks through one):
//   camera.json              the look-at, each move's matrix and the camera after it (R, eye, T,
//                            Tr), and the floats the GPU got (CullParams)
//   points_first.csv, points_last.csv   the first and last kTracePoints input points
//   segments.csv             every segment: its DrawCmd and SegmentStats as the GPU wrote them,
//                            and its holes (slots past vertexCount, which nothing reads)
//   survivors_first.csv, survivors_last.csv   those points' segments slot by slot, holes shown
//   survivors_mixed.csv      the same for the first 16 segments that are partly kept
//   objects.csv, object_tiles.csv, object_commands.csv   (scenes with objects) each object's
//                            verdict, the count and scan stages' per-tile values, and the
//                            commands the write stage left
//   image_*.png              the camera's image after each pass (render only)
#pragma once

#include "app/cli/camera_options.h"
#include "gpu/cull_params.h"
#include "gpu/renderer.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lookout::app {

// Points (and objects) traced at each end of the input: a multiple of the segment size.
inline constexpr uint32_t kTracePoints = 16 * gpu::kPointsPerSegment;

// Before any work: creates DIR's parents. Throws std::runtime_error naming DIR if they cannot be
// made or written, or if DIR exists and is not a directory.
void prepareTraceDir(const std::string& dir);

// --trace DIR as one output: the files are written into "DIR.tmp.PID" beside it, and commit()
// renames that into place as DIR (where DIR exists and holds files, each file is renamed into
// it, over an earlier trace's). Destroyed uncommitted (a full disk, a signal), it leaves nothing.
class TraceOutput {
 public:
  explicit TraceOutput(const std::string& dir);
  ~TraceOutput();
  TraceOutput(const TraceOutput&) = delete;
  TraceOutput& operator=(const TraceOutput&) = delete;
  const std::string& dir() const { return staging_; }  // where the trace's files are written
  void commit();

 private:
  std::string final_, staging_;
  bool committed_ = false;
};

void writeTraceCamera(const std::string& dir, const CameraSetup& setup, const Camera& camera,
                      const gpu::CullParams& params);

// The input points and what the cull made of them (`out`: a frame's FrameDesc::survivors).
void writeTracePoints(const std::string& dir, std::span<const glm::vec4> points,
                      const gpu::CullOutput& out);

// The objects' stages: the verdicts (the CPU reference, which the tests hold equal to the GPU's),
// the per-tile counts and their exclusive scan, and the commands the GPU wrote on `path`.
void writeTraceObjects(const std::string& dir, std::span<const glm::vec4> spheres,
                       std::span<const uint32_t> meshIds, const gpu::ObjectCameraParams& params,
                       gpu::DrawPath path, const std::vector<gpu::DrawIndexedCmd>& commands);

void writeTraceImage(const std::string& dir, const std::string& name, std::span<const uint8_t> rgba,
                     uint32_t width, uint32_t height);

}  // namespace lookout::app
