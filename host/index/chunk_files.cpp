#include "index/chunk_files.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace lookout::index {

namespace {

[[noreturn]] void fail(const char* what, const std::string& path, int error) {
  throw std::runtime_error(std::string("cannot ") + what + " '" + path +
                           "': " + std::strerror(error));
}

}  // namespace

ChunkFiles::ChunkFiles(std::string dir, size_t chunks, size_t bufferBytes)
    : dir_(std::move(dir)),
      perBuffer_(std::max<size_t>(bufferBytes / std::max<size_t>(chunks, 1), 65536) /
                 sizeof(IndexPoint)),
      buffers_(chunks) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) fail("make", dir_, ec.value());
  for (std::vector<IndexPoint>& b : buffers_) b.reserve(perBuffer_);
}

ChunkFiles::~ChunkFiles() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::string ChunkFiles::path(size_t chunk) const {
  return dir_ + "/" + std::to_string(chunk) + ".points";
}

void ChunkFiles::flush(size_t chunk) {
  std::vector<IndexPoint>& b = buffers_[chunk];
  if (b.empty()) return;
  // Opened for each flush: thousands of chunks would pass the open-file limit.
  const std::string p = path(chunk);
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0600);
  if (fd < 0) fail("write", p, errno);
  const char* at = reinterpret_cast<const char*>(b.data());
  size_t left = b.size() * sizeof(IndexPoint);
  while (left > 0) {
    const ssize_t n = ::write(fd, at, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail("write", p, e);
    }
    at += n;
    left -= size_t(n);
  }
  if (::close(fd) != 0) fail("write", p, errno);
  b.clear();
}

void ChunkFiles::flushAll() {
  for (size_t c = 0; c < buffers_.size(); ++c) flush(c);
  for (std::vector<IndexPoint>& b : buffers_) std::vector<IndexPoint>().swap(b);
}

std::vector<IndexPoint> ChunkFiles::take(size_t chunk, uint64_t count) {
  const std::string p = path(chunk);
  std::vector<IndexPoint> points(count);
  if (count == 0) return points;
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail("read", p, errno);
  char* at = reinterpret_cast<char*>(points.data());
  size_t left = count * sizeof(IndexPoint);
  while (left > 0) {
    const ssize_t n = ::read(fd, at, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : EIO;
      ::close(fd);
      fail("read", p, e);
    }
    at += n;
    left -= size_t(n);
  }
  ::close(fd);
  std::error_code ec;
  std::filesystem::remove(p, ec);
  return points;
}

}  // namespace lookout::index
