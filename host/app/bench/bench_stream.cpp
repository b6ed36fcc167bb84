#include "app/bench/bench_stream.h"

#include "app/bench/bench_util.h"
#include "app/cli/stopwatch.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace lookout::app {

namespace fs = std::filesystem;

// This binary with `args` in `dir`, output to /dev/null: its wall time and peak RSS. Between
// fork and exec the child calls only async-signal-safe functions.
StreamRun runSelf(const fs::path& dir, const std::vector<std::string>& args) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<char*> argv = {const_cast<char*>(self.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  const auto t = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) return {};
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    const int null = open("/dev/null", O_WRONLY);
    if (null < 0 || dup2(null, STDOUT_FILENO) < 0) _exit(127);
    execv(self.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  struct rusage usage = {};
  if (wait4(pid, &status, 0, &usage) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return {};
  return {msSince(t), double(usage.ru_maxrss) / 1024.0};
}

namespace {

std::vector<std::string> renderArgs(const std::string& file, const char* stream) {
  return {"render", "--scene",    file,       "--stream", stream,  "--size", "1920x1080",
          "--eye",  "37,-52,-37", "--target", "0,0,0",    "--out", "out.png"};
}

StreamRun medianRun(const std::vector<StreamRun>& runs) {
  std::vector<double> ms, rss;
  for (const StreamRun& r : runs) {
    if (r.ms < 0) return {};
    ms.push_back(r.ms);
    rss.push_back(r.rssMib);
  }
  return {median(ms), median(rss)};
}

bool generate(const fs::path& dir, const std::string& name, uint64_t points) {
  std::fprintf(stderr, "bench: writing a %llu-point %s...\n", (unsigned long long)points,
               name.c_str());
  return runSelf(dir, {"gen-points", "--count", std::to_string(points), "--out", name}).ms >= 0;
}

}  // namespace

double StreamBench::pointsPerSecond(const StreamRun& r, uint64_t points) const {
  return r.ms > 0 ? double(points) / (r.ms / 1000.0) : 0;
}

double StreamBench::streamOverMemory() const {
  const double m = pointsPerSecond(memory, args.points), s = pointsPerSecond(stream, args.points);
  return m > 0 && s > 0 ? s / m : 0;
}

StreamBench benchStream(const StreamBenchArgs& args) {
  StreamBench b;
  b.args = args;
  const fs::path dir =
      fs::temp_directory_path() / ("lookout-bench-stream-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  if (generate(dir, "cloud.f32", args.points)) {
    std::vector<StreamRun> memory, stream;
    for (int k = 0; k < args.rounds; ++k) {
      std::fprintf(stderr, "bench: stream round %d of %d...\n", k + 1, args.rounds);
      // Alternating, each round starting with the other path.
      for (int i = 0; i < 2; ++i) {
        const bool streamed = (i + k) % 2 == 1;
        (streamed ? stream : memory)
            .push_back(runSelf(dir, renderArgs("cloud.f32", streamed ? "always" : "never")));
      }
    }
    b.memory = medianRun(memory);
    b.stream = medianRun(stream);
  }
  fs::remove(dir / "cloud.f32");
  if (args.bigPoints > 0 && generate(dir, "big.f32", args.bigPoints)) {
    std::fprintf(stderr, "bench: streaming the %llu-point file...\n",
                 (unsigned long long)args.bigPoints);
    b.big = runSelf(dir, renderArgs("big.f32", "always"));
  }
  fs::remove_all(dir);
  return b;
}

void printStreamBench(const StreamBench& s) {
  std::printf(
      "\nstream  a gen-points .f32 rendered at 1920x1080 by `lookout render` (a subprocess, "
      "end to end), median of %d alternating rounds:\n",
      s.args.rounds);
  std::printf("%-28s %12s %10s %14s\n", "run", "M points/s", "wall ms", "peak RSS MiB");
  const auto row = [&](const char* name, const StreamRun& r, uint64_t points) {
    if (r.ms < 0) {
      std::printf("%-28s %12s\n", name, "failed");
      return;
    }
    std::printf("%-28s %12.2f %10.0f %14.0f\n", name, s.pointsPerSecond(r, points) / 1e6, r.ms,
                r.rssMib);
  };
  const std::string m = std::to_string(s.args.points / 1000000) + "M, --stream never";
  const std::string t = std::to_string(s.args.points / 1000000) + "M, --stream always";
  row(m.c_str(), s.memory, s.args.points);
  row(t.c_str(), s.stream, s.args.points);
  if (s.args.bigPoints > 0) {
    const std::string big = std::to_string(s.args.bigPoints / 1000000) + "M, --stream always";
    row(big.c_str(), s.big, s.args.bigPoints);
  }
  std::printf(
      "stream / memory %.2f   (points/s ratio on the %lluM file: > 1 streaming is faster; "
      "target >= 0.8)\n",
      s.streamOverMemory(), (unsigned long long)(s.args.points / 1000000));
}

void addStreamJson(io::Json& j, const StreamBench& s) {
  j["stream_over_memory"] = s.streamOverMemory() > 0 ? io::Json(s.streamOverMemory()) : nullptr;
  const StreamRun& peak = s.args.bigPoints > 0 ? s.big : s.stream;
  j["stream_peak_rss_mb"] = peak.ms >= 0 ? io::Json(peak.rssMib) : nullptr;
  j["stream"] = {{"points", s.args.points},  {"big_points", s.args.bigPoints},
                 {"memory_ms", s.memory.ms}, {"memory_rss_mib", s.memory.rssMib},
                 {"stream_ms", s.stream.ms}, {"stream_rss_mib", s.stream.rssMib},
                 {"big_ms", s.big.ms},       {"big_rss_mib", s.big.rssMib}};
}

}  // namespace lookout::app
