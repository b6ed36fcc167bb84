#include "io/read_input.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <new>

namespace lookout::io {

namespace {

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

// A corrupt or enormous input must end in a sentence, not std::bad_alloc.
std::unique_ptr<std::byte[]> allocate(const std::string& path, uint64_t size) {
  try {
    return std::make_unique_for_overwrite<std::byte[]>(size_t(size));
  } catch (const std::bad_alloc&) {
    throw InputError(path, "cannot allocate " + std::to_string(size) + " bytes to read it");
  }
}

std::string kindOf(mode_t mode) {
  return S_ISDIR(mode)    ? "is a directory, not a file"
         : S_ISBLK(mode)  ? "is a block device, not a file"
         : S_ISSOCK(mode) ? "is a socket, not a file"
                          : "is not a file";
}

// To the end, the buffer doubling from `capacity` up to one byte past `limit`. A regular file
// starts at its size plus one byte (to see the end without growing); a pipe, FIFO or device
// waits a bounded time for each piece of data.
InputBytes readToEnd(const std::string& path, int fd, uint64_t capacity, uint64_t limit,
                     int waitSeconds) {
  InputBytes in{allocate(path, capacity)};
  for (;;) {
    if (in.size == capacity) {
      if (capacity > limit)
        throw InputError(path, "a stream of more than " + std::to_string(limit) +
                                   " bytes with no end in sight (lookout reads at most that "
                                   "from a pipe or device; save it to a file)");
      capacity = std::min(2 * capacity, limit + 1);
      auto bigger = allocate(path, capacity);
      std::memcpy(bigger.get(), in.data.get(), in.size);
      in.data = std::move(bigger);
    }
    if (waitSeconds > 0) {
      pollfd p{fd, POLLIN, 0};
      const int ready = ::poll(&p, 1, waitSeconds * 1000);
      if (ready < 0 && errno == EINTR) continue;
      if (ready < 0)
        throw InputError(path, std::string("cannot wait for data: ") + std::strerror(errno));
      if (ready == 0)
        throw InputError(path, "no data and no end for " + std::to_string(waitSeconds) +
                                   " s (a FIFO with no writer?)");
    }
    const ssize_t n = ::read(fd, in.data.get() + in.size, size_t(capacity - in.size));
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) throw InputError(path, std::string("cannot read: ") + std::strerror(errno));
    if (n == 0) return in;  // the end (a FIFO's writer closed it)
    in.size += size_t(n);
  }
}

}  // namespace

InputBytes readInput(const std::string& path, const InputLimits& limits) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, with no limit.
  Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  struct stat st;
  if (::fstat(f.fd, &st) != 0)
    throw InputError(path, std::string("cannot read: ") + std::strerror(errno));
  if (S_ISREG(st.st_mode)) {
    const uint64_t size = uint64_t(st.st_size);
    return readToEnd(path, f.fd, size + 1, std::max(size, limits.streamBytes), 0);
  }
  if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode))
    return readToEnd(path, f.fd, std::min<uint64_t>(1 << 16, limits.streamBytes + 1),
                     limits.streamBytes, std::max(limits.waitSeconds, 1));
  throw InputError(path, kindOf(st.st_mode));
}

}  // namespace lookout::io
