// `lookout explain [camera] [--point x,y,z] [--json]`: the article's "An Example" worked step by
// step for any camera: the look-at ("Building a Rotation Matrix"), R, T, Tr, each relative move
// with its matrix ("Relative Rotation", "Relative Motion"), the check that R' is still a rotation
// matrix, the final Tr, and a point through Tr and the behind-camera test ("An Optimization").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/camera_options.h"
#include "app/commands.h"
#include "io/json_out.h"

namespace lookout::app {
namespace {

// The point the article verifies in "An Example" (it prints (2, √2, 2); its arithmetic, and the
// geometry, use (-2, √2, 2)).
const glm::dvec3 kArticlePoint{-2, std::sqrt(2.0), 2};
const double kCheckTolerance = 1e-9;

struct ExplainArgs {
  CameraArgs camera;
  std::string point;
  bool json = false;
  CLI::Option* pointOption = nullptr;
};

// Row i of M as e_i^T M (GLM's row-vector product), so nothing here reads GLM's column-major
// storage by hand.
glm::dvec4 rowOf(const glm::dmat4& M, int i) {
  glm::dvec4 e(0.0);
  e[i] = 1.0;
  return e * M;
}

// |v| without overflow or underflow in the sum of squares.
double norm(const glm::dvec3& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  return m == 0 ? 0.0 : m * glm::length(v / m);
}

glm::dvec3 requireFinite(const glm::dvec3& v, const char* what) {
  if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
    throw std::runtime_error(std::string("explain: ") + what + " overflows (not finite)");
  return v;
}

// ---- text ------------------------------------------------------------------------------------

// %.6f, enough to recognise 1/√2 = 0.707107; a negative that rounds to zero prints as 0. Very
// large values switch to %.9g rather than print hundreds of digits.
std::string fixed(double v) {
  char buf[64];
  if (std::abs(v) < 1e9)
    std::snprintf(buf, sizeof buf, "%.6f", v);
  else
    std::snprintf(buf, sizeof buf, "%.9g", v);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string vec(const glm::dvec3& v) {
  return "(" + fixed(v.x) + ", " + fixed(v.y) + ", " + fixed(v.z) + ")";
}

// Inputs as the user typed them: (-1, 0, 1).
std::string brief(const glm::dvec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
  return buf;
}

std::string small(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

void printMatrix(const std::string& name, const glm::dmat4& M, int indent = 3) {
  std::printf("%*s%s =\n", indent, "", name.c_str());
  for (int i = 0; i < 4; ++i) {
    const glm::dvec4 r = rowOf(M, i);
    std::printf("%*s[ %10s %10s %10s %10s ]\n", indent + 2, "", fixed(r.x).c_str(),
                fixed(r.y).c_str(), fixed(r.z).c_str(), fixed(r.w).c_str());
  }
}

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

void explainPoint(const CameraSetup& s, const glm::dvec3& p, bool articlePoint) {
  const Camera& c = s.final;
  const glm::dvec3 pView =
      requireFinite(glm::dvec3(transformOf(c) * glm::dvec4(p, 1.0)), "p_view = Tr p");
  const double d = signedDistance(p, c.eye, out(c.R));
  if (!std::isfinite(d)) throw std::runtime_error("explain: d = (p - eye) . Out overflows");
  std::printf("\n5. A point through Tr, and \"An Optimization\": is it behind the camera?\n");
  std::printf("   p      = %s\n", vec(p).c_str());
  std::printf("   p_view = Tr p = %s\n", vec(pView).c_str());
  std::printf("   d      = (p - eye) . Out = %s\n", fixed(d).c_str());
  std::printf("   => %s (kept iff d > 0)\n",
              pointInFront(p, c.eye, out(c.R)) ? "in front: kept" : "behind: culled");
  if (articlePoint)
    std::printf(
        "   note: the article prints this point as (2, √2, 2); its arithmetic uses "
        "(-2, √2, 2).\n");
  std::printf(
      "   note: in the article's (x - T14) R31 + (y - T24) R32 + (z - T34) R33, T14..T34 "
      "must be\n         the eye %s, i.e. minus T's last column.\n",
      vec(c.eye).c_str());
}

void explainText(const CameraSetup& s, const std::optional<glm::dvec3>& point, bool articlePoint) {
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
  if (point) explainPoint(s, *point, articlePoint);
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

void explainJson(const CameraSetup& s, const std::optional<glm::dvec3>& point) {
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
  const RotationCheck check = checkRotation(c.R, kCheckTolerance);
  j["check"] = {{"max_norm_error", jnum(check.maxNormError)},
                {"max_dot", jnum(check.maxDot)},
                {"det", jnum(check.det)},
                {"ok", check.ok},
                {"tolerance", jnum(kCheckTolerance)}};
  if (point) {
    j["point"] = jvec(*point);
    j["point_view"] = jvec(glm::dvec3(transformOf(c) * glm::dvec4(*point, 1.0)));
    j["d"] = jnum(signedDistance(*point, c.eye, out(c.R)));
    j["behind"] = !pointInFront(*point, c.eye, out(c.R));
  }
  // Built whole first: an error prints nothing half.
  std::printf("%s\n", io::jsonText(j, io::JsonLayout::Compact, io::JsonDigits::All17).c_str());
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
  cmd->add_flag(
      "--json", args->json,
      "print one JSON object instead of the walkthrough: out, up, right, R (3 rows of 3), "
      "T, Tr (4 rows of 4) are the camera after every move; lookat_* the same before "
      "the moves; fallback_axis, check, and with a point: point, point_view, d, behind");
  cmd->callback([cmd, args, &exitCode] {
    const CameraSetup s = buildCamera(*cmd, args->camera);
    std::optional<glm::dvec3> point;
    const bool articlePoint = args->pointOption->count() == 0 && s.articleDefault;
    if (args->pointOption->count() > 0) point = parseVec3("--point", args->point);
    if (articlePoint) point = kArticlePoint;
    if (args->json)
      explainJson(s, point);
    else
      explainText(s, point, articlePoint);
    exitCode = 0;
  });
}

}  // namespace lookout::app
