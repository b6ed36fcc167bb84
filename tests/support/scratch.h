// Where a test writes its files: below the test build directory, in scratch/BINARY/ for the
// directories of scratchDir.
#pragma once

#include <filesystem>
#include <string>

namespace lookout::test {

// An empty directory `name` of this test binary's (emptied if an earlier run left it): the
// binary's own folder keeps two test programs that use the same name apart.
std::filesystem::path scratchDir(const std::string& name);

// The path of `name` in the directory `dir` below the test build directory, which is created;
// nothing is emptied, so the file may be left from an earlier run.
std::filesystem::path scratchFile(const std::string& dir, const std::string& name);

}  // namespace lookout::test
