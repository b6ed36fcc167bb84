// `render --trace DIR`: the frame just drawn, traced (app/trace/trace.h), with the image after each
// pass of the camera's view.
#pragma once

#include "app/cli/camera_options.h"
#include "app/render/render_frame.h"

#include <string>

namespace lookout::app {

// Call right after the frame, before anything else draws: its pixels are the image after the
// last pass. Then culls again with the output kept (the cull is stable: the same bytes) and, for
// a scene with objects, draws the points alone for the image between the two passes.
// `camera` is the frame's: the options' after their moves, or where --fit placed it.
void traceRenderFrame(const std::string& dir, const CameraSetup& setup, const Camera& camera,
                      const FrameInputs& in, const scene::SceneSource& source, const Gpu& g);

}  // namespace lookout::app
