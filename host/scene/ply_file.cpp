// The PLY reader of PointReader: ascii, binary_little_endian and binary_big_endian 1.0. Of the
// vertex element it reads x, y, z (any scalar type), red/green/blue[/alpha] or diffuse_red/...
// (uchar and other integers 0-255, ushort/short 0-65535, float/double 0-1), intensity or
// scalar_intensity, classification or scalar_classification; every other property, and every
// other element (lists included), is skipped. Elements after the vertices are never read.
#include "scene/parse_fields.h"
#include "scene/ply_types.h"
#include "scene/point_format.h"

#include <algorithm>
#include <charconv>
#include <functional>

namespace lookout::scene {

namespace {

using namespace parse;
using ply::Element;
using ply::Property;
using ply::Type;

// What a vertex property is read as.
enum Role : int8_t { kSkip = -1, kX, kY, kZ, kRed, kGreen, kBlue, kAlpha, kIntensity, kClass };

Role roleNamed(const std::string& n) {
  static const std::pair<const char*, Role> kNames[] = {{"x", kX},
                                                        {"y", kY},
                                                        {"z", kZ},
                                                        {"red", kRed},
                                                        {"green", kGreen},
                                                        {"blue", kBlue},
                                                        {"alpha", kAlpha},
                                                        {"diffuse_red", kRed},
                                                        {"diffuse_green", kGreen},
                                                        {"diffuse_blue", kBlue},
                                                        {"diffuse_alpha", kAlpha},
                                                        {"intensity", kIntensity},
                                                        {"scalar_intensity", kIntensity},
                                                        {"classification", kClass},
                                                        {"scalar_classification", kClass}};
  for (const auto& [name, role] : kNames)
    if (n == name) return role;
  return kSkip;
}

// A colour channel of any type as 0-255: 8-bit and 32-bit integers as they are, 16-bit ones
// scaled from 0-65535, floats from 0-1; out-of-range values clamp.
uint32_t channel(Type t, double v) {
  if (ply::isFloat(t))
    v *= 255.0;
  else if (t == Type::U16 || t == Type::I16)
    v /= 257.0;
  if (!(v > 0.0)) return 0;  // also NaN
  return v >= 255.0 ? 255u : uint32_t(v + 0.5);
}

std::string dataEnds(const Element& e, uint64_t done) {
  const std::string what = e.name == "vertex" ? " vertices" : " '" + e.name + "' elements";
  return "data ends after " + std::to_string(done) + " of " + std::to_string(e.count) + what;
}

struct PlyPoints : PointReader::Format {
  ply::Header h;
  const Element* vertex = nullptr;
  std::vector<Role> roles;     // per vertex property
  std::vector<size_t> offset;  // per vertex property, in a record without lists
  bool bigEndian = false;
  uint64_t done = 0;  // vertices read

  explicit PlyPoints(ByteSource s) : Format(std::move(s)) {
    info.format = PointFileFormat::Ply;
    h = ply::readHeader(src, warnings);
    bigEndian = h.encoding == ply::Encoding::BigEndian;
    info.description = h.encoding == ply::Encoding::Ascii          ? "PLY ascii"
                       : h.encoding == ply::Encoding::LittleEndian ? "PLY binary_little_endian"
                                                                   : "PLY binary_big_endian";
    const auto it = std::find_if(h.elements.begin(), h.elements.end(),
                                 [](const Element& e) { return e.name == "vertex"; });
    if (it == h.elements.end())
      throw PointFileError::atLine(src.name(), h.lines,
                                   "the PLY header declares no vertex element");
    vertex = &*it;
    assignRoles();
    info.count = vertex->count;
    if (h.encoding != ply::Encoding::Ascii) checkSizes(size_t(it - h.elements.begin()));
    skipElementsBefore(size_t(it - h.elements.begin()));
  }

  PointFileError atLine(size_t line, const std::string& reason) const {
    return PointFileError::atLine(src.name(), line, reason);
  }

  void assignRoles() {
    const auto& props = vertex->properties;
    roles.assign(props.size(), kSkip);
    int seen = 0;
    size_t at = 0;
    for (size_t i = 0; i < props.size(); ++i) {
      offset.push_back(at);
      at += props[i].list ? ply::sizeOf(props[i].countType) : ply::sizeOf(props[i].type);
      const Role r = roleNamed(props[i].name);
      if (r == kSkip || (seen & (1 << r))) continue;  // a repeated name: the first one counts
      if (props[i].list) {
        if (r > kZ) continue;
        throw atLine(props[i].line,
                     "vertex property " + props[i].name + " is a list; need a scalar type");
      }
      roles[i] = r;
      seen |= 1 << r;
    }
    for (int a = 0; a < 3; ++a)
      if (!(seen & (1 << a)))
        throw atLine(vertex->line, std::string("vertex element has no property ") + "xyz"[a]);
    info.hasColors = (seen & 0x38) == 0x38;  // red, green and blue
    info.hasIntensity = (seen & (1 << kIntensity)) != 0;
    info.hasClassification = (seen & (1 << kClass)) != 0;
    info.floatPositions = true;
    for (size_t i = 0; i < props.size(); ++i)
      if (roles[i] >= kX && roles[i] <= kZ && props[i].type != Type::F32)
        info.floatPositions = false;
  }

