// render --stream: a point file streamed chunk by chunk gives the PNG of the file loaded whole
// (with its colours, with the depth ramp, across chunk seams), and what cannot be streamed is
// refused with a line naming the option.
#include "support/files.h"
#include "support/run_command.h"
#include "support/scratch.h"
#include "support/spawn_lookout.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

const char* kCamera = "--eye 37,-52,-37 --target 0,0,0 --size 160x90 --validate";

TEST(CliStream, AStreamedFileGivesThePngOfTheWholeFile) {
  const fs::path dir = scratchDir("same");
  for (const char* file : {"c.ply --colors", "d.f32"}) {
    const std::string name = std::string(file).substr(0, 5);
    ASSERT_EQ(
        runCommand("gen-points --count 33333 --out " + std::string(file), dir.string()).exitCode,
        0);
    const CommandResult whole = runCommand(
        "render --scene " + name + " " + kCamera + " --stream never --out whole.png", dir.string());
    ASSERT_EQ(whole.exitCode, 0) << whole.err;
    // 7 chunks of 5000 points (the last one short): six seams.
    setenv("LOOKOUT_STREAM_CHUNK_POINTS", "5000", 1);
    const CommandResult streamed =
        runCommand("render --scene " + name + " " + kCamera + " --stream always --out streamed.png",
                   dir.string());
    unsetenv("LOOKOUT_STREAM_CHUNK_POINTS");
    ASSERT_EQ(streamed.exitCode, 0) << streamed.err;
    EXPECT_NE(streamed.out.find("stream  7 chunks"), std::string::npos) << streamed.out;
    EXPECT_NE(streamed.out.find("33333 in, 33333 kept"), std::string::npos) << streamed.out;
    EXPECT_EQ(readText(dir / "whole.png"), readText(dir / "streamed.png")) << name;
  }
}

TEST(CliStream, AStreamedCullWritesTheRowsOfTheWholeFile) {
  const fs::path dir = scratchDir("cull");
  ASSERT_EQ(runCommand("gen-points --count 33333 --colors --out c.las", dir.string()).exitCode, 0);
  const std::string cull = "cull --points c.las --attributes --validate --pitch -30 ";
  const CommandResult whole = runCommand(cull + "--stream never --out whole.csv", dir.string());
  ASSERT_EQ(whole.exitCode, 0) << whole.err;
  setenv("LOOKOUT_STREAM_CHUNK_POINTS", "5000", 1);
  const CommandResult streamed =
      runCommand(cull + "--stream always --out streamed.csv --stats s.json", dir.string());
  unsetenv("LOOKOUT_STREAM_CHUNK_POINTS");
  ASSERT_EQ(streamed.exitCode, 0) << streamed.err;
  EXPECT_NE(streamed.out.find("streamed in 7 chunks"), std::string::npos) << streamed.out;
  const std::string rows = readText(dir / "whole.csv");
  EXPECT_GT(std::count(rows.begin(), rows.end(), '\n'), 1000);
  EXPECT_EQ(rows.substr(0, rows.find('\n')), "index,x,y,z,r,g,b,intensity,classification");
  EXPECT_EQ(rows, readText(dir / "streamed.csv"));
  EXPECT_TRUE(fs::exists(dir / "s.json"));
}

TEST(CliStream, WhatCannotBeStreamedIsRefusedNamingTheOption) {
  const fs::path dir = scratchDir("refused");
  ASSERT_EQ(runCommand("gen-points --count 1000 --out p.ply --colors", dir.string()).exitCode, 0);
  std::ofstream(dir / "walk.path") << "forward 1\n";
  CommandResult r =
      runCommand("render --scene p.ply --stream always --path walk.path --out f.png", dir.string());
  EXPECT_EQ(r.exitCode, 64) << r.err;
  EXPECT_NE(r.err.find("--stream always"), std::string::npos) << r.err;
  r = runCommand("render --scene p.ply --stream always --color height --out f.png", dir.string());
  EXPECT_EQ(r.exitCode, 64) << r.err;
  EXPECT_NE(r.err.find("--color height"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "f.png"));
  r = runCommand("render --scene p.ply --stream sometimes --out f.png", dir.string());
  EXPECT_EQ(r.exitCode, 64);
}

// SIGINT while the chunks stream: the chunk in flight finishes, nothing is written (no PNG, no
// --stats, no temp file), and the exit code is 130.
TEST(CliStream, ASignalDuringTheStreamStopsWithNothingWritten) {
  const fs::path dir = scratchDir("signal");
  ASSERT_EQ(runCommand("gen-points --count 400000 --out p.f32", dir.string()).exitCode, 0);
  setenv("LOOKOUT_STREAM_CHUNK_POINTS", "100", 1);  // 4000 chunks: seconds of streaming
  const pid_t pid = spawnLookout({"render", "--scene", "p.f32", "--stream", "always", "--size",
                                  "32x24", "--out", "s.png", "--stats", "s.json"},
                                 dir);
  unsetenv("LOOKOUT_STREAM_CHUNK_POINTS");
  // The progress lines are flushed one by one: the stream is under way at "chunk   3/".
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (readText(dir / "out.txt").find("chunk   3/4000") == std::string::npos &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string err = readText(dir / "err.txt");
  EXPECT_NE(err.find("lookout: stopped by SIGINT after "), std::string::npos) << err;
  EXPECT_NE(err.find(" of 4000 chunks; wrote nothing"), std::string::npos) << err;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    EXPECT_TRUE(f == "p.f32" || f == "out.txt" || f == "err.txt") << "written: " << f;
  }
}

}  // namespace
}  // namespace lookout::test
