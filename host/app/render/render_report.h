// What `lookout render` prints and writes about its frames: the text lines of a single frame and
// of a --path sequence, and the --stats JSON keys they share.
#pragma once

#include "app/render/render_frame.h"
#include "io/json_out.h"
#include "math/camera.h"
#include "scene/scene_source.h"

#include <utility>
#include <vector>

namespace lookout::app {

// The host's stages in the order they ran: ("scene", ms), ("vulkan_init", ms), ...
using Stages = std::vector<std::pair<const char*, double>>;

// "camera  eye (-1, 0, 1)  Out (...)  Up (...)  Right (...)", and a note when World Up fell back:
// the world camera `c` in the file's coordinates (`axes`).
void printCamera(const char* label, const Camera& c, const scene::FileAxes& axes);
// "device  llvmpipe (...) (validation: core + synchronization)"
void printDevice(const gpu::Context& ctx);
// "mesh    FILE.obj: N triangles, bounding sphere ..." when the scene has an OBJ mesh.
void printSceneNote(const scene::SceneSource& s);
// The points' line (unless the scene is objects alone) and the objects' line with the draw path.
void printFrameStats(const scene::SceneSource& source, const gpu::FrameResult& f);
// "time    scene 52.1 ms  vulkan_init 94.0 ms  ...", two spaces between stages.
void printStages(const Stages& stages);

// {"scene": ms, "vulkan_init": ms, ...}
io::Json stagesJson(const Stages& stages);
// Adds the keys one frame has in the single-frame file and in each entry of a sequence's
// "frames": eye, out, stats, objects (with objects), gpu_ms (with timestamps),
// compute_invocations.
void addFrameJson(io::Json& j, const Camera& camera, const gpu::FrameResult& f);
// A single frame's --stats: addFrameJson's keys (the camera in the file's coordinates, as
// `camera` is) and "stages_ms".
io::Json frameStatsJson(const Camera& camera, const gpu::FrameResult& frame, const Stages& stages);

}  // namespace lookout::app
