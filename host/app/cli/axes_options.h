// A file's axes on the command line (--up, --handedness; scene/file_axes.h), the views a user
// names (--view top|bottom|front|back|left|right|iso) and the convention of a --view-matrix
// (--view-convention article|opengl|opencv). Camera options, printed cameras and camera files are
// in the file's coordinates; the renderer's camera is in the world: the conversions are here.
#pragma once

#include "math/camera.h"
#include "scene/file_axes.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace lookout::app {

struct AxesArgs {
  std::string up, handedness;
  std::string viewConvention = "article";
};

// --up and --handedness (render and cull).
void addAxesOptions(CLI::App& cmd, AxesArgs& args);

// The axes of the scene `scene` (a name or a file; cull passes its --points): the world for an
// embedded scene, else the file's default with --up/--handedness over it. Throws UsageError for
// --up/--handedness with an embedded scene.
scene::FileAxes resolveAxes(const AxesArgs& args, const std::string& scene, bool embedded);

// "axes    right-handed, z up (LAS); --up / --handedness to change"
void printAxes(const scene::FileAxes& axes, bool changeable = true);

// A world camera seen in the file's coordinates (rows Right, Up, Out as the file's directions,
// eye, World Up), and back. Exact: each entry is copied or negated.
Camera fileCamera(const Camera& world, const scene::FileAxes& axes);
Camera worldCamera(const Camera& file, const scene::FileAxes& axes);

// The rotation of a named view in the world (a file's up is the world's +y, its forward +z, its
// right +x): rows Right, Up, Out. nullopt for a name that is not a view.
std::optional<glm::dmat4> namedView(const std::string& name);
const char* viewNames();  // "top|bottom|front|back|left|right|iso"
// A file's view when no camera option is given: from the front, 30 degrees above the horizon and
// turned 20 degrees toward the left, so the top, the front and a side show, the far side beyond.
glm::dmat4 defaultFileView();

// A view matrix given in the file's coordinates and `convention` (article: rows Right, Up, Out;
// opengl: the camera looks down -z, y up; opencv: looks down +z, y down) as the article's Tr in
// the world. Throws UsageError naming --view-convention for an unknown convention.
glm::dmat4 worldViewMatrix(const glm::dmat4& V, const std::string& convention,
                           const scene::FileAxes& axes);

}  // namespace lookout::app
