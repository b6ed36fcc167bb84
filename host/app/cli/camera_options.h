// The camera options every subcommand that looks at something shares (docs/conventions.md):
//   --eye x,y,z --target x,y,z [--world-up x,y,z]   the article's look-at ("Building a Rotation
//                                                    Matrix")
//   --yaw D --pitch D --roll D                       "Relative Rotation", degrees
//   --forward N --strafe N --rise N                  "Relative Motion", units
// Moves may repeat and apply in the order given on the command line. With no camera option at all
// the camera is the article's "An Example": eye (-1,0,1), target (-2,0,2), then pitch +45.
#pragma once

#include <CLI/CLI.hpp>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "math/move.h"
#include "scene/file_axes.h"

namespace lookout::app {

// The article's camera ("An Example").
inline const glm::dvec3 kArticleEye{-1, 0, 1};
inline const glm::dvec3 kArticleTarget{-2, 0, 2};
inline const double kArticlePitchDegrees = 45.0;

// Storage CLI11 fills, plus the options themselves so buildCamera can tell which were given and
// in which order. Must outlive the parse (keep it with the subcommand's callback).
struct CameraArgs {
  std::string eye, target, worldUp;
  std::array<std::vector<double>, kMoveKinds> amounts;  // by Move::Kind, each in the order given
  int reorthonormalizeEvery = 64;
  CLI::Option* eyeOption = nullptr;
  CLI::Option* targetOption = nullptr;
  CLI::Option* worldUpOption = nullptr;
  std::array<CLI::Option*, kMoveKinds> moveOptions{};
  // A camera given whole (render's --camera, --view-matrix: app/cli/camera_file.h), set after the
  // parse: it replaces the look-at, and the moves apply after it.
  std::optional<Camera> start;  // in the world (app/cli/axes_options.h converts a file's)
  // The scene's axes (app/cli/axes_options.h), set after the parse: --eye, --target and --world-up
  // are in the file's coordinates and mapped into the world here. A file scene given no --eye,
  // --target or whole camera starts from a named view (--view, else iso) and is fitted.
  scene::FileAxes axes;
  bool fileScene = false;
  std::string view;  // --view (render), "" = none
  CLI::Option* viewOption = nullptr;
};

// Registers the camera options on `cmd` (a subcommand) and appends a note on the defaults and
// the order of moves to its footer.
void addCameraOptions(CLI::App& cmd, CameraArgs& args);
// --view top|bottom|front|back|left|right|iso (render): the direction the fit looks from.
void addViewOption(CLI::App& cmd, CameraArgs& args);

struct CameraSetup {
  glm::dvec3 eye, target, worldUp;  // in the world
  Camera initial;                   // after the look-at, before any move
  std::vector<Move> moves;          // in the order applied
  Camera final;                     // after every move
  bool articleDefault;              // no camera option was given: the article's camera and pitch
  bool fitView = false;  // the camera is a view's direction (--view, or a file's default):
                         // fitted to the data (scene/fit.h)
  scene::FileAxes axes;  // the scene's: what printed cameras are converted back with
};

// Call after parsing (e.g. in the subcommand's callback). Throws CLI::ValidationError for a bad
// vector value and UsageError for a camera the math refuses (eye == target, an overflowing move):
// both usage errors (exit 64).
CameraSetup buildCamera(const CLI::App& cmd, const CameraArgs& args);

// "x,y,z" as three finite numbers. Throws CLI::ValidationError naming `option` and the text.
glm::dvec3 parseVec3(const std::string& option, const std::string& text);
// The same check as a CLI11 validator (CLI11 prefixes the option's name to the message).
CLI::Validator vec3Check();

}  // namespace lookout::app
