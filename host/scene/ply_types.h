// PLY's scalar types and header (scene/ply_header.cpp, ply_file.cpp): every type name and its
// alias, values of any type in either byte order, and the header as read.
#pragma once

#include "scene/byte_source.h"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lookout::scene::ply {

enum class Type : uint8_t { I8, U8, I16, U16, I32, U32, F32, F64 };

// char/int8, uchar/uint8, short/int16, ushort/uint16, int/int32, uint/uint32, float/float32,
// double/float64.
std::optional<Type> typeNamed(std::string_view s);

inline size_t sizeOf(Type t) {
  constexpr size_t kSizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
  return kSizes[size_t(t)];
}

inline bool isFloat(Type t) {
  return t == Type::F32 || t == Type::F64;
}

// An unsigned integer of N bytes at p in the given byte order, whatever the host's.
template <class U>
U loadUnsigned(const std::byte* p, bool bigEndian) {
  U u = 0;
  for (size_t i = 0; i < sizeof(U); ++i) {
    const size_t shift = 8 * (bigEndian ? sizeof(U) - 1 - i : i);
    u = U(u | U(U(std::to_integer<uint8_t>(p[i])) << shift));
  }
  return u;
}

// The value of type t at p, exactly (every PLY scalar fits a double).
inline double loadValue(Type t, const std::byte* p, bool bigEndian) {
  switch (t) {
    case Type::I8:
      return std::bit_cast<int8_t>(loadUnsigned<uint8_t>(p, bigEndian));
    case Type::U8:
      return loadUnsigned<uint8_t>(p, bigEndian);
    case Type::I16:
      return std::bit_cast<int16_t>(loadUnsigned<uint16_t>(p, bigEndian));
    case Type::U16:
      return loadUnsigned<uint16_t>(p, bigEndian);
    case Type::I32:
      return std::bit_cast<int32_t>(loadUnsigned<uint32_t>(p, bigEndian));
    case Type::U32:
      return loadUnsigned<uint32_t>(p, bigEndian);
    case Type::F32:
      return std::bit_cast<float>(loadUnsigned<uint32_t>(p, bigEndian));
    case Type::F64:
      return std::bit_cast<double>(loadUnsigned<uint64_t>(p, bigEndian));
  }
  return 0.0;
}

struct Property {
  std::string name;
  std::string typeName;   // as written in the file, for messages
  Type type = Type::F32;  // the item type of a list
  bool list = false;
  Type countType = Type::U8;
  size_t line = 0;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
  size_t line = 0;

  // The smallest a record can be (every list empty); exact without lists.
  size_t minRecord() const;
  bool hasList() const;
};

enum class Encoding { Ascii, LittleEndian, BigEndian };

struct Header {
  Encoding encoding = Encoding::Ascii;
  std::vector<Element> elements;
  uint64_t dataOffset = 0;  // first byte after the end_header line
  size_t lines = 0;         // header lines; ascii data starts on line lines + 1
};

// Reads the header from the start of `src`, leaving it at the first data byte. Header lines
// other readers tolerate (an unknown keyword) add a one-line warning to `warnings`.
Header readHeader(ByteSource& src, std::vector<std::string>& warnings);

}  // namespace lookout::scene::ply
