// The CLI as a user meets it: the binary run in a scratch directory.
#include "io/png_write.h"
#include "math/angles.h"
#include "support/files.h"
#include "support/json.h"
#include "support/run_command.h"
#include "support/scratch.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

using Json = nlohmann::ordered_json;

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
  const Json j = readJson(dir / "s.json");
  for (const char* key : {"points_in", "kept", "culled"})
    EXPECT_TRUE(j["stats"].contains(key)) << key << " missing in " << j;
  EXPECT_EQ(j["stats"]["points_in"].get<uint64_t>(),
            j["stats"]["kept"].get<uint64_t>() + j["stats"]["culled"].get<uint64_t>());
  EXPECT_EQ(j["eye"], Json::array({-1, 0, 1}));
  for (const char* stage : {"scene", "vulkan_init", "upload", "gpu_frame", "png", "total"})
    EXPECT_TRUE(j["stages_ms"][stage].is_number()) << stage << " missing in " << j;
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

TEST(Cli, CullWritesTheSameCsvOnGpuAndCpu) {
  const fs::path dir = scratchDir("cull");
  std::ofstream(dir / "p.xyz")
      << "# x y z; axes: left-handed, y up\n0 0 5\n1,2,3\n-1 -1 -1\nnan 0 0\n-2 1.41421356 2\n";
  const CommandResult g = runCommand("cull --points p.xyz --out g.csv", dir.string());
  ASSERT_EQ(g.exitCode, 0) << g.err;
  const CommandResult c = runCommand("cull --points p.xyz --backend cpu --out c.csv", dir.string());
  ASSERT_EQ(c.exitCode, 0) << c.err;
  const std::string csv = readText(dir / "g.csv");
  EXPECT_EQ(csv, readText(dir / "c.csv"));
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
    EXPECT_EQ(readText(dir / "o.csv"), "index,x,y,z\n0,0,0,5\n1,0,0,-0.5\n") << backend;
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
    // Both work splits by default, each with its own result line.
    EXPECT_NE(r.out.find("gpu     stable_lanes"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("gpu     stable_subgroups"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("MISMATCH"), std::string::npos) << r.out;
  }
}

TEST(Cli, VerifyKernelPicksOneWorkSplitAndRejectsOthers) {
  const fs::path dir = scratchDir("verifykernel");
  const CommandResult one = runCommand("verify --kernel subgroups --count 20000", dir.string());
  EXPECT_EQ(one.exitCode, 0) << one.out << one.err;
  EXPECT_NE(one.out.find("gpu     stable_subgroups"), std::string::npos) << one.out;
  EXPECT_EQ(one.out.find("stable_lanes"), std::string::npos) << one.out;
  const CommandResult bad = runCommand("verify --kernel warp", dir.string());
  EXPECT_EQ(bad.exitCode, 64);
  EXPECT_NE(bad.err.find("'warp'"), std::string::npos) << bad.err;
}

// A count that compares nothing, a chunk that would divide by zero, a negative count that would
// wrap to 2^64 - 1: each refused in one line naming the option, with no MATCH printed.
TEST(Cli, VerifyRefusesCountsThatCompareNothingOrCannotEnd) {
  const fs::path dir = scratchDir("verifycounts");
  const struct {
    const char* args;
    int exitCode;
    const char* says;
  } cases[] = {{"verify --objects --chunk 0", 64, "--chunk: expected 1024..67108864 points, got 0"},
               {"verify --chunk 0", 64, "--chunk: expected"},
               {"verify --count 0", 64, "--count: expected 1..4294967296, got 0"},
               {"verify --objects --count 0", 64, "--count: expected 1..4294967296, got 0"},
               {"verify --count 1099511627776", 64, "got 1099511627776"},
               {"verify --count -1", 64, "--count: expected a whole number, got '-1'"},
               {"verify --objects --chunk -5", 64, "--chunk: expected a whole number, got '-5'"}};
  for (const auto& c : cases) {
    const CommandResult r = runCommand(c.args, dir.string());
    EXPECT_EQ(r.exitCode, c.exitCode) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.out.find("MATCH"), std::string::npos) << c.args << "\n" << r.out;
  }
}

