// Runs the built lookout binary with arguments and captures what it did, for the CLI tests.
// LOOKOUT_BINARY (a compile definition set by CMake) is its absolute path. The arguments go
// through /bin/sh, so they may be quoted as on a command line.
#pragma once

#include <string>

namespace lookout::test {

struct CommandResult {
  int exitCode;  // the exit status; 128 + the signal number if it was killed by one
  std::string out, err;
};

// 'text' for /bin/sh, with any ' inside closed, escaped and reopened.
std::string shellQuote(const std::string& text);

// Runs `lookout <args>` (args are shell words, quoted as on a command line), in `workDir` if it
// is not empty, with stdin from /dev/null.
CommandResult runCommand(const std::string& args, const std::string& workDir = "");

// Runs `command` as a user would type it at a shell in `dir` (so it may run anything), stdout and
// stderr together in `out`, stdin from /dev/null; killed by timeout(1) after `timeoutSeconds`.
CommandResult runShell(const std::string& command, const std::string& dir,
                       int timeoutSeconds = 300);

}  // namespace lookout::test
