// Nothing is written half: output goes to a temporary file beside the target, then is renamed
// over it, so a reader sees the old file or the whole new one, never a torn one.
#pragma once

#include <cstdio>
#include <functional>
#include <string>

namespace lookout::io {

// Calls write(FILE*) on "<path>.tmp.<pid>", flushes, closes and renames it to path. On any
// failure (open, write, close, rename, or write() throwing) the temp file is removed and a
// std::runtime_error names the path and the reason.
void writeAtomically(const std::string& path, const std::function<void(std::FILE*)>& write);

// Throws a one-line error if `path` could not be created (its directory is missing or not
// writable), before any expensive work is done.
void checkWritable(const std::string& path);

}  // namespace lookout::io
