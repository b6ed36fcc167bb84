// What the point-file readers share (host/scene/point_file.cpp, ply_file.cpp): ASCII tests that
// ignore the C locale, a value quoted for a one-line message, float parsing that reports
// overflow, and a line reader that accepts CRLF.
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace lookout::scene::parse {

inline bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// ASCII only, whatever the C locale says (std::isalpha and std::tolower consult it).
inline bool isLetter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

// A value from the file, quoted for a message: control bytes escaped and long values cut, so
// what() stays one readable line whatever the file holds.
inline std::string quoteValue(std::string_view s) {
  constexpr size_t kMax = 40;
  std::string out = "'";
  for (size_t i = 0; i < std::min(s.size(), kMax); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  if (s.size() > kMax) out += "...";
  return out + "'";
}

enum class Number { Ok, NotANumber, OutOfRange };

// std::from_chars: locale-independent, accepts nan/inf (legal input: the cull counts them), and
// reports overflow instead of returning inf. A value too small for float (1e-50) is rounded to 0
// or a denormal through double rather than rejected: it is a coordinate, just a tiny one.
inline Number parseFloat(std::string_view s, float& out) {
  const char* first = s.data();
  const char* last = first + s.size();
  if (first != last && *first == '+') ++first;  // from_chars takes no '+', files may have one
  if (first == last || *first == '+' || (first != s.data() && *first == '-'))
    return Number::NotANumber;
  const auto [end, ec] = std::from_chars(first, last, out);
  if (end != last) return Number::NotANumber;
  if (ec == std::errc()) return Number::Ok;
  if (ec != std::errc::result_out_of_range) return Number::NotANumber;
  double d = 0;
  const auto [end2, ec2] = std::from_chars(first, last, d);
  if (ec2 == std::errc() && end2 == last && std::fabs(d) < 1.0) {
    out = float(d);
    return Number::Ok;
  }
  return Number::OutOfRange;
}

// The same for double, the precision text coordinates are read in (scene/text_points.cpp).
inline Number parseDouble(std::string_view s, double& out) {
  const char* first = s.data();
  const char* last = first + s.size();
  if (first != last && *first == '+') ++first;
  if (first == last || *first == '+' || (first != s.data() && *first == '-'))
    return Number::NotANumber;
  const auto [end, ec] = std::from_chars(first, last, out);
  if (end != last) return Number::NotANumber;
  if (ec == std::errc()) return Number::Ok;
  if (ec != std::errc::result_out_of_range) return Number::NotANumber;
  // from_chars leaves `out` alone on a range error: tell underflow (a tiny value, 0) from
  // overflow by the exponent's sign.
  const std::string_view text(first, size_t(last - first));
  const size_t e = text.find_first_of("eE");
  if (e != std::string_view::npos && e + 1 < text.size() && text[e + 1] == '-') {
    out = 0.0;
    return Number::Ok;
  }
  return Number::OutOfRange;
}

inline std::string badNumber(Number status, std::string_view field) {
  return quoteValue(field) +
         (status == Number::OutOfRange ? " is out of range for float" : " is not a number");
}

// Fields of one text line: separated by whitespace and/or a single comma. Two commas in a row,
// or one at the start or end of the line, leave an empty field, which is an error rather than a
// silently shifted column.
struct FieldSplitter {
  enum Result { Field, End, Empty };
  std::string_view line;
  size_t i = 0;
  bool started = false;

  Result next(std::string_view& field) {
    bool comma = false;
    for (;;) {
      while (i < line.size() && isBlank(line[i])) ++i;
      if (i == line.size()) return comma ? Empty : End;
      if (line[i] != ',') break;
      if (comma || !started) return Empty;
      comma = true;
      ++i;
    }
    const size_t start = i;
    while (i < line.size() && !isBlank(line[i]) && line[i] != ',') ++i;
    field = line.substr(start, i - start);
    started = true;
    return Field;
  }
};

// A header is recognised only as the first data line and only if every field is a word (starts
// with a letter, '_' or a quote and is not a number like "nan"): "x,y,z", "index,x,y,z",
// "\"x\",\"y\",\"z\"". Anything else non-numeric is an error, not a guess.
inline bool isHeaderLine(std::string_view line) {
  FieldSplitter fields{line};
  std::string_view field;
  int count = 0;
  for (FieldSplitter::Result r; (r = fields.next(field)) != FieldSplitter::End; ++count) {
    if (r == FieldSplitter::Empty) return false;
    const char c = field[0];
    float ignored;
    if (!(isLetter(c) || c == '_' || c == '"') || parseFloat(field, ignored) == Number::Ok)
      return false;
  }
  return count > 0;
}

// One line at a time; '\n' ends a line, a '\r' before it is dropped (CRLF files).
struct LineReader {
  std::string_view text;
  size_t pos = 0;
  size_t lineNo = 0;  // number of the line last returned

  bool next(std::string_view& line) {
    if (pos >= text.size()) return false;
    size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    line = text.substr(pos, eol - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = eol + 1;
    ++lineNo;
    return true;
  }
};

inline std::string_view asText(std::span<const std::byte> bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

// A little-endian unsigned integer at p (the binary formats' byte order, whatever the host's).
template <class U>
inline U loadLE(const std::byte* p) {
  static_assert(std::is_unsigned_v<U>);
  U u = 0;
  for (size_t i = 0; i < sizeof(U); ++i) u = U(u | U(U(std::to_integer<uint8_t>(p[i])) << (8 * i)));
  return u;
}

}  // namespace lookout::scene::parse
