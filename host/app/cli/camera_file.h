// The options of `lookout render` that take or give a camera whole, and the projection kind:
//   --camera F.json        a camera written by --camera-out (io/camera_json.h): R, eye, World Up
//                          and, unless given on the command line, --size, --fov/--ortho, --near,
//                          --far. Moves on the command line apply after it.
//   --view-matrix M|@FILE  Tr, 16 numbers row-major (math/view_matrix.h): R and eye recovered.
//   --camera-out F.json    the camera the image was drawn from, written atomically.
//   --ortho W              an orthographic view W world units wide (gpu/view_settings.h).
// --camera and --view-matrix replace the look-at, so each excludes --eye, --target, --world-up
// and the other.
#pragma once

#include "app/cli/axes_options.h"
#include "app/cli/camera_options.h"
#include "app/cli/view_options.h"
#include "gpu/view_settings.h"
#include "io/atomic_file.h"
#include "io/camera_json.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

namespace lookout::app {

struct CameraFileArgs {
  std::string camera, viewMatrix, cameraOut;
  const CLI::Option* orthoOption = nullptr;
};

// Registers --camera, --view-matrix and --camera-out in the camera group and --ortho beside
// --fov (storing into view.orthoWidth). Call after addCameraOptions and the --size/--fov/--near/
// --far options.
// Also --view-convention (into axes.viewConvention).
void addCameraFileOptions(CLI::App& cmd, CameraFileArgs& args, ViewArgs& view, AxesArgs& axes);

// After parsing, before buildCamera and viewSettings: a --camera file's or --view-matrix's
// camera into camera.start, and the file's image settings into `view` where the command line
// did not give them. Both are in the file's coordinates (camera.axes, set before) and, for
// --view-matrix, in axes.viewConvention; camera.start is their world camera. Throws UsageError
// naming the option (and for a file the field and value); a file that cannot be read is a
// runtime error (io::InputError).
void applyCameraFile(const CLI::App& cmd, const CameraFileArgs& args, CameraArgs& camera,
                     ViewArgs& view, const AxesArgs& axes);

// --view-matrix's value: 16 numbers separated by commas or white space, or @FILE holding them.
// Throws UsageError naming --view-matrix.
glm::dmat4 parseViewMatrix(const std::string& text);

// What --camera-out records of a frame drawn from `camera` (file coordinates: fileCamera()) with
// `view`;
// `fovDegrees` as given, so it reads back to the same radians.
io::CameraRecord cameraRecord(const Camera& camera, const gpu::ViewSettings& view,
                              double fovDegrees);

// --camera-out's file, written and closed but not committed (the caller commits it with the
// PNG); null when --camera-out was not given.
std::unique_ptr<io::OutputFile> writeCameraOut(const std::string& path,
                                               const io::CameraRecord& record);

}  // namespace lookout::app
