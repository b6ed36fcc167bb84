// The command line a newcomer guesses: `lookout FILE`, `lookout render FILE`, `lookout help`,
// `lookout --version`, the messages for a missing, unsupported or unknown file, plain option
// values in --help, and the hint for a scene that would come out nearly invisible.
#include "support/files.h"
#include "support/run_command.h"
#include "support/scratch.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

TEST(CliNewcomer, AFileAloneOrAfterRenderIsTheScene) {
  const fs::path dir = scratchDir("positional");
  std::ofstream(dir / "p.xyz") << "0 0 5\n1 0 5\n0 1 5\n";
  for (const std::string args :
       {"p.xyz --size 32x24 --out a.png", "render p.xyz --size 32x24 --out b.png"}) {
    const CommandResult r = runCommand(args, dir.string());
    ASSERT_EQ(r.exitCode, 0) << args << ": " << r.err;
    EXPECT_TRUE(contains(r.out, "points  ") || contains(r.out, "p.xyz")) << r.out;
  }
  EXPECT_TRUE(fs::exists(dir / "a.png") && fs::exists(dir / "b.png"));
  const CommandResult both = runCommand("render p.xyz --scene grid --out c.png", dir.string());
  EXPECT_EQ(both.exitCode, 64);
  EXPECT_TRUE(contains(both.err, "not both")) << both.err;
}

TEST(CliNewcomer, HelpAndVersion) {
  const CommandResult help = runCommand("help");
  ASSERT_EQ(help.exitCode, 0) << help.err;
  EXPECT_TRUE(contains(help.out, "draws point clouds and meshes")) << help.out;
  const CommandResult render = runCommand("help render");
  ASSERT_EQ(render.exitCode, 0) << render.err;
  EXPECT_EQ(render.out.rfind("Draw a point cloud, a mesh", 0), 0u) << render.out;
  EXPECT_TRUE(contains(render.out, "--stream auto|always|never")) << render.out;
  EXPECT_FALSE(contains(render.out, "value in {")) << "CLI11's transformer text";
  EXPECT_EQ(runCommand("help no-such").exitCode, 64);
  const CommandResult version = runCommand("--version");
  ASSERT_EQ(version.exitCode, 0) << version.err;
  EXPECT_EQ(version.out.rfind("lookout 0.", 0), 0u) << version.out;
  EXPECT_TRUE(contains(version.out, "device    ")) << version.out;
  EXPECT_TRUE(contains(version.out, "Assimp ")) << version.out;
}

TEST(CliNewcomer, MissingUnsupportedAndUnknownFilesSaySo) {
  const fs::path dir = scratchDir("files");
  std::ofstream(dir / "scan.e57") << "x";
  std::ofstream(dir / "scan.laz") << "x";
  std::ofstream(dir / "model.abc") << "x";
  const struct {
    const char* args;
    int exitCode;
    const char* says;
  } cases[] = {
      {"render nope.ply", 64, "lookout: --scene: no such file: nope.ply"},
      {"render scan.e57", 2, "E57"},
      {"render scan.laz", 2, "pdal translate"},
      {"model.abc", 64, "'.abc' is not a format lookout reads; it reads points (.ply .las .pcd"},
  };
  for (const auto& c : cases) {
    const CommandResult r = runCommand(c.args, dir.string());
    EXPECT_EQ(r.exitCode, c.exitCode) << c.args << ": " << r.err;
    EXPECT_TRUE(contains(r.err, c.says)) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(CliNewcomer, AFaintSceneGetsAHint) {
  const fs::path dir = scratchDir("faint");
  std::ofstream(dir / "few.xyz") << "0 0 5\n1 0 5\n0 1 5\n";
  const CommandResult few =
      runCommand("render few.xyz --point-size 1 --size 64x48 --out f.png", dir.string());
  ASSERT_EQ(few.exitCode, 0) << few.err;
  EXPECT_TRUE(contains(few.out, "hint    3 points at point size 1")) << few.out;
  EXPECT_TRUE(contains(few.out, "--point-size")) << few.out;
  std::ofstream many(dir / "many.xyz");
  for (int i = 0; i < 2000; ++i) many << i % 50 << ' ' << i / 50 << " 5\n";
  many.close();
  const CommandResult ok = runCommand("render many.xyz --size 64x48 --out m.png", dir.string());
  ASSERT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_FALSE(contains(ok.out, "hint ")) << ok.out;
}

}  // namespace
}  // namespace lookout::test
