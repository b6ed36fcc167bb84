#include "support/scratch.h"

#ifndef LOOKOUT_TEST_OUT
#error "LOOKOUT_TEST_OUT must be defined as the test build directory"
#endif

namespace lookout::test {

namespace fs = std::filesystem;

namespace {

// The running test binary's file name, whether ctest or a person at the shell started it.
std::string programName() {
  return fs::read_symlink("/proc/self/exe").filename().string();
}

}  // namespace

fs::path scratchDir(const std::string& name) {
  fs::path dir = fs::path(LOOKOUT_TEST_OUT) / "scratch" / programName() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path scratchFile(const std::string& dir, const std::string& name) {
  const fs::path d = fs::path(LOOKOUT_TEST_OUT) / dir;
  fs::create_directories(d);
  return d / name;
}

}  // namespace lookout::test
