// Starts the built lookout binary in the background, for the tests that signal a run in flight.
// LOOKOUT_BINARY (a compile definition set by CMake) is its absolute path.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace lookout::test {

// `lookout <args>` (no shell) in `dir`, stdin from /dev/null, stdout to dir/out.txt and stderr
// to dir/err.txt; the caller waits for the pid.
pid_t spawnLookout(const std::vector<std::string>& args, const std::filesystem::path& dir);

}  // namespace lookout::test
