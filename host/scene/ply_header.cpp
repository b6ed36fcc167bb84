// The PLY header (ply_types.h): format, elements and properties, checked line by line.
#include "scene/parse_fields.h"
#include "scene/ply_types.h"
#include "scene/point_file.h"

#include <charconv>
#include <functional>

namespace lookout::scene::ply {

namespace {

using namespace parse;

void splitWords(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  for (size_t i = 0; i < line.size();) {
    while (i < line.size() && isBlank(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !isBlank(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
}

bool parseCount(std::string_view s, uint64_t& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

Property parseProperty(const std::vector<std::string_view>& w, size_t at,
                       const std::function<PointFileError(const std::string&)>& fail) {
  Property p;
  p.line = at;
  std::optional<Type> type, countType = Type::U8;
  if (w.size() == 5 && w[1] == "list") {
    countType = typeNamed(w[2]);
    type = typeNamed(w[3]);
    if (!countType) throw fail("unknown property type " + quoteValue(w[2]));
    if (isFloat(*countType))
      throw fail("list count type " + quoteValue(w[2]) + " is not an integer type");
    p.list = true;
    p.typeName = w[3];
    p.name = w[4];
  } else if (w.size() == 3 && w[1] != "list") {
    type = typeNamed(w[1]);
    p.typeName = w[1];
    p.name = w[2];
  } else {
    throw fail("expected 'property <type> <name>' or 'property list <type> <type> <name>'");
  }
  if (!type) throw fail("unknown property type " + quoteValue(p.typeName));
  p.type = *type;
  p.countType = *countType;
  return p;
}

}  // namespace

std::optional<Type> typeNamed(std::string_view s) {
  static constexpr std::pair<std::string_view, Type> kNames[] = {
      {"char", Type::I8},   {"int8", Type::I8},     {"uchar", Type::U8},   {"uint8", Type::U8},
      {"short", Type::I16}, {"int16", Type::I16},   {"ushort", Type::U16}, {"uint16", Type::U16},
      {"int", Type::I32},   {"int32", Type::I32},   {"uint", Type::U32},   {"uint32", Type::U32},
      {"float", Type::F32}, {"float32", Type::F32}, {"double", Type::F64}, {"float64", Type::F64}};
  for (const auto& [n, t] : kNames)
    if (n == s) return t;
  return std::nullopt;
}

size_t Element::minRecord() const {
  size_t n = 0;
  for (const Property& p : properties) n += p.list ? sizeOf(p.countType) : sizeOf(p.type);
  return n;
}

bool Element::hasList() const {
  for (const Property& p : properties)
    if (p.list) return true;
  return false;
}

Header readHeader(ByteSource& src, std::vector<std::string>& warnings) {
  const std::string& name = src.name();
  std::string_view line;
  if (!src.line(line) || line != "ply")
    throw PointFileError::atLine(name, 1, "not a PLY file (the first line is not 'ply')");
  Header h;
  bool haveFormat = false;
  std::vector<std::string_view> w;
  for (;;) {
    if (!src.line(line))
      throw PointFileError::atLine(name, src.lineNo() + 1, "the PLY header has no end_header line");
    const size_t at = src.lineNo();
    const auto fail = [&](const std::string& reason) {
      return PointFileError::atLine(name, at, reason);
    };
    splitWords(line, w);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() != 3)
        throw fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      if (w[1] == "ascii") {
        h.encoding = Encoding::Ascii;
      } else if (w[1] == "binary_little_endian") {
        h.encoding = Encoding::LittleEndian;
      } else if (w[1] == "binary_big_endian") {
        h.encoding = Encoding::BigEndian;
      } else {
        throw fail("unknown PLY format " + quoteValue(w[1]));
      }
      if (w[2] != "1.0") throw fail("unsupported PLY version " + quoteValue(w[2]) + " (need 1.0)");
      haveFormat = true;
    } else if (w[0] == "element") {
      Element e;
      if (w.size() != 3) throw fail("expected 'element <name> <count>'");
      if (!parseCount(w[2], e.count))
        throw fail("element count " + quoteValue(w[2]) + " is not a non-negative integer");
      e.name = w[1];
      e.line = at;
      h.elements.push_back(std::move(e));
    } else if (w[0] == "property") {
      if (h.elements.empty()) throw fail("property before any element");
      h.elements.back().properties.push_back(parseProperty(w, at, fail));
    } else {
      // rply, Open3D and CloudCompare skip such lines; so does lookout, aloud.
      warnings.push_back(name + ":" + std::to_string(at) + ": ignored unknown PLY header line " +
                         quoteValue(line));
    }
  }
  if (!haveFormat)
    throw PointFileError::atLine(name, src.lineNo(), "the PLY header has no format line");
  h.dataOffset = src.offset();
  h.lines = src.lineNo();
  return h;
}

}  // namespace lookout::scene::ply
