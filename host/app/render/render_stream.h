// `lookout render --scene FILE` for a point file streamed instead of loaded: read a chunk at a
// time on a reader thread (app/render/point_stream.h), each chunk uploaded, culled and drawn over
// the last (gpu::FrameDesc::overLast) into one image, so peak memory is the ring's and the
// device's chunk buffers, not the file's size. The first pass over the file (positions only)
// gives the origin and, for a fitted camera, the bounds (scene/fit.h: scanBounds).
#pragma once

#include "app/cli/camera_options.h"
#include "app/cli/gpu_session.h"
#include "app/render/frame_outputs.h"
#include "app/render/scene_view.h"
#include "cull/cull_settings.h"
#include "gpu/point_raster.h"
#include "gpu/view_settings.h"

#include <CLI/CLI.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

namespace lookout::app {

// A file is streamed when its header gives more points than this (render --stream auto).
inline constexpr uint64_t kStreamAbovePoints = uint64_t(1) << 23;  // 8,388,608
inline constexpr size_t kStreamChunkPoints = size_t(1) << 22;      // 4,194,304 (64 MiB of vec4)

enum class StreamChoice { Auto, Always, Never };

// --stream auto|always|never on `cmd`, with its help text.
void addStreamOption(CLI::App& cmd, StreamChoice& choice, const std::string& help);

// kStreamChunkPoints, or LOOKOUT_STREAM_CHUNK_POINTS where set (tests put seams in small files).
size_t streamChunkPoints();

// Whether `scene` (the --scene value) is a point file to stream: a point file (not an embedded
// scene's name, not a mesh file) whose header or size gives its count, over kStreamAbovePoints for
// Auto. False for anything else (the whole-file path then reports its errors), except that
// Always lets the reader's own error of a regular file through.
bool shouldStream(const std::string& scene, StreamChoice choice);
// Whether `scene` names a file that may be a point file: not an embedded scene, not .obj.
bool isPointFileName(const std::string& scene);

struct StreamRender {
  std::string file, out, stats;
  CullSettings cull;
  gpu::ViewSettings view;
  CameraSetup cam;          // the camera options (file coordinates)
  SceneViewArgs sceneView;  // --color, --fit and whether --near, --far were given
  gpu::RasterKind raster = gpu::RasterKind::Auto;
  DeviceArgs device;
  size_t chunkPoints = kStreamChunkPoints;
  std::string cameraOut{};  // --camera-out, "" for none
  double fovDegrees = 60;   // --fov as given, for --camera-out
  FrameOutputs outputs;     // of the whole image, after the last chunk
};

// Renders the file and writes --out (and --stats); prints what `lookout render` prints, with a
// line on the stream (chunks, points/s, peak RSS). Returns the exit code.
int renderStreamed(const StreamRender& r);

// The process's peak resident set so far (VmHWM), in MiB; 0 where it cannot be read.
double peakRssMib();

}  // namespace lookout::app
