// `lookout explain [camera] [--point x,y,z] [--sphere x,y,z,r] [--tolerance t] [--json]`: the
// article's "An Example" worked step by step for any camera: the look-at ("Building a Rotation
// Matrix"), R, T, Tr, each relative move with its matrix and the camera after it ("Relative
// Rotation", "Relative Motion"), the check that R' is still a rotation matrix, the final Tr, and a
// point (and a sphere) through the behind-camera test ("An Optimization"). --right-handed and
// --errata are in explain_right_handed.cpp and explain_errata.cpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/cli/camera_options.h"
#include "app/cli/commands.h"
#include "app/explain/explain_errata.h"
#include "app/explain/explain_print.h"
#include "app/explain/explain_right_handed.h"
#include "app/explain/explain_sphere.h"
#include "io/json_out.h"

namespace lookout::app {
namespace {

// The point the article verifies in "An Example" (it prints (2, √2, 2); its arithmetic, and the
// geometry, use (-2, √2, 2)).
const glm::dvec3 kArticlePoint{-2, std::sqrt(2.0), 2};
struct ExplainArgs {
  CameraArgs camera;
  std::string point, sphere;
  double tolerance = 0;
  bool json = false, rightHanded = false, errata = false;
  CLI::Option* pointOption = nullptr;
  CLI::Option* sphereOption = nullptr;
};

glm::dvec3 requireFinite(const glm::dvec3& v, const char* what) {
  if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
    throw std::runtime_error(std::string("explain: ") + what + " overflows (not finite)");
  return v;
}

// ---- text ------------------------------------------------------------------------------------

void explainLookAt(const CameraSetup& s) {
  const Camera& c = s.initial;
  const glm::dvec3 los = s.target - s.eye;
  std::printf("\n1. Building a Rotation Matrix (left-handed; rows of R are Right, Up, Out)\n");
  std::printf("   Out   = target - eye  = %s\n", vec(los).c_str());
  std::printf("   |Out| = %s\n", fixed(norm(los)).c_str());
  std::printf("   Out^  = Out / |Out|   = %s   row 3 of R\n", vec(out(c.R)).c_str());

  const glm::dvec3 givenUp = s.worldUp / norm(s.worldUp);
  std::printf("   Up_w  = %s", vec(s.worldUp).c_str());
  if (std::abs(norm(s.worldUp) - 1.0) > 1e-15) std::printf(", normalized %s", vec(givenUp).c_str());
  std::printf("\n");
  glm::dvec3 upW = givenUp;
  if (c.fallbackAxis) {
    // "If the magnitude of Up is 0 or close to 0 ... use a different vector for Up_w".
    const double sine = norm(givenUp - glm::dot(givenUp, out(c.R)) * out(c.R));
    std::printf("   World Up is parallel to Out: |Up_w - (Up_w.Out^) Out^| = %s < %s.\n",
                small(sine).c_str(), small(kDegenerateUpEpsilon).c_str());
    upW = *c.fallbackAxis;
    std::printf("   fallback: Up_w = %s, the article's \"unit vector on another axis\"%s\n",
                vec(upW).c_str(),
                upW == glm::dvec3(1, 0, 0) ? " ((0,0,1) is parallel to Out too)" : "");
  }
  const double d = glm::dot(out(c.R), upW);
  const glm::dvec3 upRaw = upW - d * out(c.R);
  std::printf("   d     = Out^ . Up_w   = %s\n", fixed(d).c_str());
  std::printf("   Up    = Up_w - d Out^ = %s, |Up| = %s\n", vec(upRaw).c_str(),
              fixed(norm(upRaw)).c_str());
  std::printf("   Up^   = Up / |Up|     = %s   row 2 of R\n", vec(up(c.R)).c_str());
  std::printf("   Right = Up^ x Out^    = %s   row 1 of R\n", vec(right(c.R)).c_str());
  const bool articleLookAt = s.eye == kArticleEye && s.target == kArticleTarget;
  if (articleLookAt)
    std::printf(
        "   note: the article's component lines for Right mix indices (Up_x Out_x - Up_x Out_x);\n"
        "         Right = (Up_y Out_z - Up_z Out_y, Up_z Out_x - Up_x Out_z, Up_x Out_y - Up_y "
        "Out_x).\n");
  printMatrix("R", c.R);
  printMatrix("T (translates by -eye)", translation(-s.eye));
  printMatrix("Tr = R T", transformOf(c));
  if (articleLookAt)
    std::printf(
        "   note: the article then says \"looking at (-2,0,1)\"; the target is (-2,0,2).\n");
}

void explainMoves(const CameraSetup& s) {
  std::printf("\n2. Relative moves, in the order given\n");
  if (s.moves.empty()) std::printf("   (none)\n");
  Camera c = s.initial;
  int step = 0;
  for (const Move& m : s.moves) {
    ++step;
    const std::string what = describe(m);
    if (isRotation(m.kind)) {
      static const char* const names[] = {"R_Yrot", "R_Xrot", "R_Zrot"};
      static const char* const about[] = {"Up", "Right", "Out"};
      const double a = m.amount;
      const glm::dmat4 Rrot = m.kind == Move::Yaw     ? rotY(a)
                              : m.kind == Move::Pitch ? rotX(a)
                                                      : rotZ(a);
      const std::string name =
          std::string(names[m.kind]) + "(" + what.substr(what.find(' ') + 1) + ")";
      std::printf("   %d. %s: rotate about %s, R' = %s R\n", step, what.c_str(), about[m.kind],
                  name.c_str());
      printMatrix(name, Rrot, 6);
      applyMove(c, m);
      printMatrix("R'", c.R, 6);
      if (c.reorthonormalizeEvery > 0 && c.rotationsSinceRepair == 0)
        std::printf(
            "      re-orthonormalized (--reorthonormalize-every %d), keeping Out's direction\n",
            c.reorthonormalizeEvery);
    } else {
      static const char* const rows[] = {"Out", "Right", "Up"};
      const char* row = rows[m.kind - Move::Forward];
      applyMove(c, m);
      std::printf("   %d. %s: eye += %s %s = %s (R unchanged; only T changes)\n", step,
                  what.c_str(), fixed(m.amount).c_str(), row, vec(c.eye).c_str());
    }
    printCameraState(c.R, c.eye, 6);
  }
}

void explainCheck(const CameraSetup& s) {
  const glm::dmat4& R = s.final.R;
  const RotationCheck check = checkRotation(R, kCheckTolerance);
  std::printf("\n3. Is R' a rotation matrix? (Graphics Gems properties 1 and 2, and det = 1)\n");
  printMatrix("R' R'^T", R * glm::transpose(R));
  std::printf("   max | |row or column|^2 - 1 |    = %s\n", small(check.maxNormError).c_str());
  std::printf("   max |dot of two rows or columns| = %s\n", small(check.maxDot).c_str());
  std::printf("   det R'                           = %s\n", fixed(check.det).c_str());
  std::printf("   => %s (tolerance %s)\n", check.ok ? "a rotation matrix" : "NOT a rotation matrix",
              small(kCheckTolerance).c_str());

  std::printf("\n4. The final transform\n");
  std::printf("   eye = %s\n", vec(s.final.eye).c_str());
  printMatrix("T (translates by -eye)", translation(-s.final.eye));
  printMatrix("Tr = R' T", transformOf(s.final));
}

void explainPoint(const CameraSetup& s, const glm::dvec3& p, bool articlePoint, double t) {
  const Camera& c = s.final;
  const glm::dvec3 pView =
      requireFinite(glm::dvec3(transformOf(c) * glm::dvec4(p, 1.0)), "p_view = Tr p");
  const double d = signedDistance(p, c.eye, out(c.R));
  if (!std::isfinite(d)) throw std::runtime_error("explain: d = (p - eye) . Out overflows");
  std::printf("\n5. A point through Tr, and \"An Optimization\": is it behind the camera?\n");
  std::printf("   p      = %s\n", vec(p).c_str());
  std::printf("   p_view = Tr p = %s\n", vec(pView).c_str());
  std::printf("   d      = (p - eye) . Out = %s\n", fixed(d).c_str());
  const char* verdict = pointInFront(p, c.eye, out(c.R), t) ? "in front: kept"
                        : d > 0                             ? "in front, but not beyond t: culled"
                                                            : "behind: culled";
  std::printf("   => %s (kept iff d > %s)\n", verdict, t == 0 ? "0" : fixed(t).c_str());
  if (articlePoint)
    std::printf(
        "   note: the article prints this point as (2, √2, 2); its arithmetic uses "
        "(-2, √2, 2).\n");
  std::printf(
      "   note: in the article's (x - T14) R31 + (y - T24) R32 + (z - T34) R33, T14..T34 "
      "must be\n         the eye %s, i.e. minus T's last column.\n",
      vec(c.eye).c_str());
}

// What explain was asked for beyond the camera.
struct ExplainInputs {
  std::optional<glm::dvec3> point;
  bool articlePoint = false;  // the article's verified point, by default
  std::optional<glm::dvec4> sphere;
  double tolerance = 0;
};

void explainText(const CameraSetup& s, const ExplainInputs& in) {
  std::printf("lookout explain: the article's \"An Example\", step by step\n");
  std::printf("(D. Gruber, \"The Mathematics of the 3D Rotation Matrix\", 2000)\n\n");
  std::printf("camera: eye %s, target %s, World Up %s\n", brief(s.eye).c_str(),
              brief(s.target).c_str(), brief(s.worldUp).c_str());
  std::string moves;
  for (const Move& m : s.moves) moves += (moves.empty() ? "" : ", ") + describe(m);
  std::printf("moves:  %s%s\n", moves.empty() ? "(none)" : moves.c_str(),
              s.articleDefault ? "   (the article's camera: no camera option given)" : "");
  explainLookAt(s);
  explainMoves(s);
  explainCheck(s);
  if (in.point) explainPoint(s, *in.point, in.articlePoint, in.tolerance);
  if (in.sphere) explainSphere(s.final, *in.sphere, in.tolerance, in.point ? 6 : 5);
  std::printf("\nEvery place lookout reads the article otherwise: lookout explain --errata\n");
}

// ---- JSON ------------------------------------------------------------------------------------

// Every number of the document: finite (an overflow is an error, not a null) and never -0.
double jnum(double v) {
  if (!std::isfinite(v)) throw std::runtime_error("explain: a value is not finite (overflow)");
  return v == 0 ? 0.0 : v;
}

io::Json jvec(const glm::dvec3& v) {
  return io::Json::array({jnum(v.x), jnum(v.y), jnum(v.z)});
}

io::Json jrows3(const glm::dmat4& R) {
  return io::Json::array({jvec(right(R)), jvec(up(R)), jvec(out(R))});
}

io::Json jrows4(const glm::dmat4& M) {
  io::Json rows = io::Json::array();
  for (int i = 0; i < 4; ++i) {
    const glm::dvec4 r = rowOf(M, i);
    rows.push_back(io::Json::array({jnum(r.x), jnum(r.y), jnum(r.z), jnum(r.w)}));
  }
  return rows;
}

io::Json jcheck(const glm::dmat4& R) {
  const RotationCheck check = checkRotation(R, kCheckTolerance);
  return {{"max_norm_error", jnum(check.maxNormError)},
          {"max_dot", jnum(check.maxDot)},
          {"det", jnum(check.det)},
          {"ok", check.ok},
          {"tolerance", jnum(kCheckTolerance)}};
}

// The camera after each move, as the text prints it.
io::Json jsteps(const CameraSetup& s) {
  io::Json steps = io::Json::array();
  Camera c = s.initial;
  for (const Move& m : s.moves) {
    applyMove(c, m);
    steps.push_back({{"move", describe(m)},
                     {"eye", jvec(c.eye)},
                     {"R", jrows3(c.R)},
                     {"T", jrows4(translation(-c.eye))},
                     {"Tr", jrows4(transformOf(c))},
                     {"check", jcheck(c.R)}});
  }
  return steps;
}

void explainJson(const CameraSetup& s, const ExplainInputs& in) {
  const std::optional<glm::dvec3>& point = in.point;
  const Camera& c0 = s.initial;
  const Camera& c = s.final;
  const glm::dvec3 los = s.target - s.eye;
  const glm::dvec3 upW = c0.fallbackAxis ? *c0.fallbackAxis : s.worldUp / norm(s.worldUp);
  io::Json j = io::Json::object();
  j["eye"] = jvec(s.eye);
  j["target"] = jvec(s.target);
  j["world_up"] = jvec(s.worldUp);
  j["article_camera"] = s.articleDefault;
  j["fallback_axis"] = c0.fallbackAxis ? jvec(*c0.fallbackAxis) : io::Json(nullptr);
  // The look-at, as the article works it ("Building a Rotation Matrix").
  j["out_unnormalized"] = jvec(los);
  j["out_norm"] = jnum(norm(los));
  j["d_world_up"] = jnum(glm::dot(out(c0.R), upW));
  j["lookat_out"] = jvec(out(c0.R));
  j["lookat_up"] = jvec(up(c0.R));
  j["lookat_right"] = jvec(right(c0.R));
  j["lookat_R"] = jrows3(c0.R);
  j["lookat_T"] = jrows4(translation(-s.eye));
  j["lookat_Tr"] = jrows4(transformOf(c0));
  // After the relative moves (the article's R' and final Tr).
  io::Json moves = io::Json::array();
  for (const Move& m : s.moves) moves.push_back(describe(m));
  j["moves"] = moves;
  j["eye_final"] = jvec(c.eye);
  j["out"] = jvec(out(c.R));
  j["up"] = jvec(up(c.R));
  j["right"] = jvec(right(c.R));
  j["R"] = jrows3(c.R);
  j["T"] = jrows4(translation(-c.eye));
  j["Tr"] = jrows4(transformOf(c));
  j["check"] = jcheck(c.R);
  j["t"] = jnum(in.tolerance);
  if (point) {
    j["point"] = jvec(*point);
    j["point_view"] = jvec(glm::dvec3(transformOf(c) * glm::dvec4(*point, 1.0)));
    j["d"] = jnum(signedDistance(*point, c.eye, out(c.R)));
    j["behind"] = !pointInFront(*point, c.eye, out(c.R));
    j["kept"] = pointInFront(*point, c.eye, out(c.R), in.tolerance);
  }
  if (in.sphere) {
    const glm::dvec3 centre(*in.sphere);
    j["sphere"] =
        io::Json::array({jnum(centre.x), jnum(centre.y), jnum(centre.z), jnum(in.sphere->w)});
    j["sphere_d"] = jnum(signedDistance(centre, c.eye, out(c.R)));
    j["sphere_limit"] = jnum(in.tolerance - in.sphere->w);
    j["sphere_kept"] = sphereInFront(centre, in.sphere->w, c.eye, out(c.R), in.tolerance);
    j["sphere_centre_kept"] = pointInFront(centre, c.eye, out(c.R), in.tolerance);
  }
  // Last, so the final camera's keys come first in the document.
  j["steps"] = jsteps(s);
  // Built whole first: an error prints nothing half.
  std::printf("%s\n", io::jsonText(j, io::JsonLayout::Compact, io::JsonDigits::All17).c_str());
}

// "x,y,z,r": four finite numbers, r >= 0. Throws CLI::ValidationError (a usage error).
glm::dvec4 parseSphere(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return CLI::ValidationError("--sphere", "'" + text + "' " + why);
  };
  if (std::count(text.begin(), text.end(), ',') != 3) throw bad("is not x,y,z,r");
  const size_t last = text.rfind(',');
  const glm::dvec3 c = parseVec3("--sphere", text.substr(0, last));
  double r = 0;
  try {
    size_t used = 0;
    r = std::stod(text.substr(last + 1), &used);
    if (used != text.size() - last - 1) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw bad("has no number r after the centre");
  }
  if (!std::isfinite(r) || r < 0) throw bad("needs a finite radius r >= 0");
  return glm::dvec4(c, r);
}

CLI::Validator finiteCheck() {
  return CLI::Validator(
      [](std::string& text) {
        try {
          if (std::isfinite(std::stod(text))) return std::string();
        } catch (const std::exception&) {
        }
        return "'" + text + "' is not a finite number";
      },
      "finite");
}

}  // namespace

