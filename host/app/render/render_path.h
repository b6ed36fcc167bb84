// `lookout render --path FILE`: a numbered sequence of PNGs along a camera path
// (scene/camera_path.h), on one Context and one Renderer, with PNG encoding on a writer
// thread (io/png_queue.h) so that encoding frame k overlaps drawing frame k+1.
#pragma once

#include "app/cli/stopwatch.h"
#include "app/render/frame_outputs.h"
#include "app/render/render_frame.h"
#include "app/render/render_report.h"
#include "scene/camera_path.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lookout::app {

// "walk.png" -> "walk_0001.png": at least 4 digits, more when the sequence needs them
// (digitsFor), so the names sort in frame order.
std::string frameName(const std::string& out, uint64_t number, int digits);
int digitsFor(uint64_t frames);

// Walks the whole path on the CPU before any GPU work, so a camera the math refuses (a lookat
// with no line of sight, a move that overflows the eye, Tr overflowing) fails at once, naming
// the line, instead of after some frames were written. Throws scene::CameraPathError.
void checkPath(const std::string& file, const std::vector<scene::PathStep>& steps, Camera c);

// What the sequence takes from the command line.
struct PathRun {
  std::string pathFile;  // --path, as given
  std::string out;       // --out: the frames are frameName(out, 1..N)
  std::string stats;     // --stats, "" for none
  CullSettings cull;
  ObserverMode observer = ObserverMode::None;
  FrameOutputs outputs;  // each frame's NAME_0001.png / .u32 beside --out's
};

// Renders every frame of `steps` from `start`, prints the progress and the summary, writes
// --stats; returns the exit code. `stages` holds the set-up's stages, `begin` when the command
// began (for "total").
int renderPath(const PathRun& run, const std::vector<scene::PathStep>& steps, const Camera& start,
               const gpu::ViewSettings& view, const scene::SceneSource& source, const Gpu& g,
               Stages& stages, Clock::time_point begin);

}  // namespace lookout::app
