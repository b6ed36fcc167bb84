// --camera, --view-matrix, --camera-out and --ortho: a camera in and out of lookout whole.
#include "app/cli/camera_file.h"

#include "app/cli/usage_error.h"
#include "io/read_input.h"
#include "math/view_matrix.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lookout::app {

namespace {

bool given(const CLI::App& cmd, const char* name) {
  const CLI::Option* o = cmd.get_option_no_throw(name);
  return o != nullptr && o->count() > 0;
}

// The file's image settings, where the command line did not give its own.
void takeView(const CLI::App& cmd, const io::CameraRecord& c, ViewArgs& view) {
  if (!given(cmd, "--size")) view.size = std::to_string(c.width) + "x" + std::to_string(c.height);
  if (!given(cmd, "--near")) view.nearPlane = c.nearPlane;
  if (!given(cmd, "--far")) view.farPlane = c.farPlane;
  // The projection: --ortho, else --fov (perspective), else the file's.
  if (given(cmd, "--ortho") || given(cmd, "--fov")) return;
  if (c.ortho)
    view.orthoWidth = c.orthoWidth;
  else
    view.fovDegrees = c.fovDegrees;
}

Camera cameraOf(const glm::dmat4& R, const glm::dvec3& eye, const glm::dvec3& worldUp) {
  Camera c;
  c.R = R;
  c.eye = eye;
  c.worldUp = worldUp;
  return c;
}

const char* const kCameraFileFooter =
    "Cameras whole: --camera F.json (as --camera-out writes it) or --view-matrix Tr replaces\n"
    "the look-at, so neither goes with --eye, --target or --world-up; moves then apply after\n"
    "it, in the order given (--camera shot.json --yaw 10 turns the saved shot). --camera also\n"
    "sets --size, --fov or --ortho, --near and --far, each unless given. The same file and\n"
    "scene give the same PNG, byte for byte. --camera-out records the camera the image was\n"
    "drawn from: after the moves and after --fit (or a file's fitted default), in the file's\n"
    "coordinates.";

}  // namespace

void addCameraFileOptions(CLI::App& cmd, CameraFileArgs& args, ViewArgs& view, AxesArgs& axes) {
  const char* const group = "Camera (see below)";
  CLI::Option* camera =
      cmd.add_option("--camera", args.camera,
                     "Start from a camera written by --camera-out: its R, eye and World Up, and "
                     "its --size, --fov or --ortho, --near and --far unless given here. Moves "
                     "apply after it; --eye, --target and --world-up cannot be given with it. "
                     "The same camera and scene give the same PNG")
          ->type_name("F.json")
          ->group(group);
  CLI::Option* matrix =
      cmd.add_option("--view-matrix", args.viewMatrix,
                     "Start from the world-to-view matrix Tr = R T(-eye): 16 numbers, row-major "
                     "(in the file's coordinates and --view-convention: the article's rows Right, "
                     "Up, Out, then 0,0,0,1), or @FILE holding them. R and the eye are "
                     "recovered as the article recovers T (R^T Tr = T); a matrix that is not a "
                     "rotation plus a translation, or is a mirror, is refused. Moves apply after "
                     "it")
          ->type_name("m00,...,m33|@FILE")
          ->group(group)
          ->excludes(camera);
  cmd.add_option("--view-convention", axes.viewConvention,
                 "The convention of --view-matrix: article (rows Right, Up, Out; Right = Up x "
                 "Out), opengl (the camera looks down -z, y up: three.js, Open3D, Blender), opencv "
                 "(looks down +z, y down: OpenCV, COLMAP, photogrammetry)")
      ->type_name("article|opengl|opencv")
      ->check(CLI::IsMember({"article", "opengl", "opencv"}))
      ->capture_default_str()
      ->group(group)
      ->needs(matrix);
  for (const char* name : {"--eye", "--target", "--world-up"})
    if (CLI::Option* o = cmd.get_option_no_throw(name)) {
      camera->excludes(o);
      matrix->excludes(o);
    }
  cmd.add_option("--camera-out", args.cameraOut,
                 "Also write the camera of the image as JSON (written atomically): eye, Right, "
                 "Up, Out, World Up, Tr (4 rows), the projection (fov or ortho width), near, far, "
                 "size. --camera reads it back. Not with --path (the path file and --camera "
                 "give its cameras)")
      ->type_name("F.json")
      ->group(group)
      ->excludes("--path");
  args.orthoOption =
      cmd.add_option("--ortho", view.orthoWidth,
                     "Orthographic instead of perspective: the view is W world units wide, "
                     "centred on the Out axis, and as high as the image's aspect makes it; a "
                     "point at view x lands at column (x/W + 1/2) width. --fov is then unused; "
                     "the cull keeps its behind-the-camera plane. Top-down: --pitch -90")
          ->type_name("W");
  cmd.footer(cmd.get_footer() + "\n\n" + kCameraFileFooter);
}

