// `lookout explain`, run as a user would: the article's numbers in --json, the walkthrough in
// text, the camera options' order and defaults, and the exit codes (0 ok, 2 runtime error with one
// line on stderr, 64 usage error, the camera's math refusing the options included).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace {

using lookout::test::CommandResult;
using lookout::test::runCommand;

const double kS = 1.0 / std::sqrt(2.0);
const double kTol = 1e-12;

// ---- reading explain's JSON (nlohmann, keys in the order printed) ----------------------------

using Json = nlohmann::ordered_json;

// The value of the first "key" in document order, at any depth, or null if there is none.
const Json* find(const Json& j, const std::string& key) {
  if (!j.is_structured()) return nullptr;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (j.is_object() && it.key() == key) return &it.value();
    if (const Json* inner = find(it.value(), key)) return inner;
  }
  return nullptr;
}

// Parses the whole output: throws (and fails the test) unless it is one JSON document.
std::optional<Json> valueOf(const std::string& json, const std::string& key) {
  const Json j = Json::parse(json);
  const Json* v = find(j, key);
  return v ? std::optional<Json>(*v) : std::nullopt;
}

bool hasKey(const std::string& json, const std::string& key) {
  return valueOf(json, key).has_value();
}

void flatten(const Json& j, std::vector<double>& out) {
  if (j.is_number()) out.push_back(j.get<double>());
  if (j.is_array())
    for (const Json& v : j) flatten(v, out);
}

// The numbers in the value of "key" (a number, or arrays of them nested to any depth, in order),
// or nullopt if the key is missing. `null` gives no numbers.
std::optional<std::vector<double>> numbers(const std::string& json, const std::string& key) {
  const std::optional<Json> v = valueOf(json, key);
  if (!v) return std::nullopt;
  std::vector<double> out;
  flatten(*v, out);
  return out;
}

std::optional<bool> boolean(const std::string& json, const std::string& key) {
  const std::optional<Json> v = valueOf(json, key);
  if (!v || !v->is_boolean()) return std::nullopt;
  return v->get<bool>();
}

// The strings of an array of strings.
std::vector<std::string> strings(const std::string& json, const std::string& key) {
  const std::optional<Json> v = valueOf(json, key);
  if (!v || !v->is_array()) return {};
  return v->get<std::vector<std::string>>();
}

void expectNumbers(const std::string& json, const std::string& key, const std::vector<double>& want,
                   double tol = kTol) {
  const auto got = numbers(json, key);
  ASSERT_TRUE(got.has_value()) << "no \"" << key << "\" in " << json;
  ASSERT_EQ(got->size(), want.size()) << key;
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_NEAR((*got)[i], want[i], tol) << key << "[" << i << "]";
}

