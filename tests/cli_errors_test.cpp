// The exit-code rule as a hostile user meets it: every usage error exits 64 with one
// "lookout: " line naming the option, CLI11's own parse errors included; every runtime error
// exits 2 with one line; neither leaves an output file behind, and a run that fails after some
// work leaves only whole outputs and says which.
#include "io/png_write.h"
#include "support/files.h"
#include "support/run_command.h"
#include "support/scratch.h"
#include "support/spawn_lookout.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

size_t lines(const std::string& s) {
  return size_t(std::count(s.begin(), s.end(), '\n'));
}

struct Case {
  const char* args;
  const char* says;  // a part of the one line
};

// Each case: the exit code, one line "lookout: ..." containing `says`, nothing on stdout, and no
// file created in the working directory (which holds only the inputs).
void expectRefused(const fs::path& dir, int exitCode, const Case& c) {
  const std::set<std::string> before = filesIn(dir);
  const CommandResult r = runCommand(c.args, dir.string());
  EXPECT_EQ(r.exitCode, exitCode) << c.args << "\n" << r.err;
  EXPECT_EQ(lines(r.err), 1u) << c.args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("lookout: ", 0), 0u) << c.args << "\n" << r.err;
  EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
  EXPECT_EQ(r.out, "") << c.args;
  EXPECT_EQ(filesIn(dir), before) << c.args;
}

TEST(CliErrors, UsageErrorsExit64InOneLineNamingTheOption) {
  const fs::path dir = scratchDir("usage");
  std::ofstream(dir / "p.xyz") << "0 0 5\n";
  const Case cases[] = {
      // CLI11's own: unknown options, malformed numbers, missing or extra values.
      {"render --bogus 1", "--bogus"},
      {"render --fov abc", "--fov"},
      {"render --size", "--size"},
      {"explain --yaw 1 2", "2"},
      {"cull --out x.csv", "--points"},
      {"frobnicate", "frobnicate"},
      {"render --eye 1,2", "--eye: expected x,y,z, got '1,2'"},
      {"render --observer sideways", "--observer"},
      {"render --raster warp", "--raster"},
      // lookout's own checks of values that parse.
      {"render --size 0x5", "--size: expected WxH"},
      {"render --fov 200", "--fov: expected degrees in (0, 180)"},
      {"render --near 5 --far 1", "--near/--far"},
      {"render --tolerance nan", "--tolerance: expected a finite number"},
      {"render --point-size 100", "--point-size"},
      {"render --draw-path sideways", "--draw-path"},
      {"render --scene nosuch", "--scene: no such file: nosuch"},
      {"render --scene cloud:0", "--scene: cloud:N"},
      {"render --scene lattice --mesh x.obj", "--mesh"},
      {"render --eye 1,1,1 --target 1,1,1", "--eye/--target/--world-up"},
      {"render --world-up 0,0,0", "--eye/--target/--world-up"},
      {"render --forward 1e308 --forward 1e308", "--forward"},
      {"cull --points p.xyz --backend fpga", "--backend: expected gpu or cpu, got 'fpga'"},
      {"cull --points p.xyz --tolerance inf", "--tolerance"},
      {"cull --points p.xyz --mode frustum --aspect 0", "--aspect"},
      {"verify --count 0", "--count: expected 1..4294967296, got 0"},
      {"verify --chunk 0", "--chunk: expected"},
      {"verify --count -1", "--count: expected a whole number, got '-1'"},
      {"verify --kernel warp", "--kernel: expected both, lanes or subgroups, got 'warp'"},
      {"bench --repeat 0", "--repeat: expected 1..1000, got 0"},
      {"bench --count 0", "--count"},
  };
  for (const Case& c : cases) expectRefused(dir, 64, c);
}

TEST(CliErrors, RuntimeErrorsExit2InOneLine) {
  const fs::path dir = scratchDir("runtime");
  fs::create_directories(dir / "adir");
  std::ofstream(dir / "nan.obj") << "v 0 0 0\nv 1 0 0\n# a comment\nv 0 nan 0\nf 1 2 3\n";
  std::ofstream(dir / "short.obj") << "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir / "word.obj") << "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n";
  const Case cases[] = {
      {"cull --points missing.xyz", "missing.xyz: cannot open: No such file or directory"},
      {"cull --points adir", "adir: is a directory, not a file"},
      {"render --path adir", "adir: is a directory, not a file"},
      {"render --scene objects --mesh adir", "adir: is a directory, not a file"},
      {"render --scene adir", "--scene: 'adir' is a directory"},
      // Assimp's reasons (its OBJ reader reads a word or a missing coordinate as 0, so the face
      // then names a vertex that is not there).
      {"render --scene nan.obj", "nan.obj: vertex 3 is not a finite position"},
      {"render --scene short.obj", "short.obj: OBJ: vertex index out of range"},
      {"render --scene word.obj", "word.obj: OBJ: vertex index out of range"},
      {"render --out /nonexistent-dir/x.png", "/nonexistent-dir"},
      {"render --out adir", "cannot write 'adir': it is a directory"},
      {"render --device no-such-gpu", "no-such-gpu"},
  };
  for (const Case& c : cases) expectRefused(dir, 2, c);
}

// A path longer than one run renders is refused up front, naming the line where it goes over.
TEST(CliErrors, APathOfTooManyFramesIsRefusedBeforeAnyWork) {
  const fs::path dir = scratchDir("toolong");
  std::ofstream path(dir / "long.path");
  path << "yaw 1\n";
  for (int i = 0; i < 11; ++i) path << "frames 100000\n";
  path.close();
  expectRefused(dir, 2,
                {"render --path long.path --stats s.json",
                 "long.path:11: the path reaches 1000001 frames here; one run renders at most "
                 "1000000"});
}

