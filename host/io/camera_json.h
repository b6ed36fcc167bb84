// A camera as a file (`render --camera-out F.json`, read back by `render --camera F.json`): the
// article's R (rows Right, Up, Out) and eye, Tr = R T(-eye) beside them for other tools, and the
// projection the image was drawn with. docs/conventions.md ("Camera files") has the format.
//
// Every number is written with the fewest digits that read back the same double, so a camera
// read back is the camera written, bit for bit, and renders the same PNG.
#pragma once

#include "io/json_out.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <string_view>

namespace lookout::io {

inline constexpr const char* kCameraFormat = "lookout camera 1";

struct CameraRecord {
  glm::dmat4 R{1.0};  // rows Right, Up, Out (math/rotation.h)
  glm::dvec3 eye{0.0};
  glm::dvec3 worldUp{0, 1, 0};
  bool ortho = false;        // the projection: perspective (fovDegrees) or orthographic
  double fovDegrees = 60.0;  // perspective: the vertical field of view
  double orthoWidth = 0.0;   // orthographic: the view's width in world units
  double nearPlane = 0.05, farPlane = 500.0;
  uint32_t width = 1280, height = 720;
};

// {"format", "eye", "right", "up", "out", "world_up", "Tr" (4 rows), "projection",
//  "fov_degrees" | "ortho_width", "near", "far", "size"}.
Json cameraJson(const CameraRecord& c);

// Parses and checks a camera file's text. Throws std::invalid_argument with one line naming the
// field and the value: not JSON, a missing field, a wrong type, a non-finite number, a value out
// of range (the ranges of --fov, --ortho, --near/--far, --size), rows that are not a rotation
// (checkRotation within kCameraFileTolerance), a Tr that is not R T(-eye). `det` is the
// determinant the rows must have: +1, or -1 for a camera written in a right-handed file's
// coordinates (scene/file_axes.h), whose Right is Out x Up there.
CameraRecord parseCameraJson(std::string_view text, double det = 1.0);

// How far from orthonormal R, and from R T(-eye) Tr, may be: the six digits a hand-edited file
// keeps, and far above what a written file rounds to (~1e-16).
inline constexpr double kCameraFileTolerance = 1e-6;

}  // namespace lookout::io