// The JSON explain prints for these arguments; fails the test unless it exits 0.
std::string explainJson(const std::string& args) {
  const CommandResult r = runCommand("explain --json " + args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return r.out;
}

int countLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// ---- the article's numbers -------------------------------------------------------------------

TEST(ExplainJson, ReproducesTheArticlesLookAt) {
  const std::string j = explainJson("");
  expectNumbers(j, "eye", {-1, 0, 1});
  expectNumbers(j, "target", {-2, 0, 2});
  expectNumbers(j, "world_up", {0, 1, 0});
  expectNumbers(j, "out_norm", {std::sqrt(2.0)});
  expectNumbers(j, "lookat_out", {-kS, 0, kS});
  expectNumbers(j, "lookat_up", {0, 1, 0});
  expectNumbers(j, "lookat_right", {kS, 0, kS});
  expectNumbers(j, "lookat_R", {kS, 0, kS, 0, 1, 0, -kS, 0, kS});
}

TEST(ExplainJson, ReproducesTheArticlesTAndTr) {
  const std::string j = explainJson("");
  expectNumbers(j, "lookat_T", {1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, -1, 0, 0, 0, 1});
  expectNumbers(j, "lookat_Tr",
                {kS, 0, kS, 0, 0, 1, 0, 0, -kS, 0, kS, -std::sqrt(2.0), 0, 0, 0, 1});
}

TEST(ExplainJson, ReproducesTheArticlesPitchUp45) {
  const std::string j = explainJson("");
  EXPECT_EQ(strings(j, "moves"), std::vector<std::string>{"pitch +45\u00b0"});
  expectNumbers(j, "R", {kS, 0, kS, 0.5, kS, -0.5, -0.5, kS, 0.5});
  expectNumbers(j, "Tr", {kS, 0, kS, 0, 0.5, kS, -0.5, 1, -0.5, kS, 0.5, -1, 0, 0, 0, 1});
  EXPECT_EQ(boolean(j, "ok"), true);
  expectNumbers(j, "det", {1.0});
}

TEST(ExplainJson, ReproducesTheArticlesVerifiedPoint) {
  const std::string j = explainJson("");
  expectNumbers(j, "point", {-2, std::sqrt(2.0), 2});
  expectNumbers(j, "point_view", {0, 0, 2});
  expectNumbers(j, "d", {2});
  EXPECT_EQ(boolean(j, "behind"), false);
}

TEST(ExplainJson, ArticlesCameraHasNoFallback) {
  const std::string j = explainJson("");
  const auto axis = numbers(j, "fallback_axis");
  ASSERT_TRUE(axis.has_value());
  EXPECT_TRUE(axis->empty());  // null
}

TEST(ExplainJson, IsOneLineWithoutNaNOrInf) {
  for (const char* args : {"", "--eye 0,0,0 --target 0,5,0", "--yaw 90 --roll 10 --forward -3"}) {
    const std::string j = explainJson(args);
    EXPECT_EQ(countLines(j), 1) << args;
    EXPECT_EQ(j.front(), '{');
    EXPECT_EQ(j.substr(j.size() - 2), "}\n");
    EXPECT_EQ(j.find("nan"), std::string::npos) << args;
    EXPECT_EQ(j.find("inf"), std::string::npos) << args;
  }
}

// ---- the text walkthrough --------------------------------------------------------------------

TEST(ExplainText, NamesOutUpAndRight) {
  const CommandResult r = runCommand("explain");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* word : {"Out", "Up_w", "Up", "Right", "R_Xrot", "Tr", "R'"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
}

TEST(ExplainText, PrintsOneOverRootTwo) {
  const CommandResult r = runCommand("explain");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("0.707107"), std::string::npos);
  EXPECT_NE(r.out.find("(0.000000, 0.000000, 2.000000)"), std::string::npos);  // the point
  EXPECT_EQ(r.out.find("-0.000000"), std::string::npos);                       // no "-0"
}

TEST(ExplainText, NotesTheArticlesTypos) {
  const CommandResult r = runCommand("explain");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("(-2,0,1)"), std::string::npos);
  EXPECT_NE(r.out.find("(2, \u221a2, 2)"), std::string::npos);
}

TEST(ExplainText, ReportsTheFallback) {
  const CommandResult r = runCommand("explain --eye 0,0,0 --target 0,5,0");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("fallback"), std::string::npos);
}

// ---- errors and exit codes -------------------------------------------------------------------