// Outputs that succeed or fail together: the stats are not written when the main output fails.
TEST(CliErrors, AFailedOutputLeavesNoStats) {
  const fs::path dir = scratchDir("together");
  std::ofstream(dir / "p.xyz") << "0 0 5\n1 2 3\n";
  for (const char* args : {"cull --points p.xyz --backend cpu --out /dev/full --stats s.json",
                           "render --size 16x16 --out /dev/full --stats s.json"}) {
    const CommandResult r = runCommand(args, dir.string());
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("lookout: cannot write '/dev/full': No space left on device"),
              std::string::npos)
        << args << "\n"
        << r.err;
    EXPECT_EQ(filesIn(dir), std::set<std::string>{"p.xyz"}) << args;
  }
}

// Frame 3's name is taken by a directory: the run stops there, names the frames it wrote, and
// leaves them whole; no stats and no temp file.
TEST(CliErrors, APathThatFailsMidwayNamesTheFramesItWrote) {
  const fs::path dir = scratchDir("midway");
  std::ofstream(dir / "walk.path") << "yaw 1\nframes 4\n";
  fs::create_directories(dir / "f_0003.png");
  const CommandResult r =
      runCommand("render --size 16x16 --path walk.path --out f.png --stats s.json", dir.string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("cannot write 'f_0003.png': it is a directory"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(at frame 3 of 5); wrote 2 frames, f_0001.png .. f_0002.png"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(filesIn(dir),
            (std::set<std::string>{"walk.path", "f_0001.png", "f_0002.png", "f_0003.png"}));
  for (const char* f : {"f_0001.png", "f_0002.png"})
    EXPECT_EQ(io::readPng((dir / f).string()).width, 16u);
}

TEST(CliErrors, StdoutAsTheOutputGetsThePngAndTheReportGoesToStderr) {
  const fs::path dir = scratchDir("stdout");
  const CommandResult r = runCommand("render --size 24x16 --out /dev/stdout", dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const io::PngImage png = io::decodePng(
      std::span(reinterpret_cast<const uint8_t*>(r.out.data()), r.out.size()), "stdout");
  EXPECT_EQ(png.width, 24u);
  EXPECT_NE(r.err.find("wrote   /dev/stdout"), std::string::npos) << r.err;
  EXPECT_TRUE(filesIn(dir).empty());
}

// --- signals ---------------------------------------------------------------------------------

// SIGINT and SIGTERM in the middle of a path: the frame in flight is finished, no temp file is
// left, what was written is said, and the exit code is 128 + the signal.
TEST(CliErrors, ASignalDuringAPathStopsCleanly) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path dir = scratchDir(sig == SIGINT ? "sigint" : "sigterm");
    std::ofstream(dir / "walk.path") << "yaw 0.1\nframes 5000\n";
    const pid_t pid = spawnLookout(
        {"render", "--size", "32x24", "--path", "walk.path", "--out", "w.png", "--stats", "s.json"},
        dir);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!fs::exists(dir / "w_0003.png") && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_TRUE(fs::exists(dir / "w_0003.png"));
    kill(pid, sig);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    const std::string err = readText(dir / "err.txt");
    EXPECT_NE(err.find(sig == SIGINT ? "lookout: stopped by SIGINT after frame "
                                     : "lookout: stopped by SIGTERM after frame "),
              std::string::npos)
        << err;
    // Every frame file is whole, numbered from 1 with no gap, and the count is the one reported.
    size_t frames = 0;
    for (const std::string& f : filesIn(dir)) {
      EXPECT_EQ(f.find(".tmp."), std::string::npos) << "temp file left: " << f;
      if (f.starts_with("w_")) ++frames;
    }
    EXPECT_FALSE(fs::exists(dir / "s.json"));
    char last[32];
    std::snprintf(last, sizeof last, "w_%04zu.png", frames);
    EXPECT_NE(err.find("wrote " + std::to_string(frames) + " frames, w_0001.png .. " + last),
              std::string::npos)
        << err;
    for (size_t i = 1; i <= frames; ++i) {
      std::snprintf(last, sizeof last, "w_%04zu.png", i);
      EXPECT_EQ(io::readPng((dir / last).string()).width, 32u) << last;
    }
  }
}

// A temp file whose process is gone is debris; the next run over the same names removes it.
TEST(CliErrors, StaleTempFilesOfDeadProcessesAreRemovedByTheNextRun) {
  const fs::path dir = scratchDir("stale");
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // its pid now names no process
  const std::string dead = std::to_string(child);
  const std::string alive = std::to_string(getpid());
  for (const std::string& name :
       {"w_0031.png.tmp." + dead, "w_0031.png.tmp." + alive, "one.png.tmp." + dead,
        "s.json.tmp." + dead, "other_0001.png.tmp." + dead})
    std::ofstream(dir / name) << "truncated";
  std::ofstream(dir / "walk.path") << "yaw 1\n";
  ASSERT_EQ(runCommand("render --size 8x8 --path walk.path --out w.png", dir.string()).exitCode, 0);
  ASSERT_EQ(runCommand("render --size 8x8 --out one.png --stats s.json", dir.string()).exitCode, 0);
  EXPECT_EQ(filesIn(dir),
            (std::set<std::string>{"walk.path", "w_0001.png", "one.png", "s.json",
                                   "w_0031.png.tmp." + alive, "other_0001.png.tmp." + dead}));
}

}  // namespace
}  // namespace lookout::test