  // Elements without lists have a known size: a count the file cannot hold is rejected here,
  // before anything is allocated or looped.
  void checkSizes(size_t vertexIndex) {
    const auto size = src.size();
    if (!size) return;
    uint64_t at = h.dataOffset;
    for (size_t k = 0; k <= vertexIndex; ++k) {
      const Element& e = h.elements[k];
      const size_t record = e.minRecord();
      if (record == 0) continue;
      const uint64_t fit = (*size - std::min(*size, at)) / record;
      if (e.hasList()) return;  // lists: sizes known only by walking them
      if (e.count > fit) throw PointFileError::atByte(src.name(), *size, dataEnds(e, fit));
      at += e.count * record;
      if (k == vertexIndex) info.checkedCount = e.count;
    }
  }

  void skipElementsBefore(size_t vertexIndex) {
    for (size_t k = 0; k < vertexIndex; ++k) {
      const Element& e = h.elements[k];
      if (e.properties.empty()) continue;  // records of nothing take no bytes
      if (h.encoding == ply::Encoding::Ascii) {
        for (uint64_t r = 0; r < e.count; ++r) asciiRecord(e, r, nullptr);
      } else if (!e.hasList()) {
        const uint64_t want = e.count * e.minRecord();
        const uint64_t got = src.skip(want);
        if (got < want)
          throw PointFileError::atByte(src.name(), src.offset(), dataEnds(e, got / e.minRecord()));
      } else {
        for (uint64_t r = 0; r < e.count; ++r) walkRecord(e, r, nullptr);
      }
    }
  }

  // --- values into the chunk ------------------------------------------------------------------

  struct Values {
    glm::dvec3 p{0.0};
    uint32_t rgba[4] = {0, 0, 0, 255};
    float intensity = 0.0f;
    uint8_t classification = 0;
  };

  void store(Values& v, Role r, Type t, double value) {
    if (r <= kZ)
      v.p[r] = value;
    else if (r <= kAlpha)
      v.rgba[r - kRed] = channel(t, value);
    else if (r == kIntensity)
      v.intensity = float(value);
    else
      v.classification = uint8_t(std::clamp(value, 0.0, 255.0));
  }

  void append(PointChunk& c, const Values& v, const std::function<PointFileError()>& outOfRange) {
    if (!addPosition(c, v.p)) throw outOfRange();
    if (info.hasColors) c.colors.push_back(packRgba(v.rgba[0], v.rgba[1], v.rgba[2], v.rgba[3]));
    if (info.hasIntensity) c.intensity.push_back(v.intensity);
    if (info.hasClassification) c.classification.push_back(v.classification);
  }

  PointFileError floatRange(uint64_t byte, uint64_t index, const Values& v) const {
    std::string which;
    for (int a = 0; a < 3 && which.empty(); ++a)
      if (std::fabs(v.p[a] - origin[a]) > double(FLT_MAX)) {
        char text[32];
        const auto r = std::to_chars(text, text + sizeof text, v.p[a]);
        which = std::string(1, "xyz"[a]) + " = " + std::string(text, r.ptr);
      }
    return PointFileError::atByte(
        src.name(), byte,
        "vertex " + std::to_string(index) + " " + which + " is out of range for float");
  }

  // --- binary ---------------------------------------------------------------------------------

  // One record taken property by property (an element with lists). With `out`, the vertex's
  // values; throws at the end of the data.
  void walkRecord(const Element& e, uint64_t index, Values* out) {
    for (size_t i = 0; i < e.properties.size(); ++i) {
      const Property& p = e.properties[i];
      const uint64_t at = src.offset();
      if (p.list) {
        const auto cb = src.take(ply::sizeOf(p.countType));
        if (cb.size() < ply::sizeOf(p.countType))
          throw PointFileError::atByte(src.name(), src.offset(), dataEnds(e, index));
        const double count = ply::loadValue(p.countType, cb.data(), bigEndian);
        if (count < 0)
          throw PointFileError::atByte(src.name(), at,
                                       "negative list count " + std::to_string(int64_t(count)) +
                                           " in " + e.name + " " + std::to_string(index));
        const uint64_t need = uint64_t(count) * ply::sizeOf(p.type);  // < 2^32 * 8
        if (src.skip(need) < need)
          throw PointFileError::atByte(src.name(), src.offset(), dataEnds(e, index));
        continue;
      }
      const auto b = src.take(ply::sizeOf(p.type));
      if (b.size() < ply::sizeOf(p.type))
        throw PointFileError::atByte(src.name(), src.offset(), dataEnds(e, index));
      if (out && roles[i] != kSkip)
        store(*out, roles[i], p.type, ply::loadValue(p.type, b.data(), bigEndian));
    }
  }

