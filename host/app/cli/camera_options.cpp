// The shared camera options: parsing the vectors, keeping the moves in command-line order, and
// building the camera the article's way (look-at, then relative rotation and motion).
#include "app/cli/camera_options.h"

#include "app/cli/axes_options.h"
#include "app/cli/usage_error.h"

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>

namespace lookout::app {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// A whole string as one number (strtod's syntax); nullopt if anything is left over.
std::optional<double> parseNumber(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) return std::nullopt;
  return v;
}

// "" if text is x,y,z of three finite numbers, else why not (CLI11 adds the option's name).
std::string vec3Problem(const std::string& text, glm::dvec3* result) {
  std::array<double, 3> v{};
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    const bool last = i == 2;
    if (last != (comma == std::string::npos)) return "expected x,y,z, got '" + text + "'";
    const auto n = parseNumber(text.substr(start, last ? std::string::npos : comma - start));
    if (!n) return "expected x,y,z, got '" + text + "'";
    if (!std::isfinite(*n)) return "expected finite x,y,z, got '" + text + "'";
    v[i] = *n;
    start = comma + 1;
  }
  if (result) *result = {v[0], v[1], v[2]};
  return "";
}

CLI::Validator finiteNumberCheck() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto n = parseNumber(text);
        if (!n || !std::isfinite(*n)) return "expected a finite number, got '" + text + "'";
        return "";
      },
      "", "FINITE");
}

CLI::Validator nonNegativeCheck() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto n = parseNumber(text);
        if (!n || *n < 0 || *n > INT_MAX || *n != std::floor(*n))
          return "expected a whole number K >= 0 (0 = never), got '" + text + "'";
        return "";
      },
      "", "NONNEGATIVE");
}

// The footer every camera-taking subcommand shows under its options.
const char* const kCameraFooter =
    "Camera: moves (--yaw/--pitch/--roll/--forward/--strafe/--rise) may repeat and apply\n"
    "in the order given: --yaw 90 --pitch 30 is not --pitch 30 --yaw 90. A rotation\n"
    "premultiplies R with the article's matrix (\"Relative Rotation\"); a motion adds a row\n"
    "of R to the eye (\"Relative Motion\"). With no camera option the camera is the article's\n"
    "\"An Example\": eye -1,0,1, target -2,0,2, World Up 0,1,0, then --pitch 45. With any of\n"
    "--eye, --target, --world-up or a move, unspecified --eye/--target/--world-up keep those\n"
    "defaults and only the moves given apply (no implicit pitch). A file's camera options are\n"
    "in its own coordinates (--up, --handedness); given no --eye or --target, a file is seen\n"
    "from a view (--view, else from in front and above) and fitted.";

}  // namespace

glm::dvec3 parseVec3(const std::string& option, const std::string& text) {
  glm::dvec3 v(0.0);
  const std::string problem = vec3Problem(text, &v);
  if (!problem.empty()) throw CLI::ValidationError(option, problem);
  return v;
}

CLI::Validator vec3Check() {
  return CLI::Validator([](std::string& text) { return vec3Problem(text, nullptr); }, "", "VEC3");
}

void addCameraOptions(CLI::App& cmd, CameraArgs& args) {
  const char* const group = "Camera (see below)";
  args.eyeOption =
      cmd.add_option("--eye", args.eye, "the point of view, the article's POV (default -1,0,1)")
          ->type_name("x,y,z")
          ->check(vec3Check())
          ->group(group);
  args.targetOption = cmd.add_option("--target", args.target,
                                     "the point looked at: Out = normalize(target - eye) "
                                     "(default -2,0,2)")
                          ->type_name("x,y,z")
                          ->check(vec3Check())
                          ->group(group);
  args.worldUpOption =
      cmd.add_option("--world-up", args.worldUp,
                     "World Up Up_w (default: a file's up, --up; 0,1,0 for lookout's own scenes; "
                     "need not be unit). If it is parallel to Out, (0,0,1) then (1,0,0) is used, "
                     "and reported")
          ->type_name("x,y,z")
          ->check(vec3Check())
          ->group(group);

  static const char* const help[kMoveKinds] = {
      "yaw by D degrees about Up, R = Ry(D) R: positive turns left (Out toward -Right)",
      "pitch by D degrees about Right, R = Rx(D) R: positive looks up (Out toward Up)",
      "roll by D degrees about Out, R = Rz(D) R: positive turns Up toward Right",
      "move the eye N units along Out (eye += N Out); negative moves back",
      "move the eye N units along Right (eye += N Right); negative moves left",
      "move the eye N units along Up (eye += N Up); negative moves down",
  };
  for (int k = 0; k < kMoveKinds; ++k) {
    const bool rotation = isRotation(Move::Kind(k));
    // CLI11 2.1 lets a vector option swallow every following non-option argument ("--yaw 1 2"
    // would be two yaws); one value per occurrence keeps "in the order given" unambiguous.
    args.moveOptions[k] =
        cmd.add_option(std::string("--") + moveName(Move::Kind(k)), args.amounts[k], help[k])
            ->type_name(rotation ? "D" : "N")
            ->allow_extra_args(false)
            ->check(finiteNumberCheck())
            ->group(group);
  }
  cmd.add_option("--reorthonormalize-every", args.reorthonormalizeEvery,
                 "re-orthonormalize R after every K relative rotations, keeping Out's direction "
                 "(0 = never): the article's \"occasionally correct for round-off error\"")
      ->type_name("K")
      ->check(nonNegativeCheck())
      ->capture_default_str()
      ->group(group);

  const std::string prior = cmd.get_footer();
  cmd.footer(prior.empty() ? std::string(kCameraFooter) : prior + "\n\n" + kCameraFooter);
}

