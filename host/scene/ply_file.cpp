// The PLY reader of point_file.h: ascii and binary_little_endian 1.0, the vertex element's x,
// y, z of any float type, everything else skipped.
#include "scene/parse_fields.h"
#include "scene/point_file.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <optional>
#include <type_traits>
#include <vector>

namespace lookout::scene {

namespace {

using Error = PointFileError;
using namespace parse;

// --- PLY -----------------------------------------------------------------------------------

enum class Type : uint8_t { I8, U8, I16, U16, I32, U32, F32, F64 };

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

size_t sizeOf(Type t) {
  switch (t) {
    case Type::I8:
    case Type::U8:
      return 1;
    case Type::I16:
    case Type::U16:
      return 2;
    case Type::I32:
    case Type::U32:
    case Type::F32:
      return 4;
    case Type::F64:
      return 8;
  }
  return 1;
}

bool isFloat(Type t) {
  return t == Type::F32 || t == Type::F64;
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
};

struct PlyHeader {
  bool ascii = false;
  std::vector<Element> elements;
  size_t dataOffset = 0;  // first byte after the end_header line
  size_t lines = 0;       // header lines; ascii data starts on line lines + 1
};

void splitWords(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  for (size_t i = 0; i < line.size();) {
    while (i < line.size() && isBlank(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !isBlank(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
}

template <class T>
bool parseInteger(std::string_view s, T& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

PlyHeader parseHeader(std::string_view text, const std::string& name) {
  LineReader lines{text};
  std::string_view line;
  if (!lines.next(line) || line != "ply")
    throw Error::atLine(name, 1, "not a PLY file (the first line is not 'ply')");
  PlyHeader h;
  bool haveFormat = false;
  std::vector<std::string_view> w;
  for (;;) {
    if (!lines.next(line))
      throw Error::atLine(name, lines.lineNo + 1, "the PLY header has no end_header line");
    const size_t at = lines.lineNo;
    auto fail = [&](const std::string& reason) { return Error::atLine(name, at, reason); };
    splitWords(line, w);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() != 3)
        throw fail("expected 'format ascii 1.0' or 'format binary_little_endian 1.0'");
      if (w[1] == "binary_big_endian") throw fail("big-endian PLY is not supported");
      if (w[1] != "ascii" && w[1] != "binary_little_endian")
        throw fail("unknown PLY format " + quoteValue(w[1]));
      if (w[2] != "1.0") throw fail("unsupported PLY version " + quoteValue(w[2]) + " (need 1.0)");
      h.ascii = w[1] == "ascii";
      haveFormat = true;
    } else if (w[0] == "element") {
      Element e;
      if (w.size() != 3) throw fail("expected 'element <name> <count>'");
      if (!parseInteger(w[2], e.count))
        throw fail("element count " + quoteValue(w[2]) + " is not a non-negative integer");
      e.name = w[1];
      e.line = at;
      h.elements.push_back(std::move(e));
    } else if (w[0] == "property") {
      if (h.elements.empty()) throw fail("property before any element");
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
      h.elements.back().properties.push_back(std::move(p));
    } else {
      throw fail("unknown PLY header line " + quoteValue(w[0]));
    }
  }
  if (!haveFormat) throw Error::atLine(name, lines.lineNo, "the PLY header has no format line");
  h.dataOffset = std::min(lines.pos, text.size());
  h.lines = lines.lineNo;
  return h;
}

int64_t loadInteger(Type t, const std::byte* p) {
  switch (t) {
    case Type::I8:
      return std::bit_cast<int8_t>(loadLE<uint8_t>(p));
    case Type::U8:
      return loadLE<uint8_t>(p);
    case Type::I16:
      return std::bit_cast<int16_t>(loadLE<uint16_t>(p));
    case Type::U16:
      return loadLE<uint16_t>(p);
    case Type::I32:
      return std::bit_cast<int32_t>(loadLE<uint32_t>(p));
    case Type::U32:
      return loadLE<uint32_t>(p);
    default:
      return 0;  // count types are checked to be integers in the header
  }
}

std::string dataEnds(const Element& e, uint64_t done) {
  const std::string what = e.name == "vertex" ? " vertices" : " '" + e.name + "' elements";
  return "data ends after " + std::to_string(done) + " of " + std::to_string(e.count) + what;
}

// Which of x, y, z each vertex property is (-1: skipped), after checking that all three exist
// as float or double scalars.
std::vector<int> vertexRoles(const Element& vertex, const std::string& name) {
  std::vector<int> role(vertex.properties.size(), -1);
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const auto& props = vertex.properties;
    const auto it = std::find_if(props.begin(), props.end(),
                                 [&](const Property& p) { return p.name == axes[a]; });
    if (it == props.end())
      throw Error::atLine(name, vertex.line,
                          std::string("vertex element has no property ") + axes[a]);
    if (it->list)
      throw Error::atLine(name, it->line,
                          "vertex property " + it->name + " is a list; need float or double");
    if (!isFloat(it->type))
      throw Error::atLine(
          name, it->line,
          "vertex property " + it->name + " is " + it->typeName + "; need float or double");
    role[size_t(it - props.begin())] = a;
  }
  return role;
}

// Walks one binary record at `off`. Returns false if the data ends inside it. With `role`, stores
// the x/y/z values into `out`.
bool walkBinaryRecord(const Element& e, std::span<const std::byte> b, size_t& off,
                      const std::string& name, const std::vector<int>* role, glm::vec4* out,
                      uint64_t index) {
  for (size_t i = 0; i < e.properties.size(); ++i) {
    const Property& p = e.properties[i];
    if (p.list) {
      const size_t countSize = sizeOf(p.countType);
      if (b.size() - off < countSize) return false;
      const int64_t count = loadInteger(p.countType, b.data() + off);
      if (count < 0)
        throw Error::atByte(name, off,
                            "negative list count " + std::to_string(count) + " in " + e.name + " " +
                                std::to_string(index));
      off += countSize;
      const uint64_t need = uint64_t(count) * sizeOf(p.type);  // < 2^32 * 8: no overflow
      if (b.size() - off < need) return false;
      off += size_t(need);
      continue;
    }
    const size_t size = sizeOf(p.type);
    if (b.size() - off < size) return false;
    if (role && (*role)[i] >= 0) {
      float v;
      if (p.type == Type::F32) {
        v = std::bit_cast<float>(loadLE<uint32_t>(b.data() + off));
      } else {
        const double d = std::bit_cast<double>(loadLE<uint64_t>(b.data() + off));
        if (std::isfinite(d) && std::fabs(d) > double(FLT_MAX)) {
          char text[32];
          const auto r = std::to_chars(text, text + sizeof text, d);
          throw Error::atByte(name, off,
                              "vertex " + std::to_string(index) + " " + p.name + " = " +
                                  std::string(text, r.ptr) + " is out of range for float");
        }
        v = float(d);
      }
      (*out)[(*role)[i]] = v;
    }
    off += size;
  }
  return true;
}

std::vector<glm::vec4> readBinaryBody(const PlyHeader& h, size_t vertexIndex,
                                      const std::vector<int>& role, std::span<const std::byte> b,
                                      const std::string& name) {
  size_t off = h.dataOffset;
  for (size_t k = 0; k <= vertexIndex; ++k) {
    const Element& e = h.elements[k];
    if (e.properties.empty()) continue;  // records of nothing take no bytes
    // The smallest a record can be (lists empty); exact when there are no lists. Checking the
    // count against it first rejects a lying count before anything is allocated or looped.
    size_t minRecord = 0;
    bool hasList = false;
    for (const Property& p : e.properties) {
      minRecord += p.list ? sizeOf(p.countType) : sizeOf(p.type);
      hasList = hasList || p.list;
    }
    const size_t fit = (b.size() - off) / minRecord;
    if (!hasList && e.count > fit) throw Error::atByte(name, b.size(), dataEnds(e, fit));
    if (k < vertexIndex) {
      if (!hasList) {
        off += size_t(e.count) * minRecord;
        continue;
      }
      for (uint64_t r = 0; r < e.count; ++r)
        if (!walkBinaryRecord(e, b, off, name, nullptr, nullptr, r))
          throw Error::atByte(name, b.size(), dataEnds(e, r));
      continue;
    }
    std::vector<glm::vec4> points;
    points.reserve(size_t(std::min<uint64_t>(e.count, fit)));
    for (uint64_t r = 0; r < e.count; ++r) {
      glm::vec4 p(0, 0, 0, 1);
      if (!walkBinaryRecord(e, b, off, name, &role, &p, r))
        throw Error::atByte(name, b.size(), dataEnds(e, r));
      points.push_back(p);
    }
    return points;
  }
  return {};
}

std::vector<glm::vec4> readAsciiBody(const PlyHeader& h, size_t vertexIndex,
                                     const std::vector<int>& role, std::string_view text,
                                     const std::string& name) {
  LineReader lines{text, h.dataOffset, h.lines};
  std::vector<std::string_view> w;
  std::vector<glm::vec4> points;
  for (size_t k = 0; k <= vertexIndex; ++k) {
    const Element& e = h.elements[k];
    if (e.properties.empty()) continue;
    const bool isVertex = k == vertexIndex;
    if (isVertex) {
      // Each value takes at least one character and one separator: a bound on what can fit.
      const size_t fit = (text.size() - lines.pos) / (2 * e.properties.size()) + 1;
      points.reserve(size_t(std::min<uint64_t>(e.count, fit)));
    }
    for (uint64_t r = 0; r < e.count; ++r) {
      std::string_view line;
      do {
        if (!lines.next(line)) throw Error::atLine(name, lines.lineNo + 1, dataEnds(e, r));
        splitWords(line, w);
      } while (w.empty());  // blank lines between records are tolerated
      auto fail = [&](const std::string& reason) {
        return Error::atLine(name, lines.lineNo, reason);
      };
      glm::vec4 p(0, 0, 0, 1);
      size_t t = 0;
      for (size_t i = 0; i < e.properties.size(); ++i) {
        const Property& prop = e.properties[i];
        const auto tooFew = [&] {
          return fail(e.name + " " + std::to_string(r) + " ends before property " + prop.name +
                      " (" + std::to_string(w.size()) + " values on the line)");
        };
        if (t >= w.size()) throw tooFew();
        if (prop.list) {
          uint64_t count;
          if (!parseInteger(w[t], count))
            throw fail("list count " + quoteValue(w[t]) + " is not a non-negative integer");
          ++t;
          if (count > w.size() - t) throw tooFew();
          t += size_t(count);
        } else {
          if (isVertex && role[i] >= 0) {
            float v;
            if (const Number status = parseFloat(w[t], v); status != Number::Ok)
              throw fail(badNumber(status, w[t]));
            p[role[i]] = v;
          }
          ++t;
        }
      }
      if (t != w.size())
        throw fail(e.name + " " + std::to_string(r) + " has " + std::to_string(w.size()) +
                   " values; its properties take " + std::to_string(t));
      if (isVertex) points.push_back(p);
    }
  }
  return points;
}

}  // namespace

std::vector<glm::vec4> parsePly(std::span<const std::byte> bytes,
                                const std::string& nameForErrors) {
  const PlyHeader h = parseHeader(asText(bytes), nameForErrors);
  const auto vertex = std::find_if(h.elements.begin(), h.elements.end(),
                                   [](const Element& e) { return e.name == "vertex"; });
  if (vertex == h.elements.end())
    throw Error::atLine(nameForErrors, h.lines, "the PLY header declares no vertex element");
  const std::vector<int> role = vertexRoles(*vertex, nameForErrors);
  // Elements after the vertices are never read: nothing there changes the points.
  const size_t index = size_t(vertex - h.elements.begin());
  return h.ascii ? readAsciiBody(h, index, role, asText(bytes), nameForErrors)
                 : readBinaryBody(h, index, role, bytes, nameForErrors);
}

}  // namespace lookout::scene
