// The cull options of `lookout cull` and `lookout verify`: --tolerance, --mode and, for frustum
// mode, the view the frustum belongs to (--fov, --aspect, --far).
#pragma once

#include "gpu/object_renderer.h"
#include "math/camera.h"
#include "shared.h"

#include <CLI/CLI.hpp>

#include <string>

namespace lookout::app {

struct CullArgs {
  double tolerance = 0.0;
  std::string mode = "behind";
  double fovDegrees = 60.0;
  double aspect = 16.0 / 9.0;
  double far = 500.0;
};

void addCullOptions(CLI::App& cmd, CullArgs& args);
// The CullParams for this camera; throws std::invalid_argument naming a bad option.
gpu::CullParams makeParams(const Camera& camera, const CullArgs& args);
// The same for the objects cull (the radius is the tolerance on every plane).
gpu::ObjectFrameParams makeObjectParams(const Camera& camera, const CullArgs& args);

}  // namespace lookout::app