void addViewOption(CLI::App& cmd, CameraArgs& args) {
  args.viewOption =
      cmd.add_option(
             "--view", args.view,
             "Look from a standard view, fitted to the data (as --fit): top (down the up "
             "axis: a map, +x right, the file's forward axis up: north for a LAS), bottom, "
             "front (along forward, up up, +x right), back, left, right, or iso (from "
             "above the front-left). A file given no camera option is seen from in front and "
             "above (30 degrees up, 20 to the left). Moves apply after it")
          ->type_name(viewNames())
          ->check(CLI::IsMember({"top", "bottom", "front", "back", "left", "right", "iso"}))
          ->group("Camera (see below)");
  for (const char* name : {"--eye", "--target", "--camera", "--view-matrix"})
    if (CLI::Option* o = cmd.get_option_no_throw(name)) args.viewOption->excludes(o);
}

namespace {

// CLI11 keeps each option's values in order, and parse_order() lists the option once per value
// it took, across options: together they give the moves in command-line order.
std::vector<Move> movesInOrder(const CLI::App& cmd, const CameraArgs& args) {
  std::vector<Move> moves;
  std::array<std::size_t, kMoveKinds> next{};
  for (const CLI::Option* opt : cmd.parse_order()) {
    for (int k = 0; k < kMoveKinds; ++k) {
      if (opt != args.moveOptions[k]) continue;
      if (next[k] >= args.amounts[k].size())
        throw std::logic_error(std::string("camera options: more --") + moveName(Move::Kind(k)) +
                               " in the parse order than values");
      moves.push_back(moveFrom(Move::Kind(k), args.amounts[k][next[k]++]));
    }
  }
  for (int k = 0; k < kMoveKinds; ++k)
    if (next[k] != args.amounts[k].size())
      throw std::logic_error(std::string("camera options: --") + moveName(Move::Kind(k)) +
                             " values missing from the parse order");
  return moves;
}

bool given(const CLI::Option* opt) {
  return opt != nullptr && opt->count() > 0;
}

}  // namespace

CameraSetup buildCamera(const CLI::App& cmd, const CameraArgs& args) {
  CameraSetup s{};
  s.axes = args.axes;
  bool anyGiven = given(args.eyeOption) || given(args.targetOption) || given(args.worldUpOption);
  for (const CLI::Option* opt : args.moveOptions) anyGiven = anyGiven || given(opt);
  const bool lookAtGiven = given(args.eyeOption) || given(args.targetOption) || args.start;
  s.fitView = !args.view.empty() || (args.fileScene && !lookAtGiven);
  s.articleDefault = !anyGiven && !args.start && !s.fitView;

  // Given in the file's coordinates (as the article's defaults are read too); World Up's default
  // is the file's up, which is the world's +y.
  const auto world = [&](const glm::dvec3& v) { return scene::toWorld(args.axes, v); };
  s.eye = world(given(args.eyeOption) ? parseVec3("--eye", args.eye) : kArticleEye);
  s.target = world(given(args.targetOption) ? parseVec3("--target", args.target) : kArticleTarget);
  s.worldUp = given(args.worldUpOption) ? world(parseVec3("--world-up", args.worldUp))
                                        : glm::dvec3(0, 1, 0);
  if (args.reorthonormalizeEvery < 0)
    throw CLI::ValidationError(
        "--reorthonormalize-every",
        "expected K >= 0, got " + std::to_string(args.reorthonormalizeEvery));

  // A camera the math refuses came from these options: a usage error naming them.
  if (s.fitView && !lookAtGiven) {
    // The view's direction; the fit places the eye (scene/fit.h).
    const std::optional<glm::dmat4> R =
        args.view.empty() ? std::optional(defaultFileView()) : namedView(args.view);
    if (!R)
      throw UsageError("--view: expected " + std::string(viewNames()) + ", got '" + args.view +
                       "'");
    s.initial.R = *R;
    s.initial.eye = glm::dvec3(0.0);
    s.initial.worldUp = s.worldUp;
    s.eye = s.initial.eye;
    s.target = s.eye + out(s.initial.R);
  } else if (args.start) {
    s.initial = *args.start;
    s.eye = s.initial.eye;
    s.target = s.eye + out(s.initial.R);
    s.worldUp = s.initial.worldUp;
  } else {
    s.initial = asUsage("--eye/--target/--world-up",
                        [&] { return makeCamera(s.eye, s.target, s.worldUp); });
  }
  s.initial.reorthonormalizeEvery = args.reorthonormalizeEvery;
  s.moves = s.articleDefault ? std::vector<Move>{moveFrom(Move::Pitch, kArticlePitchDegrees)}
                             : movesInOrder(cmd, args);
  s.final = s.initial;
  for (const Move& m : s.moves)
    asUsage(std::string("--") + moveName(m.kind), [&] { applyMove(s.final, m); });
  // A finite eye far enough out (|eye| ~ 1e308) still overflows R T: refuse it here rather than
  // hand a non-finite Tr to the renderer.
  for (const Camera* c : {&s.initial, &s.final}) {
    const glm::dvec4 t = transformOf(*c) * glm::dvec4(0, 0, 0, 1);  // Tr's last column
    if (!(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z) && std::isfinite(t.w))) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "camera: eye (%.9g, %.9g, %.9g) is too far out: Tr overflows",
                    c->eye.x, c->eye.y, c->eye.z);
      throw UsageError(std::string("--eye/--forward/--strafe/--rise: ") + buf);
    }
  }
  return s;
}

}  // namespace lookout::app
