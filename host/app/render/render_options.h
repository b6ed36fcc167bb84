// The options of `lookout render` and what they are parsed into: the scene, the image and the
// cull, the scene's colour and fit, the outputs, the device, the camera. cmd_render.cpp runs
// the command from a parsed RenderArgs.
#pragma once

#include "app/cli/axes_options.h"
#include "app/cli/camera_file.h"
#include "app/cli/camera_options.h"
#include "app/cli/cull_options.h"
#include "app/cli/gpu_session.h"
#include "app/cli/view_options.h"
#include "app/render/frame_outputs.h"
#include "app/render/index_scene.h"
#include "app/render/render_stream.h"
#include "app/render/scene_view.h"
#include "gpu/point_raster.h"

#include <CLI/CLI.hpp>

#include <string>

namespace lookout::app {

struct RenderArgs {
  std::string scene = "default";
  ViewArgs view;
  double tolerance = 0.0;
  CullMode mode = CullMode::Behind;
  std::string out = "lookout.png";
  std::string path;
  std::string stats;
  std::string trace;     // --trace DIR: every stage of the frame as files (app/trace/trace.h)
  std::string observer;  // "" = none, "only" or "side-by-side"
  std::string mesh;      // --mesh FILE: the mesh of every object of an object scene
  std::string drawPath = "auto";
  gpu::RasterKind raster = gpu::RasterKind::Auto;
  StreamChoice stream = StreamChoice::Auto;
  DeviceArgs device;
  CameraArgs camera;
  AxesArgs axes;  // --up, --handedness, --view-convention (app/cli/axes_options.h)
  CameraFileArgs cameraFile;
  SceneViewArgs sceneView;
  FrameOutputArgs outputs;  // --depth-out, --index-out, --shade (app/render/frame_outputs.h)
  IndexRenderArgs
      index;  // --lod, --lod-pixels, --point-budget, --cache-mb (app/render/index_scene.h)
};

// Every option of `lookout render` on `cmd`, in the order --help lists them, and the --path
// format as the help's footer.
void addRenderOptions(CLI::App* cmd, RenderArgs& a);

}  // namespace lookout::app
