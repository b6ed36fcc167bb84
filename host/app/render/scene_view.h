// What `lookout render` does with a scene once it is loaded and before the GPU sees it: the
// --color it is drawn in (scene/color_mode.h) and, with --fit or for a file scene given no
// camera option, the camera that frames it (scene/fit.h). Prints what it chose, so a run can be
// reproduced and edited: the file's format and origin, the colour mode, the fitted eye and
// target (in the file's coordinates).
#pragma once

#include "app/cli/camera_options.h"
#include "gpu/view_settings.h"
#include "scene/color_mode.h"
#include "scene/fit.h"
#include "scene/scene_source.h"

#include <CLI/CLI.hpp>

#include <string>

namespace lookout::app {

struct SceneViewArgs {
  std::string color;  // --color, checked while parsing; "" = file or depth
  bool fit = false;
  const CLI::Option* nearOption = nullptr;  // to tell a given --near/--far from the default
  const CLI::Option* farOption = nullptr;
};

// --color and --fit (call after --near and --far are registered).
void addSceneViewOptions(CLI::App& cmd, SceneViewArgs& args);

// Fills the scene's colours, prints the warnings of the file (stderr) and the scene's lines,
// and returns the camera to render from: cam.final, or the fitted one (fitView). Throws
// std::invalid_argument for a --color the scene has no attribute for.
Camera prepareSceneView(scene::SceneSource& source, const SceneViewArgs& args,
                        const CameraSetup& cam, gpu::ViewSettings& view);

// Whether the camera is fitted to the scene: --fit, --view, or a file given no camera option.
bool fitsCamera(const SceneViewArgs& args, const CameraSetup& cam, bool fromFile);

// What `what` the fit framed, a printf format of its radius, for the fit line.
inline constexpr const char* kFitWhatBox =
    "the bounding sphere (radius %.4g) of the 1st-99th percentile box";
// A fitted camera (`fit`, in world coordinates) and the view it needs: far widened to reach the
// whole bounding sphere unless --far was given (a far past float's range is refused), and near
// with it unless --near was given. Prints "fit     eye (...) target (...): ..." in the file's
// coordinates and returns fit.camera.
Camera fitView(const scene::Fit& fit, const SceneViewArgs& args, const scene::FileAxes& axes,
               gpu::ViewSettings& view, const char* what = kFitWhatBox);

}  // namespace lookout::app
