#include "support/run_command.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#ifndef LOOKOUT_BINARY
#error "LOOKOUT_BINARY must be defined as the absolute path of the lookout binary"
#endif

namespace lookout::test {

std::string shellQuote(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

CommandResult runCommand(const std::string& args, const std::string& workDir) {
  // stdout through the pipe, stderr to a temp file: both whole, neither interleaved.
  const char* tmp = std::getenv("TMPDIR");
  std::string errPath = std::string(tmp && *tmp ? tmp : "/tmp") + "/lookout_stderr_XXXXXX";
  const int fd = mkstemp(errPath.data());
  if (fd < 0) throw std::runtime_error("runCommand: mkstemp " + errPath + " failed");
  close(fd);
  std::string cmd =
      shellQuote(LOOKOUT_BINARY) + " " + args + " 2>" + shellQuote(errPath) + " </dev/null";
  if (!workDir.empty()) cmd = "cd " + shellQuote(workDir) + " && " + cmd;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) {
    unlink(errPath.c_str());
    throw std::runtime_error("runCommand: popen failed for: " + cmd);
  }
  CommandResult result{-1, "", ""};
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) result.out.append(buf, n);
  const int status = pclose(pipe);
  std::ifstream errFile(errPath, std::ios::binary);
  std::ostringstream err;
  err << errFile.rdbuf();
  result.err = err.str();
  unlink(errPath.c_str());
  if (status == -1) throw std::runtime_error("runCommand: pclose failed for: " + cmd);
  if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.exitCode = 128 + WTERMSIG(status);
  return result;
}

CommandResult runShell(const std::string& command, const std::string& dir, int timeoutSeconds) {
  const std::string sh = "cd " + shellQuote(dir) + " && timeout " + std::to_string(timeoutSeconds) +
                         " sh -c " + shellQuote(command) + " 2>&1 </dev/null";
  CommandResult r{-1, "", ""};
  FILE* pipe = popen(sh.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) r.out.append(buf, n);
  const int status = pclose(pipe);
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  return r;
}

}  // namespace lookout::test
