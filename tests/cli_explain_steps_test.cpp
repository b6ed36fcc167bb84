// `lookout explain` beyond the worked example (issue "Teaching", section 3): the camera after each
// move, the object test by hand (--sphere, --tolerance), the right-handed walk and the article's
// errata. Expected values are worked by hand from the article's camera, not by lookout's math.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace {

using lookout::test::CommandResult;
using lookout::test::runCommand;

using Json = nlohmann::json;
const double kS = 1.0 / std::sqrt(2.0);
const double kTol = 1e-12;

Json explainJson(const std::string& args) {
  const CommandResult r = runCommand("explain --json " + args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return Json::parse(r.out);
}

std::string explainText(const std::string& args) {
  const CommandResult r = runCommand("explain " + args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return r.out;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Column 4 of a 4x4 given as rows.
std::vector<double> lastColumn(const Json& rows) {
  return {rows[0][3].get<double>(), rows[1][3].get<double>(), rows[2][3].get<double>()};
}

void expectNear(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], kTol) << "[" << i << "]";
}

TEST(ExplainSteps, JsonHoldsTheCameraAfterEachMove) {
  // The article's pitch, then 2 forward: the eye reaches its verified point (-2, sqrt2, 2).
  // Tr's column is R'(-eye): after the pitch (0, 1, -1) as the article prints; after the
  // motion, R' rows (1/2, 1/sqrt2, -1/2) and (-1/2, 1/sqrt2, 1/2) dotted with (2, -sqrt2, -2)
  // give 1 - 1 + 1 = 1 and -1 - 1 - 1 = -3.
  const Json j = explainJson("--pitch 45 --forward 2");
  ASSERT_EQ(j["steps"].size(), 2u);
  const Json& pitch = j["steps"][0];
  const Json& forward = j["steps"][1];
  EXPECT_EQ(pitch["move"], "pitch +45°");
  expectNear(pitch["eye"].get<std::vector<double>>(), {-1, 0, 1});
  expectNear(lastColumn(pitch["Tr"]), {0, 1, -1});
  expectNear(lastColumn(pitch["T"]), {1, 0, -1});
  EXPECT_TRUE(pitch["check"]["ok"].get<bool>());
  expectNear(forward["eye"].get<std::vector<double>>(), {-2, std::sqrt(2.0), 2});
  expectNear(lastColumn(forward["T"]), {2, -std::sqrt(2.0), -2});
  expectNear(lastColumn(forward["Tr"]), {0, 1, -3});
  // A motion leaves R as it was.
  EXPECT_EQ(forward["R"], pitch["R"]);
}

TEST(ExplainSteps, TextPrintsEyeTTrAndTheCheckAfterEveryMove) {
  const std::string t = explainText("--yaw 10 --forward 1 --roll -5");
  EXPECT_EQ(count(t, "      check: "), 3) << t;
  EXPECT_EQ(count(t, "      eye = "), 3) << t;
  EXPECT_EQ(count(t, "      Tr = R' T ="), 3) << t;
  EXPECT_EQ(count(t, "=> a rotation matrix"), 4) << t;  // three moves and step 3
}

TEST(ExplainSphere, AStraddlingSphereIsKeptWhereItsCentreIsCulled) {
  // c - eye = (0, 0, 0.5); Out = (-1/2, 1/sqrt2, 1/2): d = 0.25, below t = 0.5 but above
  // t - r = -0.5.
  const Json j = explainJson("--sphere -1,0,1.5,1 --tolerance 0.5");
  EXPECT_NEAR(j["sphere_d"].get<double>(), 0.25, kTol);
  EXPECT_NEAR(j["sphere_limit"].get<double>(), -0.5, kTol);
  EXPECT_TRUE(j["sphere_kept"].get<bool>());
  EXPECT_FALSE(j["sphere_centre_kept"].get<bool>());
  const std::string t = explainText("--sphere -1,0,1.5,1 --tolerance 0.5");
  EXPECT_NE(t.find("=> kept: some of the sphere is beyond the plane"), std::string::npos) << t;
  EXPECT_NE(t.find("the centre as a point: d <= t => culled"), std::string::npos) << t;
}

TEST(ExplainSphere, ASphereWhollyBehindIsCulled) {
  // c - eye = (1, 0, -1): d = -1/2 - 1/2 = -1 <= 0 - 0.5.
  const Json j = explainJson("--sphere 0,0,0,0.5");
  EXPECT_NEAR(j["sphere_d"].get<double>(), -1, kTol);
  EXPECT_FALSE(j["sphere_kept"].get<bool>());
  EXPECT_NE(explainText("--sphere 0,0,0,0.5").find("culled: the whole sphere is behind"),
            std::string::npos);
}

TEST(ExplainSphere, ToleranceMovesThePointTestsPlane) {
  // The article's point is 2 ahead: kept at t = 1.5, culled at t = 2 (d > t, exactly).
  EXPECT_TRUE(explainJson("--tolerance 1.5")["kept"].get<bool>());
  EXPECT_FALSE(explainJson("--tolerance 2.5")["kept"].get<bool>());
  EXPECT_NE(explainText("--tolerance 2.5").find("in front, but not beyond t: culled"),
            std::string::npos);
}

TEST(ExplainSphere, BadValuesAreUsageErrors) {
  for (const char* args : {"--sphere 1,2,3", "--sphere 1,2,3,-1", "--sphere 1,2,3,x",
                           "--sphere 1,2,3,4,5", "--tolerance nan", "--tolerance x"}) {
    const CommandResult r = runCommand(std::string("explain ") + args);
    EXPECT_EQ(r.exitCode, 64) << args << ": " << r.err;
    // One line naming the option and the value.
    const std::string a = args;
    EXPECT_NE(r.err.find(a.substr(0, a.find(' '))), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(a.substr(a.find(' ') + 1)), std::string::npos) << r.err;
  }
}

TEST(ExplainRightHanded, TheArticlesPointLandsOnMinusZ) {
  const std::string t = explainText("--right-handed");
  // Right = Out x Up = (-1/sqrt2, 0, 1/sqrt2) x (0, 1, 0) = (-1/sqrt2, 0, -1/sqrt2).
  EXPECT_NE(t.find("Right = Out^ x Up^    = (-0.707107, 0.000000, -0.707107)"), std::string::npos)
      << t;
  EXPECT_NE(t.find("p_view = Tr p = (0.000000, 0.000000, -2.000000)"), std::string::npos) << t;
  EXPECT_EQ(count(t, "NOT a rotation matrix"), 0) << t;
  EXPECT_EQ(count(t, "det 1.000000 => a rotation matrix"), 1) << t;
}

TEST(ExplainRightHanded, AYawTurnsOutTheOtherWay) {
  // Looking down +z, Right is (1, 0, 0) left-handed (Up x Out) and (-1, 0, 0) right-handed
  // (Out x Up); yaw +30 turns Out toward -Right in both, so to x = -1/2 in one and +1/2 in the
  // other: a plain yaw already turns the other way in the world.
  const std::string plain = explainText("--right-handed --eye 0,0,0 --target 0,0,1 --yaw 30");
  EXPECT_NE(plain.find("Out:   (-0.500000, 0.000000, 0.866025) and (0.500000, 0.000000, 0.866025)"),
            std::string::npos)
      << plain;
  // A pitch, about the mirrored Right with the sine negated, turns Out up in both.
  const std::string pitch = explainText("--right-handed --eye 0,0,0 --target 0,0,1 --pitch 30");
  EXPECT_NE(pitch.find("Out:   (0.000000, 0.500000, 0.866025) and (0.000000, 0.500000, 0.866025)"),
            std::string::npos)
      << pitch;
  // Looking down +z, roll 90: Up becomes (1, 0, 0) both ways; then Right is (0, -1, 0)
  // left-handed (Up x Out) and (0, 1, 0) right-handed (Out x Up), so yaw +30 (toward -Right)
  // lifts Out to y = +1/2 in one and lowers it to -1/2 in the other.
  const std::string t = explainText("--right-handed --eye 0,0,0 --target 0,0,1 --roll 90 --yaw 30");
  EXPECT_NE(t.find("Up:    (1.000000, 0.000000, 0.000000) and (1.000000, 0.000000, 0.000000)"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("Out:   (0.000000, 0.500000, 0.866025) and (0.000000, -0.500000, 0.866025)"),
            std::string::npos)
      << t;
}

TEST(ExplainErrata, ListsEveryDepartureOnce) {
  const std::string t = explainText("--errata");
  for (const char* what :
       {"Right_x = Up_x Out_x - Up_x Out_x", "looking at (-2,0,1)", "printed as (2, sqrt(2), 2)",
        "T14, T24 and T34 must be the eye", "it is Out . Up_w", "moves the eye by -n Out",
        "phi in R_Xrot, theta in R_Yrot", "translation matrix Tr", "a dot product is one number",
        "looking to\n    the right is a negative yaw", "negating the sines gives R(-theta)",
        "rotAxis((1,0,0), a) = rotX(a)"})
    EXPECT_EQ(count(t, what), 1) << what << "\n" << t;
  // The sines' sign is the direction of a turn, not the handedness (rotAxis(x, a) == rotX(a)).
  EXPECT_EQ(count(t, "signs of the sines"), 0) << t;
  EXPECT_EQ(count(t, "(typo)"), 5) << t;
  EXPECT_EQ(count(t, "(sign)"), 2) << t;
  EXPECT_EQ(count(t, "(letters)"), 1) << t;
}

TEST(ExplainErrata, StandsAlone) {
  for (const char* args : {"--errata --json", "--errata --right-handed", "--errata --point 1,2,3",
                           "--json --right-handed"})
    EXPECT_EQ(runCommand(std::string("explain ") + args).exitCode, 64) << args;
}

}  // namespace
