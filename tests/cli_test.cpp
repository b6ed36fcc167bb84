// The CLI as a user meets it: the binary run in a scratch directory.
#include "io/png_write.h"
#include "run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

fs::path scratchDir(const std::string& name) {
  fs::path dir = fs::path(LOOKOUT_TEST_OUT) / "cli" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Cli, NoArgumentsRendersTheDefaultSceneToLookoutPng) {
  const fs::path dir = scratchDir("default");
  const CommandResult r = runCommand("", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("kept"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("culled"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("eye (-1, 0, 1)"), std::string::npos) << r.out;
  // The spawned binary inherits the test's device and validation settings.
  EXPECT_NE(r.out.find(LOOKOUT_TEST_DEVICE), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("validation: core + synchronization"), std::string::npos) << r.out;
  const io::PngImage png = io::readPng((dir / "lookout.png").string());
  EXPECT_EQ(png.width, 1280u);
  EXPECT_EQ(png.height, 720u);
  // No temporary file is left behind.
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename(), "lookout.png") << "stray file " << entry.path();
}

TEST(Cli, RenderWritesStatsJsonWithTheCounts) {
  const fs::path dir = scratchDir("stats");
  const CommandResult r =
      runCommand("render --size 64x48 --out a.png --stats s.json", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(dir / "s.json");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* key : {"\"points_in\"", "\"kept\"", "\"culled\"", "\"stages_ms\""})
    EXPECT_NE(json.find(key), std::string::npos) << key << " missing in " << json;
}

TEST(Cli, BadSizeIsOneLineNamingTheOption) {
  const CommandResult r = runCommand("render --size 0x5", scratchDir("badsize").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0x5"), std::string::npos) << r.err;
}

TEST(Cli, UnwritableOutputFailsBeforeAnyWork) {
  const CommandResult r =
      runCommand("render --out /nonexistent-dir/x.png", scratchDir("unwritable").string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("/nonexistent-dir"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("kept"), std::string::npos) << "rendered before checking the path";
}

TEST(Cli, DevicesMarksTheChosenDevice) {
  const CommandResult r = runCommand("devices", scratchDir("devices").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("* 0: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(LOOKOUT_TEST_DEVICE), std::string::npos) << r.out;
}

TEST(Cli, UnknownDeviceIsAClearError) {
  const CommandResult r = runCommand("render --device no-such-gpu", scratchDir("nodev").string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("no-such-gpu"), std::string::npos) << r.err;
}

TEST(Cli, HelpTeachesTheCommands) {
  const CommandResult r = runCommand("--help", scratchDir("help").string());
  EXPECT_EQ(r.exitCode, 0);
  for (const char* word : {"render", "explain", "devices"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
}

}  // namespace
}  // namespace lookout::test
