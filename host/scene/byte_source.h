// The input of a point reader (scene/point_reader.h): a file read through one buffer, or bytes
// already in memory, taken as runs of bytes (binary records) or as lines (text). Memory use is
// the buffer, which grows only to the largest run or line asked for.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lookout::scene {

class ByteSource {
 public:
  // Throws PointFileError "<path>: cannot open: ..." if the file cannot be opened.
  static ByteSource file(const std::string& path);
  // `bytes` must outlive the source; `name` is what errors name.
  static ByteSource memory(std::span<const std::byte> bytes, const std::string& name);

  const std::string& name() const { return name_; }
  // The whole input's size where it is known (a regular file or memory), else nullopt (a pipe).
  std::optional<uint64_t> size() const { return size_; }
  // Offset of the next byte take() or line() returns.
  uint64_t offset() const { return consumed_; }

  // The next n bytes, or fewer only where the input ends; valid until the next call.
  std::span<const std::byte> take(size_t n);
  // Up to n bytes without consuming them (for a format's magic).
  std::span<const std::byte> peek(size_t n);
  // Skips n bytes; returns how many there were.
  uint64_t skip(uint64_t n);
  // The next line without its '\n' and a '\r' before it; false at the end. A line longer than
  // kMaxLine is a PointFileError at its line (a file of one endless line, /dev/zero, ends there).
  bool line(std::string_view& out);
  size_t lineNo() const { return lineNo_; }  // the line last returned, from 1

  static constexpr size_t kMaxLine = 1 << 24;
  // The bytes the source holds (its buffer; 0 for memory): what reading costs in memory.
  size_t bufferBytes() const { return buf_.capacity(); }

 private:
  ByteSource() = default;
  size_t available() const { return end_ - begin_; }
  // Makes at least `want` bytes available unless the input ends first.
  void fill(size_t want);

  std::string name_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f_{nullptr, &std::fclose};
  std::vector<std::byte> buf_;
  const std::byte* data_ = nullptr;  // buf_.data(), or the memory input
  size_t begin_ = 0, end_ = 0;       // the unread bytes of data_
  bool eof_ = false;
  std::optional<uint64_t> size_;
  uint64_t consumed_ = 0;
  size_t lineNo_ = 0;
};

}  // namespace lookout::scene
