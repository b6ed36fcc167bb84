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

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(Cli, CullWritesTheSameCsvOnGpuAndCpu) {
  const fs::path dir = scratchDir("cull");
  std::ofstream(dir / "p.xyz") << "# x y z\n0 0 5\n1,2,3\n-1 -1 -1\nnan 0 0\n-2 1.41421356 2\n";
  const CommandResult g = runCommand("cull --points p.xyz --out g.csv", dir.string());
  ASSERT_EQ(g.exitCode, 0) << g.err;
  const CommandResult c = runCommand("cull --points p.xyz --backend cpu --out c.csv", dir.string());
  ASSERT_EQ(c.exitCode, 0) << c.err;
  const std::string csv = readFile(dir / "g.csv");
  EXPECT_EQ(csv, readFile(dir / "c.csv"));
  // Header, then the kept points in input order: 0, 1 and the article's point 4 (at z = 2).
  EXPECT_EQ(csv.substr(0, 12), "index,x,y,z\n");
  EXPECT_NE(csv.find("\n0,"), std::string::npos);
  EXPECT_NE(csv.find("\n1,"), std::string::npos);
  EXPECT_NE(csv.find("\n4,0,"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("\n2,"), std::string::npos) << "a point behind the camera was kept";
  EXPECT_NE(g.out.find("1 non-finite"), std::string::npos) << g.out;
}

TEST(Cli, CullBadFileNamesTheLine) {
  const fs::path dir = scratchDir("cullbad");
  std::ofstream(dir / "bad.xyz") << "1 2 3\n4 5\n";
  const CommandResult r = runCommand("cull --points bad.xyz", dir.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("bad.xyz:2:"), std::string::npos) << r.err;
}

TEST(Cli, CullObjectsKeepsSpheresStraddlingThePlane) {
  const fs::path dir = scratchDir("cullobjects");
  // Camera at the origin looking down +z: a sphere centred 0.5 behind with radius 1 straddles
  // the plane and is kept; one 3 behind with radius 1 is culled.
  std::ofstream(dir / "s.txt") << "0 0 5 1\n0 0 -0.5 1\n0 0 -3 1\n";
  const std::string camera = " --eye 0,0,0 --target 0,0,1";
  for (const char* backend : {"gpu", "cpu"}) {
    const CommandResult r = runCommand(
        std::string("cull --objects --points s.txt --out o.csv --backend ") + backend + camera,
        dir.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readFile(dir / "o.csv"), "index,x,y,z\n0,0,0,5\n1,0,0,-0.5\n") << backend;
  }
}

TEST(Cli, VerifyMatchesOnBoundaryDataInBothModes) {
  const fs::path dir = scratchDir("verify");
  for (const char* mode : {"behind", "frustum"}) {
    const CommandResult r =
        runCommand(std::string("verify --count 300000 --chunk 65536 --mode ") + mode, dir.string());
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("MATCH: 0 kept-list mismatches"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("in 5 chunks"), std::string::npos) << r.out;
  }
}

TEST(Cli, VerifyObjectsMatchesOnEveryDrawPath) {
  const CommandResult r =
      runCommand("verify --objects --count 100000", scratchDir("verifyobj").string());
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("MATCH"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PerObjectFallback"), std::string::npos) << r.out;
}

TEST(Cli, BenchWritesResultsAndRatiosAsJson) {
  const fs::path dir = scratchDir("bench");
  const CommandResult r = runCommand("bench --count 200000 --repeat 1 --json b.json", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string json = readFile(dir / "b.json");
  for (const char* key :
       {"\"results\"", "\"points_per_s\"", "\"ms_median\"", "\"ms_min\"", "\"ms_max\"",
        "\"stable_over_nocompact\"", "\"stable_over_atomic\"", "\"name\": \"stable\"",
        "\"name\": \"atomic\"", "\"name\": \"nocompact\""})
    EXPECT_NE(json.find(key), std::string::npos) << key << " missing in " << json;
}

}  // namespace
}  // namespace lookout::test
