// The cull options of `lookout cull` and `lookout verify`: --tolerance, --mode and, for frustum
// mode, the view the frustum belongs to (--fov, --aspect, --far).
#pragma once

#include "gpu/cull_params.h"
#include "math/camera.h"
#include "shared.h"

#include <CLI/CLI.hpp>

#include <string>

namespace lookout::app {

// --mode behind|frustum, parsed here once into `mode` (a bad value is a usage error naming it).
CLI::Option* addCullModeOption(CLI::App& cmd, CullMode& mode, const std::string& help);

struct CullArgs {
  double tolerance = 0.0;
  CullMode mode = CullMode::Behind;
  double fovDegrees = 60.0;
  double aspect = 16.0 / 9.0;
  double far = 500.0;
};

void addCullOptions(CLI::App& cmd, CullArgs& args);
// The settings these options give; throws UsageError naming a bad option.
CullSettings cullSettings(const CullArgs& args);
// The CullParams for this camera; throws UsageError naming a bad option.
gpu::CullParams makeParams(const Camera& camera, const CullArgs& args);
// The same for the objects cull (the radius is the tolerance on every plane).
gpu::ObjectCameraParams makeObjectParams(const Camera& camera, const CullArgs& args);

}  // namespace lookout::app