TEST(ExplainErrors, EyeEqualsTargetIsAUsageErrorInOneLine) {
  const CommandResult r = runCommand("explain --eye 0,0,0 --target 0,0,0");
  EXPECT_EQ(r.exitCode, 64);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(countLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("eye (0, 0, 0)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("target"), std::string::npos) << r.err;
}

TEST(ExplainErrors, ShortVectorIsAUsageErrorNamingTheOption) {
  const CommandResult r = runCommand("explain --eye 1,2");
  EXPECT_EQ(r.exitCode, 64);
  EXPECT_NE(r.err.find("--eye: expected x,y,z, got '1,2'"), std::string::npos) << r.err;
}

TEST(ExplainErrors, NonFiniteVectorIsAUsageError) {
  const CommandResult r = runCommand("explain --target inf,0,0");
  EXPECT_EQ(r.exitCode, 64);
  EXPECT_NE(r.err.find("--target"), std::string::npos) << r.err;
}

TEST(ExplainErrors, NonFiniteAngleIsAUsageError) {
  const CommandResult r = runCommand("explain --pitch nan");
  EXPECT_EQ(r.exitCode, 64);
  EXPECT_NE(r.err.find("--pitch"), std::string::npos) << r.err;
}

TEST(ExplainErrors, ZeroWorldUpIsAUsageError) {
  const CommandResult r = runCommand("explain --world-up 0,0,0");
  EXPECT_EQ(r.exitCode, 64);
  EXPECT_EQ(countLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("world up"), std::string::npos) << r.err;
}

TEST(ExplainErrors, OverflowingMoveIsAUsageErrorInOneLine) {
  const CommandResult r = runCommand("explain --forward 1e308 --forward 1e308");
  EXPECT_EQ(r.exitCode, 64);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(countLines(r.err), 1) << r.err;
}

TEST(ExplainErrors, EachMoveTakesOneValue) {
  // CLI11 2.1 would otherwise read "--yaw 1 2" as two yaws.
  EXPECT_EQ(runCommand("explain --yaw 1 2").exitCode, 64);
}

TEST(ExplainErrors, NegativeReorthonormalizeEveryIsAUsageError) {
  EXPECT_EQ(runCommand("explain --reorthonormalize-every -1").exitCode, 64);
}

TEST(ExplainHelp, Exits0AndTeachesTheSenses) {
  const CommandResult r = runCommand("explain --help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* text : {"--pitch", "looks up", "turns left", "Up toward Right", "degrees",
                           "in the order given", "-1,0,1"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
}

// ---- the camera options ----------------------------------------------------------------------

TEST(CameraOptions, MovesApplyInTheOrderGiven) {
  const auto a = numbers(explainJson("--yaw 90 --pitch 30"), "out");
  const auto b = numbers(explainJson("--pitch 30 --yaw 90"), "out");
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->size(), 3u);
  ASSERT_EQ(b->size(), 3u);
  double diff = 0;
  for (int i = 0; i < 3; ++i) diff += std::abs((*a)[i] - (*b)[i]);
  EXPECT_GT(diff, 0.1);
  EXPECT_EQ(strings(explainJson("--yaw 90 --pitch 30"), "moves"),
            (std::vector<std::string>{"yaw +90\u00b0", "pitch +30\u00b0"}));
}

TEST(CameraOptions, MovesAreInterleavedAcrossKinds) {
  EXPECT_EQ(strings(explainJson("--pitch 1 --forward 2 --pitch -3 --roll 4 --forward 5"), "moves"),
            (std::vector<std::string>{"pitch +1\u00b0", "forward +2", "pitch -3\u00b0",
                                      "roll +4\u00b0", "forward +5"}));
}

TEST(CameraOptions, RepeatedYawsAddUp) {
  const auto twice = numbers(explainJson("--yaw 10 --yaw 20"), "R");
  const auto once = numbers(explainJson("--yaw 30"), "R");
  ASSERT_TRUE(twice && once);
  ASSERT_EQ(twice->size(), 9u);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR((*twice)[i], (*once)[i], kTol);
}

TEST(CameraOptions, PositivePitchLooksUp) {
  expectNumbers(explainJson("--eye 0,0,0 --target 0,0,1 --pitch 30"), "out",
                {0, 0.5, std::sqrt(3.0) / 2});
}

TEST(CameraOptions, AnyCameraOptionDropsTheImplicitPitch) {
  const std::string j = explainJson("--eye -1,0,1");
  EXPECT_TRUE(strings(j, "moves").empty());
  EXPECT_EQ(boolean(j, "article_camera"), false);
  expectNumbers(j, "target", {-2, 0, 2});  // unspecified target keeps the article's
  expectNumbers(j, "R", {kS, 0, kS, 0, 1, 0, -kS, 0, kS});
}

TEST(CameraOptions, NoDefaultPointUnlessTheCameraIsTheArticles) {
  const std::string j = explainJson("--eye 0,0,0 --target 0,0,1");
  EXPECT_FALSE(hasKey(j, "point"));
  EXPECT_FALSE(hasKey(j, "behind"));
}

TEST(CameraOptions, LookingStraightUpReportsFallbackAxisZ) {
  const std::string j = explainJson("--eye 0,0,0 --target 0,5,0");
  expectNumbers(j, "fallback_axis", {0, 0, 1});
  expectNumbers(j, "lookat_out", {0, 1, 0});
  EXPECT_EQ(boolean(j, "ok"), true);
}

// ---- the point and the behind-camera test ----------------------------------------------------

TEST(ExplainPoint, PointBehindTheCameraIsBehind) {
  const std::string j = explainJson("--eye 0,0,0 --target 0,0,1 --point 0,0,-5");
  EXPECT_EQ(boolean(j, "behind"), true);
  expectNumbers(j, "d", {-5});
  expectNumbers(j, "point_view", {0, 0, -5});
}

TEST(ExplainPoint, PointOnThePlaneIsBehind) {
  // Kept iff d > 0: d == 0 is culled.
  const std::string j = explainJson("--eye 0,0,0 --target 0,0,1 --point 3,-2,0");
  expectNumbers(j, "d", {0});
  EXPECT_EQ(boolean(j, "behind"), true);
}

TEST(ExplainPoint, PointInFrontIsNotBehind) {
  const std::string j = explainJson("--eye 0,0,0 --target 0,0,1 --point 1,1,0.001");
  EXPECT_EQ(boolean(j, "behind"), false);
}

TEST(ExplainPoint, ExplicitPointWithTheArticlesCamera) {
  // The eye itself plus 2 Out after the pitch: the verified point again, given by hand.
  const std::string j = explainJson("--point -2,1.4142135623730951,2");
  expectNumbers(j, "point_view", {0, 0, 2});
}

TEST(ExplainPoint, BadPointIsAUsageError) {
  const CommandResult r = runCommand("explain --point 1,2,x");
  EXPECT_EQ(r.exitCode, 64);
  EXPECT_NE(r.err.find("--point"), std::string::npos) << r.err;
}

}  // namespace
