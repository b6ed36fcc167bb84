// The whole of an input file, whatever its path names (docs/conventions.md, "Inputs"): a
// regular file is read by its size; a FIFO, a character device or another stream is read to its
// end, up to a limit, waiting a bounded time for each piece of data; a directory, a block
// device or a stream without an end is refused. Every loader of user files reads through here:
// point files, spheres, OBJ meshes, camera paths.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lookout::io {

struct InputLimits {
  uint64_t streamBytes = uint64_t(1) << 30;  // at most this much from a stream (1 GiB)
  int waitSeconds = 30;                      // a stream silent this long (no writer) is refused
};

// what() is "<path>: <reason>"; `reason` alone is for callers with their own error format.
struct InputError : std::runtime_error {
  InputError(const std::string& path_, const std::string& reason_)
      : std::runtime_error(path_ + ": " + reason_), path(path_), reason(reason_) {}
  std::string path, reason;
};

// The bytes, in a buffer that is not zero-filled first (that memset cost 15% of a point load).
struct InputBytes {
  std::unique_ptr<std::byte[]> data;
  size_t size = 0;
  std::span<const std::byte> bytes() const { return {data.get(), size}; }
  std::string_view text() const { return {reinterpret_cast<const char*>(data.get()), size}; }
};

// Throws InputError: cannot open, a directory, a block device or socket, a stream longer than
// limits.streamBytes or silent for limits.waitSeconds, a read error, or a buffer that cannot be
// allocated (the reason names the size).
InputBytes readInput(const std::string& path, const InputLimits& limits = {});

}  // namespace lookout::io