  void readBinary(PointChunk& c, size_t maxPoints) {
    const uint64_t n = std::min<uint64_t>(maxPoints, vertex->count - done);
    if (vertex->hasList()) {
      for (uint64_t k = 0; k < n; ++k, ++done) {
        const uint64_t at = src.offset();
        Values v;
        walkRecord(*vertex, done, &v);
        append(c, v, [&] { return floatRange(at, done, v); });
      }
      return;
    }
    const size_t record = vertex->minRecord();
    const uint64_t start = src.offset();
    const auto b = src.take(size_t(n) * record);
    const auto& props = vertex->properties;
    for (size_t k = 0; k < n; ++k, ++done) {
      if ((k + 1) * record > b.size())
        throw PointFileError::atByte(src.name(), src.offset(), dataEnds(*vertex, done));
      Values v;
      const std::byte* r = b.data() + k * record;
      for (size_t i = 0; i < props.size(); ++i)
        if (roles[i] != kSkip)
          store(v, roles[i], props[i].type,
                ply::loadValue(props[i].type, r + offset[i], bigEndian));
      append(c, v, [&] {
        size_t i = 0;
        while (!(roles[i] >= kX && roles[i] <= kZ &&
                 std::fabs(v.p[roles[i]] - origin[roles[i]]) > double(FLT_MAX)))
          ++i;
        return floatRange(start + k * record + offset[i], done, v);
      });
    }
  }

  // --- ascii ----------------------------------------------------------------------------------

  std::vector<std::string_view> words;

  void asciiRecord(const Element& e, uint64_t index, Values* out) {
    std::string_view line;
    do {
      if (!src.line(line)) throw atLine(src.lineNo() + 1, dataEnds(e, index));
      words.clear();
      for (size_t i = 0; i < line.size();) {
        while (i < line.size() && isBlank(line[i])) ++i;
        const size_t start = i;
        while (i < line.size() && !isBlank(line[i])) ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
      }
    } while (words.empty());  // blank lines between records are tolerated
    const size_t at = src.lineNo();
    size_t t = 0;
    for (size_t i = 0; i < e.properties.size(); ++i) {
      const Property& prop = e.properties[i];
      const auto tooFew = [&] {
        return atLine(at, e.name + " " + std::to_string(index) + " ends before property " +
                              prop.name + " (" + std::to_string(words.size()) +
                              " values on the line)");
      };
      if (t >= words.size()) throw tooFew();
      if (prop.list) {
        uint64_t count;
        const auto [end, ec] =
            std::from_chars(words[t].data(), words[t].data() + words[t].size(), count);
        if (ec != std::errc() || end != words[t].data() + words[t].size())
          throw atLine(at, "list count " + quoteValue(words[t]) + " is not a non-negative integer");
        ++t;
        if (count > words.size() - t) throw tooFew();
        t += size_t(count);
        continue;
      }
      if (out && roles[i] != kSkip) {
        double v;
        if (const Number status = parseDouble(words[t], v); status != Number::Ok)
          throw atLine(at, badNumber(status, words[t]));
        if (roles[i] >= kX && roles[i] <= kZ && std::isfinite(v) &&
            std::fabs(v - origin[roles[i]]) > double(FLT_MAX))
          throw atLine(at, badNumber(Number::OutOfRange, words[t]));
        store(*out, roles[i], prop.type, v);
      }
      ++t;
    }
    if (t != words.size())
      throw atLine(at, e.name + " " + std::to_string(index) + " has " +
                           std::to_string(words.size()) + " values; its properties take " +
                           std::to_string(t));
  }

  void readInto(PointChunk& c, size_t maxPoints) override {
    if (done == vertex->count) return;
    if (h.encoding != ply::Encoding::Ascii) return readBinary(c, maxPoints);
    for (size_t k = 0; k < maxPoints && done < vertex->count; ++k, ++done) {
      Values v;
      asciiRecord(*vertex, done, &v);
      append(c, v, [&] { return atLine(src.lineNo(), "position out of range for float"); });
    }
  }
};

}  // namespace

std::unique_ptr<PointReader::Format> openPlyPoints(ByteSource src) {
  return std::make_unique<PlyPoints>(std::move(src));
}

}  // namespace lookout::scene
