// `--trace DIR` (docs/trace.md) as a user runs it: the files a learner opens, checked against
// what the input makes them by hand: a point file written here whose segments are all behind,
// mixed, and a short kept tail; and a small object scene's stages against each other.
#include "io/png_write.h"
#include "support/run_command.h"
#include "support/scratch.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

// The rows of a CSV file after its header, each split at the commas.
std::vector<std::vector<std::string>> csvRows(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.push_back("");
    rows.push_back(fields);
  }
  return rows;
}

// 300 points before a camera at the origin looking down +z: segment 0 all behind (z = -1),
// segment 1 in threes kept (z = 1), behind (z = -1), non-finite (nan), segment 2 (44 points)
// all kept.
std::string writePoints(const fs::path& dir) {
  std::ofstream f(dir / "pts.txt");
  f << "# axes: left-handed, y up\n";  // the article's world
  for (int i = 0; i < 300; ++i) {
    const int k = i - 128;
    if (i < 128)
      f << "0 0 -1\n";
    else if (i < 256)
      f << (k % 3 == 0 ? "0 0 1\n" : k % 3 == 1 ? "0 0 -1\n" : "nan 0 0\n");
    else
      f << "0 0 2\n";
  }
  return (dir / "pts.txt").string();
}

TEST(Trace, CullWritesEverySegmentAndTheSurvivorsWithTheirHoles) {
  const fs::path dir = scratchDir("cull");
  const std::string pts = writePoints(dir);
  const CommandResult r = runCommand(
      "cull --points " + shellQuote(pts) + " --eye 0,0,0 --target 0,0,1 --trace t", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // Segment 1: 128 points, k % 3 == 0 for 43 of them, == 1 for 43, == 2 for 42.
  const auto segments = csvRows(dir / "t" / "segments.csv");
  ASSERT_EQ(segments.size(), 3u);
  const std::vector<std::vector<std::string>> want = {
      {"0", "0", "0", "1", "0", "0", "128", "0", "0", "128", "128"},
      {"1", "128", "43", "1", "0", "42", "43", "0", "0", "128", "85"},
      {"2", "256", "44", "1", "0", "0", "0", "0", "0", "44", "0"}};
  EXPECT_EQ(segments, want);

  const auto slots = csvRows(dir / "t" / "survivors_first.csv");
  ASSERT_EQ(slots.size(), 300u);
  EXPECT_EQ(slots[0][2], "hole");
  // Segment 1's survivors at the front of its slots, in input order: inputs 128, 131, 134, ...
  EXPECT_EQ(slots[128], (std::vector<std::string>{"1", "128", "survivor", "128", "0", "0", "1"}));
  EXPECT_EQ(slots[129][3], "131");
  EXPECT_EQ(slots[128 + 42][3], std::to_string(128 + 3 * 42));
  EXPECT_EQ(slots[128 + 43][2], "hole");
  EXPECT_EQ(slots[299], (std::vector<std::string>{"2", "299", "survivor", "299", "0", "0", "2"}));

  // Only segment 1 is partly kept.
  const auto mixed = csvRows(dir / "t" / "survivors_mixed.csv");
  ASSERT_EQ(mixed.size(), 128u);
  EXPECT_EQ(mixed[0], slots[128]);
  EXPECT_EQ(mixed[127][2], "hole");

  EXPECT_EQ(csvRows(dir / "t" / "points_first.csv").size(), 300u);
  EXPECT_EQ(csvRows(dir / "t" / "points_last.csv").size(), 300u);
  std::ifstream cam(dir / "t" / "camera.json");
  const nlohmann::json j = nlohmann::json::parse(cam);
  EXPECT_EQ(j["gpu"]["Out_and_t"], (nlohmann::json{0, 0, 1, 0}));
  EXPECT_EQ(j["gpu"]["mode"], "behind");
  EXPECT_EQ(j["frame"]["eye"], (nlohmann::json{0, 0, 0}));
}

TEST(Trace, RenderWritesTheObjectsStagesAndAnImageAfterEachPass) {
  const fs::path dir = scratchDir("render");
  const CommandResult r = runCommand(
      "render --scene objects:3000 --size 64x48 --pitch 10 --trace t --out a.png", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const fs::path t = dir / "t";
  // The verdicts, the tiles' counts and scan, and the commands written agree.
  size_t kept = 0;
  for (const auto& row : csvRows(t / "objects.csv")) kept += row.back() == "kept";
  const auto tiles = csvRows(t / "object_tiles.csv");
  ASSERT_EQ(tiles.size(), 3u);  // 1024 + 1024 + 952
  size_t slot = 0;
  for (const auto& tile : tiles) {
    EXPECT_EQ(std::stoul(tile[4]), slot);
    slot += std::stoul(tile[3]);
  }
  EXPECT_EQ(slot, kept);
  EXPECT_EQ(csvRows(t / "object_commands.csv").size(), kept);
  EXPECT_NE(r.out.find("objects 3000 in, " + std::to_string(kept) + " kept"), std::string::npos)
      << r.out;
  // The meshes are drawn over the points: the two images differ, and the last is --out.
  const io::PngImage points = io::readPng((t / "image_1_points.png").string());
  const io::PngImage meshes = io::readPng((t / "image_2_meshes.png").string());
  EXPECT_EQ(points.width, 64u);
  EXPECT_NE(points.rgba, meshes.rgba);
  EXPECT_EQ(meshes.rgba, io::readPng((dir / "a.png").string()).rgba);
  // The camera after the move: the pitch's matrix, as the article prints R_Xrot.
  std::ifstream cam(t / "camera.json");
  const nlohmann::json j = nlohmann::json::parse(cam);
  ASSERT_EQ(j["moves"].size(), 1u);
  EXPECT_EQ(j["moves"][0]["move"], "pitch +10°");
  EXPECT_NEAR(j["moves"][0]["matrix"][1][2].get<double>(), -std::sin(10 * M_PI / 180), 1e-15);
}

TEST(Trace, AFittedRenderRecordsTheCameraItDrewWith) {
  const fs::path dir = scratchDir("fitted");
  // Points around (10, 0, 10), far from the article's camera: a file given no camera option is
  // framed by --fit, and the trace's frame is that camera, not the options'.
  std::ofstream(dir / "far.txt") << "9 0 9\n11 0 9\n9 1 11\n11 1 11\n10 0.5 10\n";
  const CommandResult r =
      runCommand("render --scene far.txt --size 32x24 --trace t --out a.png", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream cam(dir / "t" / "camera.json");
  const nlohmann::json j = nlohmann::json::parse(cam);
  EXPECT_TRUE(j["fitted"].get<bool>());
  // No look-at was given: the view's direction from the origin, before the fit places the eye.
  EXPECT_EQ(j["eye"], (nlohmann::json{0, 0, 0}));
  const auto eye = j["frame"]["eye"];
  char printed[160];
  std::snprintf(printed, sizeof printed, "fit     eye (%.9g, %.9g, %.9g)", eye[0].get<double>(),
                eye[1].get<double>(), eye[2].get<double>());
  EXPECT_NE(r.out.find(printed), std::string::npos) << printed << "\n" << r.out;
  // Out (R's third row) points from the frame's eye toward the data's centre.
  const auto out = j["frame"]["R"][2];
  const double dx = 10 - eye[0].get<double>(), dz = 10 - eye[2].get<double>();
  EXPECT_GT(out[0].get<double>() * dx + out[2].get<double>() * dz, 0.0);
}

TEST(Trace, IsRefusedWhereItHasNothingToTrace) {
  const fs::path dir = scratchDir("refused");
  std::ofstream(dir / "p.path") << "yaw 1\n";
  EXPECT_EQ(runCommand("render --path p.path --trace t", dir.string()).exitCode, 64);
  const std::string pts = writePoints(dir);
  const CommandResult cpu =
      runCommand("cull --points " + shellQuote(pts) + " --backend cpu --trace t", dir.string());
  EXPECT_EQ(cpu.exitCode, 64);  // an option combination that cannot work: a usage error
  EXPECT_NE(cpu.err.find("--trace"), std::string::npos) << cpu.err;
  // A DIR that cannot be made fails before any work: nothing is written.
  std::ofstream(dir / "file") << "x";
  const CommandResult bad =
      runCommand("render --size 8x8 --trace file/t --out a.png", dir.string());
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("file/t"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "a.png"));
}

}  // namespace
}  // namespace lookout::test
