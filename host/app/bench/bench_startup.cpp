#include "app/bench/bench_startup.h"
#include "app/bench/bench_util.h"

#include "app/bench/bench_scene.h"
#include "app/cli/stopwatch.h"
#include "gpu/renderer.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace lookout::app {

namespace {

namespace fs = std::filesystem;

// Context, pipelines and the first frame of a small render: what a run pays before its work.
double startup(const DeviceArgs& device, const std::vector<glm::vec4>& points) {
  gpu::ViewSettings view;
  view.width = 64;
  view.height = 64;
  const auto t = Clock::now();
  gpu::Context ctx(contextOptions(device));
  gpu::Renderer renderer(ctx);
  gpu::Points cloud(ctx);
  cloud.set(points);
  renderer.run({.points = &cloud, .cull = gpu::makeCullParams(benchCamera(), 0.0f), .view = view});
  return msSince(t);
}

// This process's environment with `set` (NAME=value entries) replacing or adding those names.
std::vector<std::string> environmentWith(const std::vector<std::string>& set) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('=') + 1);
    if (std::none_of(set.begin(), set.end(),
                     [&](const std::string& s) { return s.compare(0, name.size(), name) == 0; }))
      env.push_back(entry);
  }
  env.insert(env.end(), set.begin(), set.end());
  return env;
}

// Runs this binary with no arguments in `dir` with the environment `env` and returns its wall
// time (ms), or -1 when it failed. Between fork and exec the child calls only
// async-signal-safe functions: the parent has threads (llvmpipe's).
double timeDefaultRun(const fs::path& dir, const std::vector<std::string>& env) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<char*> envp;
  for (const std::string& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  char* const argv[] = {const_cast<char*>(self.c_str()), nullptr};
  // Else the child inherits unwritten output and writes it a second time.
  std::fflush(stdout);
  std::fflush(stderr);
  const auto t = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    const int null = open("/dev/null", O_WRONLY);
    if (null < 0 || dup2(null, STDOUT_FILENO) < 0) _exit(127);
    execve(self.c_str(), argv, envp.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return msSince(t);
}

double medianOrFailed(const std::vector<double>& runs) {
  return std::all_of(runs.begin(), runs.end(), [](double v) { return v >= 0; }) ? median(runs) : -1;
}

}  // namespace

StartupBench benchStartup(const DeviceArgs& device, int runs) {
  StartupBench s;
  s.runs = runs;
  const fs::path scratch =
      fs::temp_directory_path() / ("lookout-bench-startup-" + std::to_string(getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const std::string oldXdg = std::getenv("XDG_CACHE_HOME") ? std::getenv("XDG_CACHE_HOME") : "";
  const std::string oldMesa =
      std::getenv("MESA_SHADER_CACHE_DIR") ? std::getenv("MESA_SHADER_CACHE_DIR") : "";
  setenv("XDG_CACHE_HOME", (scratch / "cache").c_str(), 1);
  setenv("MESA_SHADER_CACHE_DIR", (scratch / "mesa").c_str(), 1);
  const BenchFrustum f;
  const std::vector<glm::vec4> few = frustumPoints(1000, benchCamera(), f);
  s.coldMs = startup(device, few);
  s.cachedMs = startup(device, few);
  // lookout's pipeline cache alone: Mesa's shader cache emptied again.
  fs::remove_all(scratch / "mesa");
  s.pipelineCacheOnlyMs = startup(device, few);

  // One unmeasured run fills the caches with what the default run uses; then warm and cold
  // runs alternate, so a machine that slows down slows both alike.
  const std::vector<std::string> warm = environmentWith({});
  const std::vector<std::string> cold =
      environmentWith({"MESA_SHADER_CACHE_DISABLE=true", "LOOKOUT_PIPELINE_CACHE=0"});
  std::vector<double> warmRuns, coldRuns;
  if (timeDefaultRun(scratch, warm) >= 0) {
    for (int i = 0; i < runs; ++i) {
      std::fprintf(stderr, "\rbench: default run %d of %d...", i + 1, runs);
      warmRuns.push_back(timeDefaultRun(scratch, warm));
      coldRuns.push_back(timeDefaultRun(scratch, cold));
    }
    std::fprintf(stderr, "\n");
    s.defaultRunMs = medianOrFailed(warmRuns);
    s.defaultRunColdMs = medianOrFailed(coldRuns);
  }
  auto restore = [](const char* name, const std::string& value) {
    if (value.empty())
      unsetenv(name);
    else
      setenv(name, value.c_str(), 1);
  };
  restore("XDG_CACHE_HOME", oldXdg);
  restore("MESA_SHADER_CACHE_DIR", oldMesa);
  std::error_code ec;
  fs::remove_all(scratch, ec);
  return s;
}

void printStartupBench(const StartupBench& s) {
  const auto of = [&](double v) { return s.coldMs > 0 ? v / s.coldMs : 0.0; };
  std::printf(
      "\nstartup context + pipelines + first frame: cold %.1f ms, both caches warm %.1f ms "
      "(%.2f of cold), lookout's pipeline cache alone %.1f ms (%.2f of cold)\n",
      s.coldMs, s.cachedMs, of(s.cachedMs), s.pipelineCacheOnlyMs, of(s.pipelineCacheOnlyMs));
  if (s.defaultRunMs < 0 || s.defaultRunColdMs < 0) {
    std::printf("default `lookout` run: failed (run `lookout` to see why)\n");
    return;
  }
  std::printf("default `lookout` run, end to end, median of %d interleaved run%s each:\n", s.runs,
              s.runs == 1 ? "" : "s");
  std::printf(
      "        caches warm %.0f ms; caches disabled (MESA_SHADER_CACHE_DISABLE=true, "
      "LOOKOUT_PIPELINE_CACHE=0) %.0f ms (%.2f of warm; target <= 1000 ms)\n",
      s.defaultRunMs, s.defaultRunColdMs,
      s.defaultRunMs > 0 ? s.defaultRunColdMs / s.defaultRunMs : 0.0);
}

void addStartupJson(io::Json& j, const StartupBench& s) {
  j["startup_cold_ms"] = s.coldMs;
  j["startup_cached_ms"] = s.cachedMs;
  j["startup_cached_over_cold"] = s.coldMs > 0 ? s.cachedMs / s.coldMs : 0.0;
  j["startup_pipeline_cache_only_ms"] = s.pipelineCacheOnlyMs;
  j["default_run_ms"] = s.defaultRunMs;
  j["default_run_cold_cache_ms"] = s.defaultRunColdMs;
  j["default_runs"] = s.runs;
}

}  // namespace lookout::app
