// A camera as the article builds it ("The Mathematics of the 3D Rotation Matrix"): the rotation
// R, whose rows are Right, Up and Out, and the eye; the view matrix Tr = R T(-eye). Coordinates
// are lookout's world (left-handed, y up: Right = Up x Out), angles are radians.
#pragma once

#include "lookout/export.h"

#include <array>

namespace lookout {
// v1: the API's version in every mangled name (and apart from lookout's internal types).
inline namespace v1 {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

// What a view matrix's view space is (the rows of a 4x4 given or returned, row-major):
//   Article  x Right, y Up, z Out (the article's Tr)
//   OpenGL   the camera looks down -z, y up
//   OpenCV   the camera looks down +z, y down
enum class ViewConvention { Article, OpenGL, OpenCV };

struct LOOKOUT_API Camera {
  Vec3 right{1, 0, 0}, up{0, 1, 0}, out{0, 0, 1};  // the rows of R
  Vec3 eye{0, 0, 0};
  Vec3 worldUp{0, 1, 0};
  double fovY = 1.0471975511965976;  // vertical field of view: 60 degrees
  double orthoWidth = 0;             // > 0: orthographic, this many units wide (fovY unused)
  // Relative rotations re-orthonormalize R every 64 (the article's "occasionally correct for
  // round-off error"); this counts them.
  int rotationsSinceRepair = 0;

  // "Building a Rotation Matrix": Out toward the target, Up from World Up. When World Up is
  // (nearly) parallel to Out the next world axis is used, as the article suggests. Throws Error
  // (Usage) for eye == target or a non-finite input.
  static Camera lookAt(Vec3 eye, Vec3 target, Vec3 worldUp = {0, 1, 0});
  // The article's "An Example": eye (-1, 0, 1), target (-2, 0, 2), then pitch up 45 degrees
  // (the command line's default camera).
  static Camera article();
  // From a world-to-view matrix, row-major (m[4 i + j] is row i, column j). Throws Error (Usage)
  // when it is not a rotation and a translation (a mirror, a scale, a last row not 0,0,0,1).
  static Camera fromViewMatrix(const std::array<double, 16>& m,
                               ViewConvention convention = ViewConvention::Article);

  // "Relative Rotation": yaw about Up (positive turns left), pitch about Right (positive looks
  // up), roll about Out (positive turns Up toward Right). "Relative Motion": the eye moves
  // along Out, Right or Up. Each returns *this; Error (Usage) for a non-finite amount.
  Camera& yaw(double radians);
  Camera& pitch(double radians);
  Camera& roll(double radians);
  Camera& forward(double n);
  Camera& strafe(double n);
  Camera& rise(double n);

  // Tr in `convention`, row-major.
  std::array<double, 16> viewMatrix(ViewConvention convention = ViewConvention::Article) const;
};

}  // namespace v1
}  // namespace lookout