void addExplainCommand(CLI::App& app, int& exitCode) {
  // The options write into this storage during parse; the callback keeps it alive with the app.
  auto args = std::make_shared<ExplainArgs>();
  CLI::App* cmd = app.add_subcommand(
      "explain",
      "the article's worked example, step by step: look-at, R, T, Tr, each relative move with "
      "its matrix, the rotation check, and a point through Tr");
  addCameraOptions(*cmd, args->camera);
  args->pointOption = cmd->add_option("--point", args->point,
                                      "a point to send through the final Tr and test against "
                                      "the camera plane (default with the article's camera: "
                                      "its verified point -2,sqrt(2),2)")
                          ->type_name("x,y,z")
                          ->check(vec3Check());
  args->sphereOption =
      cmd->add_option("--sphere", args->sphere,
                      "an object's bounding sphere (centre and radius r >= 0), tested as the "
                      "article tests objects: kept iff (c - eye).Out > t - r, with the point "
                      "test on its centre beside it")
          ->type_name("x,y,z,r");
  cmd->add_option("--tolerance", args->tolerance,
                  "t in the tests: a point is kept iff d > t, a sphere iff d > t - r (default 0, "
                  "the article's plane through the eye)")
      ->type_name("T")
      ->check(finiteCheck());
  cmd->add_flag("--right-handed", args->rightHanded,
                "the same camera and moves with right-handed matrices: Right = Out x Up, rows "
                "Right, Up, Back = -Out, the sines negated (docs/conventions.md)");
  auto* errata = cmd->add_flag("--errata", args->errata,
                               "list every place where lookout reads the article otherwise than "
                               "it is printed (typos, the motion's sign, the letters) and stop");
  cmd->add_flag(
         "--json", args->json,
         "print one JSON object instead of the walkthrough: out, up, right, R (3 rows of 3), "
         "T, Tr (4 rows of 4) are the camera after every move; lookat_* the same before "
         "the moves; fallback_axis, check, t (--tolerance); with a "
         "point: point, point_view, d, behind, kept; with a sphere: sphere, sphere_d, "
         "sphere_limit, sphere_kept, sphere_centre_kept; last, steps: the camera after each move")
      ->excludes("--right-handed");
  errata->excludes("--json")->excludes("--right-handed")->excludes(args->pointOption);
  errata->excludes(args->sphereOption);
  cmd->callback([cmd, args, &exitCode] {
    exitCode = 0;
    if (args->errata) return printErrata();
    const CameraSetup s = buildCamera(*cmd, args->camera);
    ExplainInputs in;
    in.articlePoint = args->pointOption->count() == 0 && s.articleDefault;
    if (args->pointOption->count() > 0) in.point = parseVec3("--point", args->point);
    if (in.articlePoint) in.point = kArticlePoint;
    if (args->sphereOption->count() > 0) in.sphere = parseSphere(args->sphere);
    in.tolerance = args->tolerance;
    if (args->rightHanded)
      explainRightHanded(s, in.point);
    else if (args->json)
      explainJson(s, in);
    else
      explainText(s, in);
  });
}

}  // namespace lookout::app
