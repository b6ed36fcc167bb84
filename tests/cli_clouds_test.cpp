// Real clouds through the CLI: gen-points, render --color and --fit (and the fitted default
// for files), cameras in the file's coordinates, cull --attributes, PLY warnings and .laz.
#include "io/png_write.h"
#include "scene/point_cloud.h"
#include "support/files.h"
#include "support/run_command.h"
#include "support/scratch.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

// Pixels that are not the background's.
size_t drawnPixels(const fs::path& png) {
  const io::PngImage img = io::readPng(png.string());
  size_t n = 0;
  for (size_t i = 0; i < img.rgba.size(); i += 4)
    if (img.rgba[i] != img.rgba[0] || img.rgba[i + 1] != img.rgba[1] ||
        img.rgba[i + 2] != img.rgba[2])
      ++n;
  return n;
}

TEST(CliClouds, GenPointsWritesEachFormatWithItsSize) {
  const fs::path dir = scratchDir("gen");
  ASSERT_EQ(runCommand("gen-points --count 1000 --out a.f32", dir.string()).exitCode, 0);
  ASSERT_EQ(runCommand("gen-points --count 1000 --out a.las --colors", dir.string()).exitCode, 0);
  ASSERT_EQ(runCommand("gen-points --count 1000 --out a.ply --colors", dir.string()).exitCode, 0);
  EXPECT_EQ(fs::file_size(dir / "a.f32"), 12000u);
  EXPECT_EQ(fs::file_size(dir / "a.las"), 227u + 1000u * 26u);  // LAS 1.2 point format 2
  const scene::LoadedPoints las = scene::loadPointScene((dir / "a.las").string());
  EXPECT_EQ(las.scene.points.size(), 1000u);
  EXPECT_EQ(las.scene.fileColors.size(), 1000u);
  EXPECT_EQ(las.scene.classification.size(), 1000u);
  const scene::LoadedPoints ply = scene::loadPointScene((dir / "a.ply").string());
  EXPECT_EQ(ply.scene.fileColors, las.scene.fileColors);  // same seed, same colours
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_FALSE(contains(entry.path().string(), ".tmp")) << "stray file " << entry.path();
}

TEST(CliClouds, GenPointsRefusesAnUnknownExtension) {
  const fs::path dir = scratchDir("gen_bad");
  const CommandResult r = runCommand("gen-points --count 10 --out a.xyz", dir.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "lookout: --out: 'a.xyz' must end in .f32, .ply or .las\n");
  EXPECT_FALSE(fs::exists(dir / "a.xyz"));
}

TEST(CliClouds, FileSceneWithNoCameraIsFittedAndFramed) {
  const fs::path dir = scratchDir("fit");
  ASSERT_EQ(runCommand("gen-points --count 20000 --out t.ply --colors", dir.string()).exitCode, 0);
  const CommandResult r =
      runCommand("render --scene t.ply --size 160x90 --out t.png", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "points  t.ply: PLY binary_little_endian, 20000 points (colours)"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "color   file")) << r.out;
  EXPECT_TRUE(contains(r.out, "fit     eye (")) << r.out;
  // The torus fills the middle of the image: neither empty nor a close-up.
  const double share = double(drawnPixels(dir / "t.png")) / (160.0 * 90.0);
  EXPECT_GT(share, 0.05);
  EXPECT_LT(share, 0.6);
  // The article's camera (no fit) sits inside the torus' hole and sees little of it.
  const CommandResult article = runCommand(
      "render --scene t.ply --size 160x90 --out a.png --eye -1,0,1 --target -2,0,2", dir.string());
  ASSERT_EQ(article.exitCode, 0) << article.err;
  EXPECT_FALSE(contains(article.out, "fit ")) << article.out;
}

TEST(CliClouds, MeshAndMixedScenesAreFittedToo) {
  const fs::path dir = scratchDir("fit_mesh");
  const CommandResult mesh =
      runCommand("render --scene " + shellQuote(std::string(LOOKOUT_TEST_DATA) + "/tetra.obj") +
                     " --size 96x64 --out m.png",
                 dir.string());
  ASSERT_EQ(mesh.exitCode, 0) << mesh.err;
  EXPECT_TRUE(contains(mesh.out, "fit     eye (")) << mesh.out;
  EXPECT_GT(drawnPixels(dir / "m.png"), 200u);
  const CommandResult mix =
      runCommand("render --scene mix --fit --size 96x64 --out x.png", dir.string());
  ASSERT_EQ(mix.exitCode, 0) << mix.err;
  EXPECT_TRUE(contains(mix.out, "fit     eye (")) << mix.out;
  // Embedded scenes keep the article's camera unless --fit is given.
  const CommandResult plain =
      runCommand("render --scene mix --size 96x64 --out y.png", dir.string());
  EXPECT_FALSE(contains(plain.out, "fit ")) << plain.out;
}