TEST(Cli, VerifyObjectsMatchesOnEveryDrawPath) {
  const CommandResult r =
      runCommand("verify --objects --count 100000", scratchDir("verifyobj").string());
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("MATCH"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PerObjectFallback"), std::string::npos) << r.out;
}

// Occurrences of `text` in `s`.
size_t countOf(const std::string& s, const std::string& text) {
  size_t n = 0;
  for (size_t at = s.find(text); at != std::string::npos; at = s.find(text, at + 1)) ++n;
  return n;
}

TEST(Cli, VerifyRasterMatchesTheCpuReferenceInEachComputeKernel) {
  const CommandResult r =
      runCommand("verify --raster --seed 3", scratchDir("verifyraster").string());
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("seed 3"), std::string::npos) << r.out;
  // lavapipe has 64-bit buffer atomics: both kernels, each with its own MATCH line.
  EXPECT_NE(r.out.find("gpu     compute (the one auto uses here)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gpu     compute32:"), std::string::npos) << r.out;
  EXPECT_EQ(countOf(r.out, "\nresult  MATCH: 0 pixels differ"), 2u) << r.out;
  EXPECT_EQ(r.out.find("MISMATCH"), std::string::npos) << r.out;
  // Every scene drew something the comparison could disagree on.
  EXPECT_EQ(countOf(r.out, "\nscene   "), 6u) << r.out;
  EXPECT_EQ(r.out.find(" 0 survive"), std::string::npos) << r.out;
}

TEST(Cli, VerifyRasterRejectsTheCullChecksOptions) {
  for (const char* extra : {"--count 10", "--objects", "--mode frustum"}) {
    const CommandResult r =
        runCommand(std::string("verify --raster ") + extra, scratchDir("verifyrasterbad").string());
    EXPECT_EQ(r.exitCode, 64) << extra << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("excludes"), std::string::npos) << extra << ": " << r.err;
  }
}

