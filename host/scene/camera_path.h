// Camera paths for `lookout render --path FILE`: a small text format, one command per line.
//
//   lookat ex,ey,ez tx,ty,tz   a new camera at eye e looking at target t (the article's look-at,
//                              "Building a Rotation Matrix"), keeping the current World Up
//   yaw D | pitch D | roll D   relative rotation by D degrees ("Relative Rotation")
//   forward N | strafe N | rise N   relative motion by N units ("Relative Motion")
//   frames N                   the previous command N more times (1 <= N <= 100000)
//   # ...                      a comment (whole-line or trailing); blank lines are skipped
//
// Each command except `frames` renders one frame after it is applied; `frames N` renders N more.
// Words are separated by spaces or tabs; spaces around the commas of a vector are allowed.
// `frames` after `lookat` holds that view for N more frames.
#pragma once

#include "math/move.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace lookout::scene {

// A lookat or one of the command-line moves (math/move.h).
struct PathStep {
  bool lookAt = false;           // a new camera at eye looking at target; else `move`
  Move move;                     // not lookAt
  glm::dvec3 eye{0}, target{0};  // lookAt only
  uint32_t frames = 1;           // times the step is applied, each followed by a frame
  size_t line = 0;               // 1-based line in the file it came from
};

// what() is one line: "<name>:<line>: <reason>" (or "<name>: <reason>" for the file as a whole).
struct CameraPathError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr uint32_t kMaxPathRepeat = 100000;
// The frames one path may render in all: a million frames is over nine hours of video at 30
// frames/s, and the number the user is told before anything is drawn.
inline constexpr uint64_t kMaxPathFrames = 1000000;

// Parses a whole path. Errors (CameraPathError, naming `nameForErrors` and the line): an unknown
// command, a wrong number of arguments, a word that is not a number, a non-finite number,
// `frames` before any command, N not a whole number in 1..kMaxPathRepeat, a lookat whose eye
// equals its target, more than kMaxPathFrames frames in all. A path with no command is an error too
// (it would render nothing).
std::vector<PathStep> parseCameraPath(std::string_view text, const std::string& nameForErrors);
// Reads the file and parses it; the file's path names the errors.
std::vector<PathStep> loadCameraPath(const std::string& path);

// Sum of the steps' frames (what the path renders).
uint64_t frameCount(const std::vector<PathStep>& steps);

// Applies the step once: a lookat replaces the camera (keeping its World Up and its
// re-orthonormalization interval), a move is applied with applyMove, as the command-line moves
// are. May throw MathError.
void applyStep(Camera& camera, const PathStep& step);

// "lookat (0, 0, 5) -> (0, 0, 0)", "yaw +2°", "forward -0.5".
std::string describe(const PathStep& step);

}  // namespace lookout::scene
