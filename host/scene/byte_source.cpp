#include "scene/byte_source.h"

#include "scene/point_file.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <new>

namespace lookout::scene {

namespace {
// Large enough that a read costs little per byte, small enough to stay in cache.
constexpr size_t kBlock = size_t(1) << 20;
}  // namespace

ByteSource ByteSource::file(const std::string& path) {
  ByteSource s;
  s.name_ = path;
  s.f_.reset(std::fopen(path.c_str(), "rb"));
  if (!s.f_) throw PointFileError::whole(path, std::string("cannot open: ") + std::strerror(errno));
  struct stat st;
  if (::fstat(::fileno(s.f_.get()), &st) == 0 && S_ISREG(st.st_mode))
    s.size_ = uint64_t(st.st_size);
  return s;
}

ByteSource ByteSource::memory(std::span<const std::byte> bytes, const std::string& name) {
  ByteSource s;
  s.name_ = name;
  s.data_ = bytes.data();
  s.end_ = bytes.size();
  s.eof_ = true;
  s.size_ = bytes.size();
  return s;
}

void ByteSource::fill(size_t want) {
  if (available() >= want || eof_) return;
  // Move what is left to the front, grow to fit, then read whole blocks.
  if (begin_ > 0) {
    std::memmove(buf_.data(), buf_.data() + begin_, available());
    end_ -= begin_;
    begin_ = 0;
  }
  const size_t need = std::max(want, kBlock);
  try {
    if (buf_.size() < need) buf_.resize(need);
  } catch (const std::bad_alloc&) {
    throw PointFileError::whole(name_, "cannot allocate " + std::to_string(need) + " bytes");
  }
  data_ = buf_.data();
  while (end_ < want || end_ < kBlock) {
    const size_t n = std::fread(buf_.data() + end_, 1, buf_.size() - end_, f_.get());
    end_ += n;
    if (n == 0) {
      if (std::ferror(f_.get()))
        throw PointFileError::whole(name_, std::string("cannot read: ") + std::strerror(errno));
      eof_ = true;
      return;
    }
    if (end_ >= want) return;
  }
}

std::span<const std::byte> ByteSource::peek(size_t n) {
  fill(n);
  return {data_ + begin_, std::min(n, available())};
}

std::span<const std::byte> ByteSource::take(size_t n) {
  fill(n);
  const size_t got = std::min(n, available());
  const std::span<const std::byte> out(data_ + begin_, got);
  begin_ += got;
  consumed_ += got;
  return out;
}

uint64_t ByteSource::skip(uint64_t n) {
  uint64_t done = 0;
  while (done < n) {
    const size_t step = size_t(std::min<uint64_t>(n - done, kBlock));
    const size_t got = take(step).size();
    done += got;
    if (got < step) break;
  }
  return done;
}

bool ByteSource::line(std::string_view& out) {
  size_t scanned = 0;  // bytes already searched for '\n'
  for (;;) {
    const char* p = reinterpret_cast<const char*>(data_ + begin_);
    // memchr is not called on an empty range: the buffer of an empty input may be null (UBSan).
    const size_t unscanned = available() - scanned;
    const void* nl = unscanned > 0 ? std::memchr(p + scanned, '\n', unscanned) : nullptr;
    if (nl != nullptr || eof_) {
      const size_t len = nl ? size_t(static_cast<const char*>(nl) - p) : available();
      if (!nl && len == 0) return false;
      if (len > kMaxLine)
        throw PointFileError::atLine(name_, lineNo_ + 1,
                                     "line longer than " + std::to_string(kMaxLine) + " bytes");
      out = std::string_view(p, len);
      if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
      const size_t used = len + (nl ? 1 : 0);
      begin_ += used;
      consumed_ += used;
      ++lineNo_;
      return true;
    }
    scanned = available();
    if (scanned > kMaxLine)
      throw PointFileError::atLine(name_, lineNo_ + 1,
                                   "line longer than " + std::to_string(kMaxLine) + " bytes");
    fill(available() + kBlock);
  }
}

}  // namespace lookout::scene
