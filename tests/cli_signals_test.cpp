// SIGINT and SIGTERM during `cull` and `verify` (render's are in cli_errors_test.cpp): the
// command stops at its next check, leaves no output and no temp file, says where it stopped and
// exits 128 + the signal. Each test waits for a point the process cannot pass before the signal
// is sent (a FIFO it reads or writes, or its handlers shown in /proc), so none depends on timing.
#include "support/files.h"
#include "support/run_command.h"
#include "support/scratch.h"
#include "support/spawn_lookout.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

// Whether `pid` has a handler for `sig` (the SigCgt mask of /proc/PID/status).
bool catches(pid_t pid, int sig) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("SigCgt:", 0) == 0)
      return (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1;
  return false;
}

// The exit code of `pid` (it must exit, not be killed).
int exitCodeOf(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  if (!WIFEXITED(status)) return 1000 + WTERMSIG(status);
  return WEXITSTATUS(status);
}

bool hasTempFile(const fs::path& dir) {
  for (const std::string& f : filesIn(dir))
    if (f.find(".tmp.") != std::string::npos) return true;
  return false;
}

// The point file is a FIFO: lookout opens it (its handlers are installed by then) and reads
// until the writer closes, so the signal surely arrives during the load. The cull stops after
// the load, before any output is opened.
TEST(CliSignals, ASignalDuringCullsLoadWritesNothing) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path dir = scratchDir(sig == SIGINT ? "cull_load_int" : "cull_load_term");
    ASSERT_EQ(mkfifo((dir / "points.xyz").c_str(), 0644), 0);
    // The default --stream auto: a FIFO is not opened to look for a header first, which would
    // take the data the load then waits for.
    const pid_t pid = spawnLookout(
        {"cull", "--points", "points.xyz", "--out", "kept.csv", "--stats", "s.json"}, dir);
    const int fd = open((dir / "points.xyz").c_str(), O_WRONLY);  // returns once lookout opened it
    ASSERT_GE(fd, 0);
    const std::string rows = "-2 0 2\n0 0 0\n-3 1 3\n";
    ASSERT_EQ(write(fd, rows.data(), rows.size()), ssize_t(rows.size()));
    kill(pid, sig);
    ASSERT_EQ(write(fd, rows.data(), rows.size()), ssize_t(rows.size()));
    close(fd);
    EXPECT_EQ(exitCodeOf(pid), 128 + sig);
    const std::string err = readText(dir / "err.txt");
    EXPECT_NE(err.find(std::string("lookout: stopped by ") +
                       (sig == SIGINT ? "SIGINT" : "SIGTERM") + "; wrote nothing"),
              std::string::npos)
        << err;
    EXPECT_EQ(filesIn(dir), (std::set<std::string>{"points.xyz", "out.txt", "err.txt"}));
  }
}

// --stats is a FIFO: the CSV's temp file exists while lookout waits for a reader of the stats.
// The signal comes then; the stop removes the temp file and renames nothing into place.
TEST(CliSignals, ASignalWhileCullsOutputsAreOpenRemovesTheTempFile) {
  const fs::path dir = scratchDir("cull_outputs");
  std::ofstream(dir / "points.xyz") << "-2 0 2\n0 0 0\n-3 1 3\n1 0 -1\n";
  ASSERT_EQ(mkfifo((dir / "stats.fifo").c_str(), 0644), 0);
  const pid_t pid = spawnLookout({"cull", "--points", "points.xyz", "--backend", "cpu", "--out",
                                  "kept.csv", "--stats", "stats.fifo"},
                                 dir);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!hasTempFile(dir) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(hasTempFile(dir));
  kill(pid, SIGINT);
  const int fd = open((dir / "stats.fifo").c_str(), O_RDONLY);  // lets lookout's open return
  ASSERT_GE(fd, 0);
  char buf[4096];
  while (read(fd, buf, sizeof buf) > 0) {
  }
  close(fd);
  EXPECT_EQ(exitCodeOf(pid), 130);
  const std::string err = readText(dir / "err.txt");
  EXPECT_NE(err.find("lookout: stopped by SIGINT; wrote nothing"), std::string::npos) << err;
  EXPECT_EQ(filesIn(dir),
            (std::set<std::string>{"points.xyz", "stats.fifo", "out.txt", "err.txt"}));
}

// verify compares chunk by chunk; 2^32 points in chunks of 2^16 would take hours, so the signal
// surely comes in the middle. It stops after the chunk in flight and says how far it got.
TEST(CliSignals, ASignalDuringVerifyStopsBetweenChunks) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path dir = scratchDir(sig == SIGINT ? "verify_int" : "verify_term");
    const pid_t pid = spawnLookout({"verify", "--count", "4294967296", "--chunk", "65536"}, dir);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!catches(pid, sig) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_TRUE(catches(pid, sig));
    kill(pid, sig);
    EXPECT_EQ(exitCodeOf(pid), 128 + sig);
    const std::string err = readText(dir / "err.txt");
    EXPECT_NE(err.find(std::string("lookout: stopped by ") +
                       (sig == SIGINT ? "SIGINT" : "SIGTERM") + " after "),
              std::string::npos)
        << err;
    EXPECT_NE(err.find(" of 65536 chunks of the points ("), std::string::npos) << err;
    EXPECT_NE(err.find("compared, all matched); wrote nothing"), std::string::npos) << err;
    EXPECT_EQ(readText(dir / "out.txt"), "");  // no MATCH line for a comparison not made
    EXPECT_EQ(filesIn(dir), (std::set<std::string>{"out.txt", "err.txt"}));
  }
}

}  // namespace
}  // namespace lookout::test