TEST(CliClouds, ColorOptionErrorsNameTheValue) {
  const fs::path dir = scratchDir("color");
  ASSERT_EQ(runCommand("gen-points --count 100 --out p.f32", dir.string()).exitCode, 0);
  const CommandResult bad = runCommand("render --scene p.f32 --color rainbow", dir.string());
  EXPECT_EQ(bad.exitCode, 64);
  EXPECT_TRUE(contains(bad.err,
                       "--color: expected file, depth, height, intensity, class or "
                       "solid:r,g,b, got 'rainbow'"))
      << bad.err;
  const CommandResult none = runCommand("render --scene p.f32 --color intensity", dir.string());
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_EQ(none.err,
            "lookout: --color intensity: p.f32 has no intensity (it has no per-point "
            "attributes)\n");
  const CommandResult ok =
      runCommand("render --scene p.f32 --color height --size 32x32 --out h.png", dir.string());
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_TRUE(contains(ok.out, "color   height")) << ok.out;
}

TEST(CliClouds, CameraOptionsAreInTheFilesCoordinates) {
  const fs::path dir = scratchDir("geo");
  ASSERT_EQ(
      runCommand("gen-points --count 5000 --out g.las --offset 500000,4200000,30", dir.string())
          .exitCode,
      0);
  // Looking along +x from the torus' centre: the points ahead have x > 500000.
  const scene::LoadedPoints l = scene::loadPointScene((dir / "g.las").string());
  size_t ahead = 0;
  for (const glm::vec4& p : l.scene.points) ahead += l.scene.origin.x + double(p.x) > 500000.0;
  const CommandResult r = runCommand(
      "cull --points g.las --backend cpu --eye 500000,4200000,30 --target 500001,4200000,30",
      dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "origin  (500000, 4200000, 30)")) << r.out;
  EXPECT_TRUE(contains(r.out, "5000 in, " + std::to_string(ahead) + " kept")) << r.out;
  // The render prints its fitted camera in the file's coordinates too.
  const CommandResult render =
      runCommand("render --scene g.las --size 64x48 --out g.png", dir.string());
  ASSERT_EQ(render.exitCode, 0) << render.err;
  EXPECT_TRUE(contains(render.out, "target (500000")) << render.out;
  EXPECT_GT(drawnPixels(dir / "g.png"), 100u);
}

TEST(CliClouds, CullAttributesAddTheFilesColumns) {
  const fs::path dir = scratchDir("attributes");
  std::ofstream(dir / "c.xyz") << "x y z intensity r g b\n0 0 5 7.5 255 128 0\n0 0 -5 1 1 2 3\n";
  const CommandResult r = runCommand(
      "cull --points c.xyz --backend cpu --eye 0,0,0 --target 0,0,1 --attributes --out k.csv",
      dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readText(dir / "k.csv"), "index,x,y,z,r,g,b,intensity\n0,0,0,5,255,128,0,7.5\n");
  const CommandResult plain = runCommand(
      "cull --points c.xyz --backend cpu --eye 0,0,0 --target 0,0,1 --out p.csv", dir.string());
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  EXPECT_EQ(readText(dir / "p.csv"), "index,x,y,z\n0,0,0,5\n");
}

TEST(CliClouds, PlyHeaderOddityWarnsAndLazIsRefused) {
  const fs::path dir = scratchDir("warn");
  std::ofstream(dir / "w.ply") << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                  "property float y\nproperty float z\nbogus line\nend_header\n"
                                  "0 0 5\n";
  const CommandResult r =
      runCommand("cull --points w.ply --backend cpu --eye 0,0,0 --target 0,0,1", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "lookout: warning: w.ply:7: ignored unknown PLY header line 'bogus line'\n");
  std::ofstream(dir / "s.laz") << "LASF";
  const CommandResult laz = runCommand("render --scene s.laz", dir.string());
  EXPECT_EQ(laz.exitCode, 2);
  EXPECT_EQ(laz.err,
            "lookout: s.laz: LAZ is compressed LAS, which lookout cannot read; decompress it to "
            ".las first (e.g. pdal translate in.laz out.las)\n");
}

}  // namespace
}  // namespace lookout::test
