// The camera path format (scene/camera_path.h): what each command means, and one test per error.
#include "scene/camera_path.h"
#include "support/errors.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lookout::test {
namespace {

using scene::CameraPathError;
using scene::parseCameraPath;

// The message of the error parsing `text` throws ("" if it parses).
std::string errorOf(const std::string& text) {
  return test::errorOf<CameraPathError>([&] { parseCameraPath(text, "walk.path"); });
}

TEST(CameraPath, ParsesEveryCommandWithItsLine) {
  const auto steps = parseCameraPath(
      "# a walk\n"
      "lookat 0,0,-5 0,0,0\n"
      "\n"
      "yaw 2\npitch -1.5\nroll 3  # trailing comment\n"
      "forward 0.5\nstrafe -1\nrise 1e-1\n",
      "walk.path");
  ASSERT_EQ(steps.size(), 7u);
  EXPECT_TRUE(steps[0].lookAt);
  EXPECT_EQ(steps[0].eye, glm::dvec3(0, 0, -5));
  EXPECT_EQ(steps[0].target, glm::dvec3(0, 0, 0));
  EXPECT_EQ(steps[0].line, 2u);
  const Move::Kind kinds[] = {Move::Yaw,     Move::Pitch,  Move::Roll,
                              Move::Forward, Move::Strafe, Move::Rise};
  const double amounts[] = {2, -1.5, 3, 0.5, -1, 0.1};
  for (int i = 0; i < 6; ++i) {
    EXPECT_FALSE(steps[i + 1].lookAt);
    EXPECT_EQ(steps[i + 1].move.kind, kinds[i]);
    EXPECT_EQ(steps[i + 1].move.given, amounts[i]);
    // Degrees become radians at the parse, the CLI edge; units stay units.
    EXPECT_EQ(steps[i + 1].move.amount, i < 3 ? glm::radians(amounts[i]) : amounts[i]);
    EXPECT_EQ(steps[i + 1].frames, 1u);
    EXPECT_EQ(steps[i + 1].line, size_t(i + 4));
  }
  EXPECT_EQ(scene::frameCount(steps), 7u);
}

TEST(CameraPath, FramesRepeatsThePreviousCommandNMoreTimes) {
  const auto steps = parseCameraPath("yaw 2\nframes 9\nforward 1\nframes 3\nframes 2\n", "p");
  ASSERT_EQ(steps.size(), 5u);
  EXPECT_EQ(steps[1].move.kind, Move::Yaw);
  EXPECT_EQ(steps[1].move.given, 2);
  EXPECT_EQ(steps[1].frames, 9u);
  EXPECT_EQ(steps[1].line, 2u);
  EXPECT_EQ(steps[4].move.kind, Move::Forward);
  EXPECT_EQ(steps[4].frames, 2u);
  EXPECT_EQ(scene::frameCount(steps), 1u + 9 + 1 + 3 + 2);
}

TEST(CameraPath, AcceptsCrlfTabsBomAndSpacesAroundCommas) {
  const auto steps = parseCameraPath("\xEF\xBB\xBFlookat\t1, 2 ,3   4,5, 6\r\nyaw\t-0\r\n", "p");
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].eye, glm::dvec3(1, 2, 3));
  EXPECT_EQ(steps[0].target, glm::dvec3(4, 5, 6));
  EXPECT_EQ(steps[1].move.kind, Move::Yaw);
}

TEST(CameraPath, LastLineNeedsNoNewline) {
  EXPECT_EQ(parseCameraPath("yaw 1\nrise 2", "p").size(), 2u);
}

TEST(CameraPath, UnknownCommandNamesFileAndLine) {
  const std::string e = errorOf("yaw 1\n\njump 3\n");
  EXPECT_EQ(e.rfind("walk.path:3: ", 0), 0u) << e;
  EXPECT_NE(e.find("jump"), std::string::npos) << e;
}

TEST(CameraPath, WrongArgumentCountIsAnError) {
  EXPECT_EQ(errorOf("yaw\n").rfind("walk.path:1: yaw: expected 1 argument", 0), 0u);
  EXPECT_EQ(errorOf("yaw 1 2\n").rfind("walk.path:1: yaw: expected 1 argument", 0), 0u);
  EXPECT_EQ(errorOf("lookat 0,0,0\n").rfind("walk.path:1: lookat: expected 2 arguments", 0), 0u);
  EXPECT_EQ(errorOf("yaw 1\nframes\n").rfind("walk.path:2: frames: expected 1 argument", 0), 0u);
}

TEST(CameraPath, BadNumbersAreErrors) {
  EXPECT_NE(errorOf("forward 1x\n").find("walk.path:1: forward: distance '1x' is not a number"),
            std::string::npos);
  EXPECT_NE(errorOf("yaw 1,2\n").find("is not a number"), std::string::npos);
  EXPECT_NE(errorOf("lookat 0,0 1,1,1\n").find("expected x,y,z"), std::string::npos);
  EXPECT_NE(errorOf("lookat 0,0,0,0 1,1,1\n").find("expected x,y,z"), std::string::npos);
  EXPECT_NE(errorOf("lookat 0,,0 1,1,1\n").find("is not a number"), std::string::npos);
}

TEST(CameraPath, NonFiniteNumbersAreErrors) {
  for (const char* text : {"yaw nan\n", "rise inf\n", "strafe -1e999\n", "lookat 0,0,nan 1,1,1\n"})
    EXPECT_NE(errorOf(text).find("is not finite"), std::string::npos) << text;
}