TEST(Cli, BenchWritesResultsAndRatiosAsJson) {
  const fs::path dir = scratchDir("bench");
  const CommandResult r = runCommand(
      "bench --count 200000 --repeat 1 --render-points 20000 --render-frames 1 --sequence-frames 2 "
      "--sequences 1 --default-runs 1 --no-png --mesh-triangles 20000 --mesh-rounds 1 "
      "--index-points 50000 --json b.json",
      dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json j = readJson(dir / "b.json");
  std::set<std::string> names;
  for (const Json& row : j["results"]) {
    names.insert(row["name"].get<std::string>());
    for (const char* key : {"n", "points_per_s", "ms_median", "ms_min", "ms_max"})
      EXPECT_TRUE(row[key].is_number()) << key << " missing in " << row;
  }
  for (const char* name : {"stable", "atomic", "nocompact"})
    EXPECT_TRUE(names.count(name)) << name << " missing in " << j;
  for (const char* key : {"stable_over_nocompact", "stable_over_atomic"})
    EXPECT_TRUE(j["ratios"][key].is_number()) << key << " missing in " << j;
  // The compute rasterizer's rows against the pipeline's, measured in the same run.
  for (const char* key : {"raster_compute_over_pipeline", "sequence_fps_compute_over_pipeline",
                          "default_run_cold_cache_ms", "index_mpts_per_s"})
    EXPECT_TRUE(j[key].is_number()) << key << " missing in " << j;
  for (const char* key : {"fps", "startup_cold_ms", "startup_cached_ms", "default_run_ms"})
    EXPECT_TRUE(j["render"][key].is_number()) << key << " missing in " << j;
  // The mesh rows: the generated model as OBJ and as binary PLY, each loaded whole.
  ASSERT_EQ(j["mesh"].size(), 2u) << j;
  for (const Json& row : j["mesh"]) {
    EXPECT_EQ(row["triangles"].get<uint64_t>(), 2u * 100 * 100) << row;  // a 101 x 101 grid
    EXPECT_GT(row["load_ms"].get<double>(), 0.0) << row;
  }
}

// --- render --path, --scene FILE, --background ----------------------------------------------

// Five points around the origin, seen from (0, 0, -5): all in front of the camera.
const char* const kFivePoints = "0 0 0\n0.5 0 0\n0 0.5 0\n-0.5 0 0\n0 -0.5 0\n";
const char* const kLookAtOrigin = " --eye 0,0,-5 --target 0,0,0";

TEST(Cli, RenderPathWritesExactlyTheNumberedFrames) {
  const fs::path dir = scratchDir("path");
  std::ofstream(dir / "walk.path") << "# three frames\nlookat 0,0,-5 0,0,0\nyaw 2\nframes 1\n";
  std::ofstream(dir / "p.xyz") << kFivePoints;
  const CommandResult r =
      runCommand("render --scene p.xyz --size 64x48 --path walk.path --out walk.png", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::set<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) files.insert(entry.path().filename());
  const std::set<std::string> expected = {"walk.path", "p.xyz", "walk_0001.png", "walk_0002.png",
                                          "walk_0003.png"};
  EXPECT_EQ(files, expected) << "missing frames or stray (temporary) files";
  const io::PngImage png = io::readPng((dir / "walk_0003.png").string());
  EXPECT_EQ(png.width, 64u);
  EXPECT_EQ(png.height, 48u);
  // Not a terminal: one plain line per frame.
  EXPECT_NE(r.out.find("frame   3/3  walk_0003.png  5 kept"), std::string::npos) << r.out;
}

TEST(Cli, RenderPathParseErrorNamesFileAndLine) {
  const fs::path dir = scratchDir("pathbad");
  std::ofstream(dir / "bad.path") << "yaw 1\n\nfly 2\n";
  const CommandResult r = runCommand("render --size 64x48 --path bad.path", dir.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("bad.path:3: unknown command 'fly'"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line: " << r.err;
  EXPECT_EQ(r.out.find("kept"), std::string::npos) << "rendered before parsing the path";
}

TEST(Cli, RenderSceneFileDrawsAndCountsItsPoints) {
  const fs::path dir = scratchDir("scenefile");
  std::ofstream(dir / "p.xyz") << kFivePoints;
  const CommandResult r = runCommand(
      std::string("render --scene p.xyz --size 64x48 --out p.png") + kLookAtOrigin, dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("points  5 in, 5 kept, 0 culled"), std::string::npos) << r.out;
  // The centre point lands on the image centre and is drawn (brighter than the background).
  const io::PngImage png = io::readPng((dir / "p.png").string());
  const size_t centre = (size_t(24) * 64 + 32) * 4, corner = 0;
  EXPECT_GT(png.rgba[centre] + png.rgba[centre + 1] + png.rgba[centre + 2],
            png.rgba[corner] + png.rgba[corner + 1] + png.rgba[corner + 2]);
}

TEST(Cli, RenderUnknownSceneNamesTheOptionAndTheValue) {
  const CommandResult r = runCommand("render --scene nowhere.ply", scratchDir("noscene").string());
  EXPECT_EQ(r.exitCode, 64);
  EXPECT_NE(r.err.find("--scene"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nowhere.ply"), std::string::npos) << r.err;
}

TEST(Cli, RenderBackgroundSetsTheCornerPixel) {
  const fs::path dir = scratchDir("background");
  std::ofstream(dir / "p.xyz") << kFivePoints;
  const std::string base = std::string("render --scene p.xyz --size 64x48") + kLookAtOrigin;
  ASSERT_EQ(runCommand(base + " --out d.png", dir.string()).exitCode, 0);
  const CommandResult r = runCommand(base + " --background 1,0.5,0 --out b.png", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const io::PngImage d = io::readPng((dir / "d.png").string());
  const io::PngImage b = io::readPng((dir / "b.png").string());
  // The value is the colour as it appears in the PNG (sRGB): 0.5 -> 128 give or take one.
  EXPECT_EQ(b.rgba[0], 255);
  EXPECT_NEAR(b.rgba[1], 128, 1);
  EXPECT_EQ(b.rgba[2], 0);
  EXPECT_NE(d.rgba[0], b.rgba[0]);
  const CommandResult bad = runCommand(base + " --background 2,0,0", dir.string());
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.err.find("--background"), std::string::npos) << bad.err;
}

TEST(Cli, RenderStatsWithPathHasOneEntryPerFrame) {
  const fs::path dir = scratchDir("pathstats");
  std::ofstream(dir / "p.path") << "forward 0\nforward 0.5\nframes 2\n";
  std::ofstream(dir / "p.xyz") << kFivePoints;
  const CommandResult r = runCommand(std::string("render --scene p.xyz --size 64x48 --path p.path "
                                                 "--out f.png --stats s.json") +
                                         kLookAtOrigin,
                                     dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json j = readJson(dir / "s.json");
  ASSERT_EQ(j["frames"].size(), 4u) << j;
  EXPECT_EQ(j["frame_count"], 4);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(j["frames"][i]["frame"], i + 1) << j;
    EXPECT_EQ(j["frames"][i]["stats"]["points_in"], 5) << j;
    EXPECT_TRUE(j["frames"][i]["stages_ms"]["gpu_frame"].is_number()) << j;
  }
  EXPECT_EQ(j["frames"][3]["file"], "f_0004.png") << j;
  EXPECT_TRUE(j["stages_ms"]["frames"].is_number()) << j;
}

TEST(Cli, RenderObserverSideBySideIsTwiceAsWide) {
  const fs::path dir = scratchDir("observer");
  CommandResult r =
      runCommand("render --observer side-by-side --size 64x48 --out sbs.png", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("observer  eye"), std::string::npos) << r.out;
  io::PngImage png = io::readPng((dir / "sbs.png").string());
  EXPECT_EQ(png.width, 128u);
  EXPECT_EQ(png.height, 48u);
  // --observer alone: the observer's view only, the camera's size.
  r = runCommand("render --observer --size 64x48 --out only.png", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  png = io::readPng((dir / "only.png").string());
  EXPECT_EQ(png.width, 64u);
  EXPECT_EQ(png.height, 48u);
}

TEST(Cli, RenderObserverDrawsObjectScenes) {
  const fs::path dir = scratchDir("observer_objects");
  CommandResult r =
      runCommand("render --scene objects:200 --observer side-by-side --size 64x48 --out sbs.png",
                 dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("observer  eye"), std::string::npos) << r.out;
  const io::PngImage sbs = io::readPng((dir / "sbs.png").string());
  EXPECT_EQ(sbs.width, 128u);
  EXPECT_EQ(sbs.height, 48u);
  // The camera's view (the left half) is the same bytes as without --observer.
  r = runCommand("render --scene objects:200 --size 64x48 --out plain.png", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const io::PngImage plain = io::readPng((dir / "plain.png").string());
  ASSERT_EQ(plain.width, 64u);
  ASSERT_EQ(plain.height, 48u);
  const size_t channels = 4;  // RGBA
  ASSERT_EQ(sbs.rgba.size(), 2 * plain.rgba.size());
  const size_t row = size_t(plain.width) * channels;
  for (size_t y = 0; y < plain.height; ++y)
    EXPECT_TRUE(std::equal(plain.rgba.begin() + y * row, plain.rgba.begin() + (y + 1) * row,
                           sbs.rgba.begin() + 2 * y * row))
        << "row " << y;
  // mix and FILE.obj too.
  r = runCommand("render --scene mix --observer --size 64x48 --out mix.png", dir.string());
  EXPECT_EQ(r.exitCode, 0) << r.err;
  r = runCommand("render --scene " + std::string(LOOKOUT_TEST_DATA) +
                     "/tetra.obj --observer side-by-side --size 64x48 --out obj.png",
                 dir.string());
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(io::readPng((dir / "obj.png").string()).width, 128u);
}

TEST(Cli, RenderObserverUnknownModeNamesTheOption) {
  const CommandResult r =
      runCommand("render --observer sideways --size 64x48", scratchDir("observer_bad").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("--observer"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sideways"), std::string::npos) << r.err;
}

TEST(Cli, RenderPathToUnwritableDirectoryFailsBeforeAnyWork) {
  const fs::path dir = scratchDir("pathunwritable");
  std::ofstream(dir / "p.path") << "yaw 1\n";
  const CommandResult r =
      runCommand("render --path p.path --out /nonexistent-dir/w.png", dir.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("/nonexistent-dir"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("kept"), std::string::npos) << "rendered before checking the path";
}

TEST(Cli, NamedScenesRenderAndCountTheirPoints) {
  const fs::path dir = scratchDir("named");
  const CommandResult cloud =
      runCommand("render --scene cloud:5000 --size 64x48 --out c.png", dir.string());
  ASSERT_EQ(cloud.exitCode, 0) << cloud.err;
  EXPECT_NE(cloud.out.find("5000 in"), std::string::npos) << cloud.out;
  // The grid lies below the eye: looking level, about half of it is behind the camera.
  const CommandResult grid = runCommand(
      "render --scene grid --eye 0,0,0 --target 0,-0.3,1 --size 64x48 --out g.png", dir.string());
  ASSERT_EQ(grid.exitCode, 0) << grid.err;
  EXPECT_NE(grid.out.find("culled (4"), std::string::npos) << grid.out;
}

// ---- scenes with objects ---------------------------------------------------------------------

bool has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

TEST(Cli, ObjectsSceneRendersAndPrintsTheCountsAndTheDrawPath) {
  const fs::path dir = scratchDir("objects");
  const CommandResult r = runCommand(
      "render --scene objects:500 --size 96x64 --out o.png --stats s.json", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "objects 500 in, ")) << r.out;
  EXPECT_TRUE(has(r.out, "draw path IndirectCount")) << r.out;  // lavapipe has drawIndirectCount
  EXPECT_FALSE(has(r.out, "points  ")) << "an objects-only scene printed points: " << r.out;
  const io::PngImage png = io::readPng((dir / "o.png").string());
  EXPECT_EQ(png.width, 96u);
  const Json j = readJson(dir / "s.json");
  EXPECT_EQ(j["objects"]["objects_in"], 500) << j;
  EXPECT_EQ(j["objects"]["draw_path"], "IndirectCount") << j;
}

TEST(Cli, DrawPathPerObjectDrawsTheSameImage) {
  const fs::path dir = scratchDir("drawpath");
  const std::string common = "render --scene objects:800 --size 80x60 --yaw 30";
  const CommandResult a = runCommand(common + " --draw-path count --out a.png", dir.string());
  const CommandResult b = runCommand(common + " --draw-path per-object --out b.png", dir.string());
  ASSERT_EQ(a.exitCode, 0) << a.err;
  ASSERT_EQ(b.exitCode, 0) << b.err;
  EXPECT_TRUE(has(b.out, "draw path PerObjectFallback")) << b.out;
  EXPECT_TRUE(io::readPng((dir / "a.png").string()).rgba ==
              io::readPng((dir / "b.png").string()).rgba);
  const CommandResult bad = runCommand(common + " --draw-path sideways", dir.string());
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_TRUE(has(bad.err, "--draw-path")) << bad.err;
}

TEST(Cli, MixSceneDrawsPointsAndMeshesInOneImage) {
  const fs::path dir = scratchDir("mix");
  const CommandResult r =
      runCommand("render --scene mix --size 160x90 --pitch -45 --yaw 20 --out m.png", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "points  ")) << r.out;
  EXPECT_TRUE(has(r.out, "objects 1500 in, ")) << r.out;
  EXPECT_FALSE(has(r.out, " 0 kept")) << "expected points and objects in view: " << r.out;
}

TEST(Cli, ObjSceneLoadsAndRendersTheMesh) {
  const fs::path dir = scratchDir("obj");
  const std::string obj = std::string(LOOKOUT_TEST_DATA) + "/tetra.obj";
  const CommandResult r =
      runCommand("render --scene " + obj + " --eye 0,0,-5 --target 0,0,0 --size 64x48 --out t.png",
                 dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "4 triangles")) << r.out;
  EXPECT_TRUE(has(r.out, "objects 1 in, 1 kept")) << r.out;
  const io::PngImage png = io::readPng((dir / "t.png").string());
  const size_t centre = (24 * 64 + 32) * 4;
  EXPECT_GT(int(png.rgba[centre]) + png.rgba[centre + 1] + png.rgba[centre + 2], 60)
      << "the tetrahedron is not at the image centre";
  const CommandResult field = runCommand(
      "render --scene objects:300 --mesh " + obj + " --size 64x48 --out f.png", dir.string());
  ASSERT_EQ(field.exitCode, 0) << field.err;
  EXPECT_TRUE(has(field.out, "scaled to each object's radius")) << field.out;
}

TEST(Cli, MalformedObjIsOneLineNamingTheFile) {
  const fs::path dir = scratchDir("badobj");
  const CommandResult r =
      runCommand("render --scene " + std::string(LOOKOUT_TEST_DATA) + "/bad_face.obj --out x.png",
                 dir.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "bad_face.obj")) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(Cli, ObjectScenesRefuseWhatTheyCannotDo) {
  const fs::path dir = scratchDir("objrefuse");
  const CommandResult mesh = runCommand(
      "render --scene grid --mesh " + std::string(LOOKOUT_TEST_DATA) + "/tetra.obj", dir.string());
  EXPECT_EQ(mesh.exitCode, 64);
  EXPECT_TRUE(has(mesh.err, "--mesh")) << mesh.err;
}

TEST(Cli, ObjectsSceneRendersAlongAPath) {
  const fs::path dir = scratchDir("objpath");
  std::ofstream(dir / "p.txt") << "yaw 10\nframes 2\n";
  const CommandResult r =
      runCommand("render --scene objects:200 --size 48x32 --path p.txt --out w.png", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "objects 200 in")) << r.out;
  for (const char* f : {"w_0001.png", "w_0002.png", "w_0003.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
}

TEST(Cli, PointFileLandsOnThePixelsTheProjectionFormulaPredicts) {
  // Camera at the origin looking down +z (Right = +x, Up = +y), 60 degree vertical field of view,
  // 129x97 pixels, point size 1. docs/conventions.md: col = (x / (z tan(fov/2) aspect) + 1) / 2 W,
  // row = (1 - y / (z tan(fov/2))) / 2 H. Each point is placed at a pixel centre at z = 4.
  const int W = 129, H = 97;
  const double t = std::tan(lookout::kPi / 6), aspect = double(W) / H, z = 4.0;
  const std::vector<std::pair<int, int>> pixels = {{64, 48}, {0, 0}, {128, 96}, {100, 20}, {5, 90}};
  const fs::path dir = scratchDir("projection");
  {
    std::ofstream f(dir / "p.xyz");
    f << "# axes: left-handed, y up\n";  // the article's world
    f.precision(17);
    for (auto [col, row] : pixels)
      f << (2.0 * (col + 0.5) / W - 1.0) * z * t * aspect << " "
        << (1.0 - 2.0 * (row + 0.5) / H) * z * t << " " << z << "\n";
  }
  const CommandResult r = runCommand(
      "render --scene p.xyz --eye 0,0,0 --target 0,0,1 --size 129x97 --point-size 1 --out p.png",
      dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const io::PngImage png = io::readPng((dir / "p.png").string());
  std::set<std::pair<int, int>> lit;
  for (int row = 0; row < H; ++row)
    for (int col = 0; col < W; ++col) {
      const uint8_t* px = png.rgba.data() + (size_t(row) * W + col) * 4;
      if (px[0] > 40 || px[1] > 40 || px[2] > 40) lit.insert({col, row});
    }
  const std::set<std::pair<int, int>> expected(pixels.begin(), pixels.end());
  EXPECT_EQ(lit, expected);
}

}  // namespace
}  // namespace lookout::test
