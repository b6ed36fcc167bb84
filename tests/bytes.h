// Binary test inputs built byte by byte from a format's specification, in either byte order
// whatever the host's: the readers are tested against these, never against lookout's writers.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace lookout::test {

struct Bytes {
  std::vector<std::byte> data;

  Bytes& text(std::string_view s) {
    for (char c : s) data.push_back(std::byte(static_cast<unsigned char>(c)));
    return *this;
  }
  // `s` padded with NULs to `width` bytes (LAS's fixed-width strings).
  Bytes& fixed(std::string_view s, size_t width) {
    for (size_t i = 0; i < width; ++i)
      data.push_back(std::byte(i < s.size() ? static_cast<unsigned char>(s[i]) : 0));
    return *this;
  }
  template <class T>
  Bytes& put(T value, bool bigEndian) {
    using U = std::conditional_t<
        sizeof(T) == 1, uint8_t,
        std::conditional_t<sizeof(T) == 2, uint16_t,
                           std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>>;
    const U u = std::bit_cast<U>(value);
    for (size_t i = 0; i < sizeof(T); ++i) {
      const size_t shift = 8 * (bigEndian ? sizeof(T) - 1 - i : i);
      data.push_back(std::byte((u >> shift) & 0xff));
    }
    return *this;
  }
  template <class T>
  Bytes& le(T value) {
    return put(value, false);
  }
  template <class T>
  Bytes& be(T value) {
    return put(value, true);
  }
  Bytes& zeros(size_t n) {
    data.insert(data.end(), n, std::byte(0));
    return *this;
  }
  // Overwrites `value` little-endian at `offset` (a header field known only later).
  template <class T>
  void patchLE(size_t offset, T value) {
    Bytes b;
    b.le(value);
    for (size_t i = 0; i < b.data.size(); ++i) data[offset + i] = b.data[i];
  }
  size_t size() const { return data.size(); }
  std::span<const std::byte> span() const { return data; }
  std::span<const std::byte> first(size_t n) const { return span().first(n); }
};

inline std::filesystem::path scratchFile(const std::string& dir, const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(LOOKOUT_TEST_OUT) / dir;
  std::filesystem::create_directories(d);
  return d / name;
}

inline void writeBytes(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + path.string());
  if (!bytes.empty()) std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}

}  // namespace lookout::test
