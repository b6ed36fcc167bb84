// Binary test inputs built byte by byte from a format's specification, in either byte order
// whatever the host's: the readers are tested against these, never against lookout's writers.
#pragma once

#include "support/files.h"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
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
  // A point as three little-endian floats.
  Bytes& xyz(float x, float y, float z) { return le(x).le(y).le(z); }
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

}  // namespace lookout::test