glm::dmat4 parseViewMatrix(const std::string& text) {
  std::string numbers = text;
  if (!text.empty() && text[0] == '@')
    numbers = std::string(io::readInput(text.substr(1)).text());  // unreadable: exit 2
  std::array<double, 16> m{};
  size_t count = 0;
  const char* p = numbers.c_str();
  const auto separator = [](char c) {
    return c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r';
  };
  while (*p) {
    while (*p && separator(*p)) ++p;
    if (!*p) break;
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p || (*end && !separator(*end)))
      throw UsageError("--view-matrix: expected 16 numbers (row-major, commas or spaces), got '" +
                       std::string(p).substr(0, 40) + "'");
    if (!std::isfinite(v))
      throw UsageError("--view-matrix: entry " + std::to_string(count + 1) + " is not finite: '" +
                       std::string(p, size_t(end - p)) + "'");
    if (count == 16) throw UsageError("--view-matrix: expected 16 numbers (row-major), got more");
    m[count++] = v;
    p = end;
  }
  if (count != 16)
    throw UsageError("--view-matrix: expected 16 numbers (row-major), got " +
                     std::to_string(count));
  return matrixFromRows(m);
}

void applyCameraFile(const CLI::App& cmd, const CameraFileArgs& args, CameraArgs& camera,
                     ViewArgs& view, const AxesArgs& axes) {
  if (!args.viewMatrix.empty()) {
    const glm::dmat4 Tr =
        worldViewMatrix(parseViewMatrix(args.viewMatrix), axes.viewConvention, camera.axes);
    const Pose pose = asUsage(
        "--view-matrix (in the file's coordinates, --view-convention " + axes.viewConvention + ")",
        [&] { return poseFromTr(Tr, io::kCameraFileTolerance); });
    camera.start = cameraOf(pose.R, pose.eye, glm::dvec3(0, 1, 0));
  }
  if (!args.camera.empty()) {
    const io::InputBytes bytes = io::readInput(args.camera);  // unreadable: exit 2
    // In the file's coordinates: a right-handed file's rows have det -1 there.
    const double det = scene::determinant(camera.axes);
    const io::CameraRecord c =
        asUsage("--camera " + args.camera, [&] { return io::parseCameraJson(bytes.text(), det); });
    camera.start = worldCamera(cameraOf(c.R, c.eye, c.worldUp), camera.axes);
    takeView(cmd, c, view);
  }
}

io::CameraRecord cameraRecord(const Camera& camera, const gpu::ViewSettings& view,
                              double fovDegrees) {
  io::CameraRecord r;
  r.R = camera.R;
  r.eye = camera.eye;
  r.worldUp = camera.worldUp;
  r.ortho = view.orthoWidth > 0;
  r.fovDegrees = fovDegrees;
  r.orthoWidth = view.orthoWidth;
  r.nearPlane = view.nearPlane;
  r.farPlane = view.farPlane;
  r.width = view.width;
  r.height = view.height;
  return r;
}

std::unique_ptr<io::OutputFile> writeCameraOut(const std::string& path,
                                               const io::CameraRecord& record) {
  if (path.empty()) return nullptr;
  const std::string text =
      io::jsonText(io::cameraJson(record), io::JsonLayout::Pretty, io::JsonDigits::Shortest);
  // Never a file that --camera would refuse (a fitted far past float, a pose out of tolerance).
  // A right-handed file's rows have det -1 in its coordinates, as --camera then expects.
  const double det = glm::determinant(glm::dmat3(record.R)) < 0 ? -1.0 : 1.0;
  try {
    io::parseCameraJson(text, det);
  } catch (const std::exception& e) {
    throw std::runtime_error("--camera-out " + path + ": the camera cannot be written as one " +
                             "--camera reads back (" + e.what() + ")");
  }
  auto file = std::make_unique<io::OutputFile>(path);
  std::fprintf(file->file(), "%s\n", text.c_str());
  file->close();
  return file;
}

}  // namespace lookout::app
