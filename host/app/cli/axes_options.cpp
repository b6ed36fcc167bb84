#include "app/cli/axes_options.h"

#include "app/cli/usage_error.h"
#include "math/rotation.h"

#include <cmath>
#include <cstdio>

namespace lookout::app {

namespace {

glm::dmat4 rowsOf(const glm::dvec3& right, const glm::dvec3& up, const glm::dvec3& out) {
  return fromRows(right, up, out);
}

// Each row of R times a signed permutation: the direction in the other frame, exact.
glm::dmat4 mapRows(const glm::dmat4& R, const glm::dmat3& m) {
  return R * glm::dmat4(m) + glm::dmat4(0.0);
}

}  // namespace

void addAxesOptions(CLI::App& cmd, AxesArgs& args) {
  const char* const group = "File axes (docs/conventions.md)";
  cmd.add_option("--up", args.up,
                 "The file's axis that is up (default by format: z for LAS, STL and text, y for "
                 "PLY, OBJ and glTF, or what the file states). Camera options and printed "
                 "cameras are in the file's coordinates; World Up defaults to this axis")
      ->type_name("x|y|z|-x|-y|-z")
      ->check(CLI::IsMember({"x", "y", "z", "-x", "-y", "-z"}))
      ->group(group);
  cmd.add_option("--handedness", args.handedness,
                 "Whether the file's axes are right-handed (LAS, PLY, OBJ, STL, glTF, text: the "
                 "default) or left-handed (the article's world, lookout's .f32). The file is "
                 "drawn as its own tools draw it, never mirrored")
      ->type_name("left|right")
      ->check(CLI::IsMember({"left", "right"}))
      ->group(group);
}

scene::FileAxes resolveAxes(const AxesArgs& args, const std::string& scene, bool embedded) {
  if (embedded) {
    if (!args.up.empty() || !args.handedness.empty())
      throw UsageError("--up/--handedness: scene '" + scene +
                       "' is lookout's own, in the article's world; they are for files");
    return scene::worldAxes();
  }
  scene::FileAxes a = scene::defaultAxes(scene);
  if (!args.up.empty()) {
    asUsage("", [&] { scene::parseUp(args.up, a); });
    a.source = "--up";
  }
  if (!args.handedness.empty()) {
    asUsage("", [&] { scene::parseHandedness(args.handedness, a); });
    a.source = args.up.empty() ? "--handedness" : "--up, --handedness";
  }
  return a;
}

void printAxes(const scene::FileAxes& axes, bool changeable) {
  std::printf("axes    %s%s\n", scene::describe(axes).c_str(),
              changeable ? "; --up / --handedness to change" : "");
}

Camera fileCamera(const Camera& world, const scene::FileAxes& axes) {
  const glm::dmat3 m = scene::fileToWorld(axes);
  Camera c = world;
  c.R = mapRows(world.R, m);
  c.eye = scene::fromWorld(axes, world.eye);
  c.worldUp = scene::fromWorld(axes, world.worldUp);
  if (world.fallbackAxis) c.fallbackAxis = scene::fromWorld(axes, *world.fallbackAxis);
  return c;
}

Camera worldCamera(const Camera& file, const scene::FileAxes& axes) {
  const glm::dmat3 m = scene::fileToWorld(axes);
  Camera c = file;
  c.R = mapRows(file.R, glm::transpose(m));
  c.eye = scene::toWorld(axes, file.eye);
  c.worldUp = scene::toWorld(axes, file.worldUp);
  if (file.fallbackAxis) c.fallbackAxis = scene::toWorld(axes, *file.fallbackAxis);
  return c;
}

const char* viewNames() {
  return "top|bottom|front|back|left|right|iso";
}

std::optional<glm::dmat4> namedView(const std::string& name) {
  const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  // A map: down the up axis, +x right, forward to the top of the image.
  if (name == "top") return rowsOf(x, z, -y);
  if (name == "bottom") return rowsOf(x, -z, y);
  if (name == "front") return rowsOf(x, y, z);  // along forward, as the article's world is drawn
  if (name == "back") return rowsOf(-x, y, -z);
  if (name == "left") return rowsOf(-z, y, x);  // from -x: Right = Up x Out
  if (name == "right") return rowsOf(z, y, -x);
  // From above the front-left corner (-x, +up, -forward) toward the centre, World Up up.
  if (name == "iso") return makeCamera(glm::dvec3(-1, 1, -1), glm::dvec3(0.0), y).R;
  return std::nullopt;
}

glm::dmat4 defaultFileView() {
  const double up = glm::radians(30.0), left = glm::radians(20.0);
  const glm::dvec3 toEye(-std::sin(left) * std::cos(up), std::sin(up),
                         -std::cos(left) * std::cos(up));
  return makeCamera(toEye, glm::dvec3(0.0), glm::dvec3(0, 1, 0)).R;
}

glm::dmat4 worldViewMatrix(const glm::dmat4& V, const std::string& convention,
                           const scene::FileAxes& axes) {
  // The tool's view space to the article's (x right, y up, z along Out): a sign per axis.
  glm::dmat4 C(1.0);
  if (convention == "opengl")
    C[2][2] = -1.0;  // looks down -z
  else if (convention == "opencv")
    C[1][1] = -1.0;  // y down, looks down +z
  else if (convention != "article")
    throw UsageError("--view-convention: expected article, opengl or opencv, got '" + convention +
                     "'");
  // p_view = V p_file and p_file = M^T p_world: the world's matrix is C V M^T.
  return C * V * glm::dmat4(glm::transpose(scene::fileToWorld(axes))) + glm::dmat4(0.0);
}

}  // namespace lookout::app