TEST(CameraPath, FramesBeforeAnyCommandIsAnError) {
  const std::string e = errorOf("# nothing yet\nframes 3\n");
  EXPECT_EQ(e.rfind("walk.path:2: frames: no previous command", 0), 0u) << e;
}

TEST(CameraPath, FramesOutOfRangeOrNotWholeIsAnError) {
  for (const char* n : {"0", "-1", "100001", "1e9"})
    EXPECT_NE(errorOf(std::string("yaw 1\nframes ") + n + "\n").find("out of range 1..100000"),
              std::string::npos)
        << n;
  for (const char* n : {"2.5", "many", "nan", "inf"})
    EXPECT_NE(errorOf(std::string("yaw 1\nframes ") + n + "\n").find("not a whole number"),
              std::string::npos)
        << n;
  EXPECT_EQ(scene::frameCount(parseCameraPath("yaw 1\nframes 100000\n", "p")), 100001u);
}

// The total is capped so the user hears of it before any frame is drawn (and a --stats run
// cannot ask for a table of 10^8 frames).
TEST(CameraPath, MoreFramesInAllThanOneRunRendersIsAnError) {
  std::string text = "yaw 1\n";
  for (int i = 0; i < 9; ++i) text += "frames 100000\n";
  text += "frames 99999\n";  // 1 + 999999: exactly the cap
  EXPECT_EQ(scene::frameCount(parseCameraPath(text, "walk.path")), scene::kMaxPathFrames);
  EXPECT_EQ(errorOf(text + "# the next command is one too many\nroll 1\n"),
            "walk.path:13: the path reaches 1000001 frames here; one run renders at most 1000000 "
            "(split the path)");
}

TEST(CameraPath, LookAtWithEyeOnTargetIsAnError) {
  EXPECT_NE(errorOf("lookat 1,2,3 1,2,3\n").find("walk.path:1: lookat: eye equals target"),
            std::string::npos);
}

TEST(CameraPath, EmptyPathIsAnError) {
  EXPECT_EQ(errorOf("# only comments\n\n"), "walk.path: no commands (nothing to render)");
}

TEST(CameraPath, MissingFileNamesIt) {
  try {
    scene::loadCameraPath("/nonexistent/walk.path");
    FAIL() << "no error";
  } catch (const CameraPathError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/walk.path: cannot open", 0), 0u);
  }
}

TEST(CameraPath, StepsMoveTheCameraAsTheCommandLineMovesDo) {
  Camera c = makeCamera({0, 0, 0}, {0, 0, 1});
  Camera expected = c;
  for (const auto& step : parseCameraPath("yaw 90\nforward 2\nrise 1\nstrafe -1\n", "p"))
    scene::applyStep(c, step);
  yaw(expected, glm::radians(90.0));
  moveForward(expected, 2);
  rise(expected, 1);
  strafe(expected, -1);
  EXPECT_EQ(c.eye, expected.eye);
  EXPECT_EQ(c.R, expected.R);
  // Yaw 90 turns Out from +z toward -Right = -x: forward 2 lands at x = -2 (left-handed).
  EXPECT_NEAR(c.eye.x, -2, 1e-12);
  EXPECT_NEAR(c.eye.y, 1, 1e-12);
}

TEST(CameraPath, LookAtReplacesTheCameraButKeepsWorldUpAndRepair) {
  Camera c = makeCamera({0, 0, 0}, {0, 0, 1}, {0, 0, 1} /* parallel: falls back */);
  c.reorthonormalizeEvery = 7;
  pitch(c, 0.3);
  c.worldUp = {1, 0, 0};
  scene::applyStep(c, parseCameraPath("lookat 0,0,-5 0,0,0\n", "p")[0]);
  EXPECT_EQ(c.eye, glm::dvec3(0, 0, -5));
  EXPECT_EQ(c.worldUp, glm::dvec3(1, 0, 0));
  EXPECT_EQ(c.reorthonormalizeEvery, 7);
  EXPECT_NEAR(out(c.R).z, 1, 1e-12);
  EXPECT_NEAR(up(c.R).x, 1, 1e-12);  // Up follows the kept World Up
}

TEST(CameraPath, StepsApplyTheSameMoveAsTheCommandLine) {
  Camera viaPath = makeCamera({0, 0, 0}, {0, 0, 1});
  Camera viaMove = viaPath;
  for (const auto& step : parseCameraPath("pitch 33.3\nstrafe 0.25\n", "p"))
    scene::applyStep(viaPath, step);
  applyMove(viaMove, moveFrom(Move::Pitch, 33.3));
  applyMove(viaMove, moveFrom(Move::Strafe, 0.25));
  EXPECT_EQ(viaPath.R, viaMove.R);
  EXPECT_EQ(viaPath.eye, viaMove.eye);
}

TEST(CameraPath, DescribeNamesTheCommand) {
  const auto steps = parseCameraPath("lookat 0,0,5 0,0,0\nyaw 2\nforward -0.5\nroll -0\n", "p");
  EXPECT_EQ(scene::describe(steps[0]), "lookat (0, 0, 5) -> (0, 0, 0)");
  EXPECT_EQ(scene::describe(steps[1]), "yaw +2\u00b0");
  EXPECT_EQ(scene::describe(steps[2]), "forward -0.5");
  EXPECT_EQ(scene::describe(steps[3]), "roll +0\u00b0");
}

}  // namespace
}  // namespace lookout::test
