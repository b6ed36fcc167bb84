// The image options of `lookout render`: --size, --fov, --near, --far, --point-size and
// --background, checked and turned into the renderer's ViewSettings. (render registers them among
// its other options, in the order --help lists them.)
#pragma once

#include "gpu/view_settings.h"

#include <CLI/CLI.hpp>

#include <string>

namespace lookout::app {

struct ViewArgs {
  std::string size = "1280x720";
  double fovDegrees = 60.0;
  double nearPlane = 0.05, farPlane = 500.0;
  float pointSize = 2.0f;
  std::string background;   // "" = ViewSettings' default
  double orthoWidth = 0.0;  // --ortho W (app/cli/camera_file.h); 0 = perspective
};

// --background's check: r,g,b each in 0..1 (CLI11 prefixes the option's name to the message).
CLI::Validator backgroundCheck();

// Throws UsageError naming the option for a size that is not WxH in 1..16384, a FOV
// outside (0, 180), near/far not 0 < near < far, a point size outside 1..64, an --ortho width
// that is not a finite number > 0.
gpu::ViewSettings viewSettings(const ViewArgs& args);

}  // namespace lookout::app
