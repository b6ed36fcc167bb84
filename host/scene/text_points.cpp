// The text reader of PointReader: one point a line, fields separated by commas and/or
// whitespace, '#' comments, in double precision. Which field is what (docs/conventions.md,
// "Point files"):
//   - a first data line of words is a header, and names the columns: x, y, z (required), r/red,
//     g/green, b/blue, intensity/i/scalar_intensity, classification/class; any other column is
//     read as a number and ignored. A header without x, y and z names nothing;
//   - without a header, by count: x y z | x y z intensity | x y z r g b | x y z intensity r g b
//     (the last as .pts files are); a first line of one whole number (a .pts count) is skipped.
//   - colours are 0-255 integers, or 0-1 floats if the first row with colours writes any of
//     them with a '.' or an exponent; the rest of the file must follow the same rule.
#include "scene/parse_fields.h"
#include "scene/point_format.h"

#include <array>
#include <optional>

namespace lookout::scene {

namespace {

using namespace parse;

enum Column : int8_t { kSkip = -1, kX, kY, kZ, kRed, kGreen, kBlue, kIntensity, kClass };
constexpr size_t kMaxColumns = 64;

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return out;
}

Column columnNamed(std::string_view word) {
  if (word.starts_with("//")) word.remove_prefix(2);  // CloudCompare's "//X,Y,Z"
  if (word.size() >= 2 && word.front() == '"' && word.back() == '"')
    word = word.substr(1, word.size() - 2);
  const std::string w = lower(word);
  if (w == "x") return kX;
  if (w == "y") return kY;
  if (w == "z") return kZ;
  if (w == "r" || w == "red") return kRed;
  if (w == "g" || w == "green") return kGreen;
  if (w == "b" || w == "blue") return kBlue;
  if (w == "i" || w == "intensity" || w == "scalar_intensity") return kIntensity;
  if (w == "classification" || w == "class") return kClass;
  return kSkip;
}

std::vector<Column> columnsByCount(size_t count) {
  switch (count) {
    case 3:
      return {kX, kY, kZ};
    case 4:
      return {kX, kY, kZ, kIntensity};
    case 6:
      return {kX, kY, kZ, kRed, kGreen, kBlue};
    case 7:
      return {kX, kY, kZ, kIntensity, kRed, kGreen, kBlue};
    default:
      return {};
  }
}

const char* kColumnNames[] = {"x", "y", "z", "r", "g", "b", "intensity", "classification"};

std::string describe(const std::vector<Column>& columns) {
  std::string s;
  for (Column c : columns)
    s += (s.empty() ? "" : " ") + std::string(c == kSkip ? "_" : kColumnNames[c]);
  return s;
}

struct TextPoints : PointReader::Format {
  std::vector<Column> columns;  // fixed by the header or the first data row
  bool fromHeader = false;
  bool seenData = false;
  std::optional<bool> unitColors;  // colours are 0-1 floats; decided by the first coloured row
  std::array<std::string_view, kMaxColumns> fields{};

  explicit TextPoints(ByteSource s) : Format(std::move(s)) {
    info.format = PointFileFormat::Text;
    info.description = "text";
  }

  PointFileError fail(const std::string& reason) const {
    return PointFileError::atLine(src.name(), src.lineNo(), reason);
  }

  // The fields of a line into `fields`; their count (0: blank or comment).
  size_t split(std::string_view line) {
    FieldSplitter splitter{line};
    std::string_view field;
    size_t n = 0;
    for (FieldSplitter::Result r; (r = splitter.next(field)) != FieldSplitter::End; ++n) {
      if (r == FieldSplitter::Empty) throw fail("empty field (a ',' with no value beside it)");
      if (n == kMaxColumns)
        throw fail("more than " + std::to_string(kMaxColumns) + " fields on the line");
      fields[n] = field;
    }
    return n;
  }

  // The first data line: a header, a .pts count, or the first row (which fixes the layout).
  // True if the line is a row to read.
  bool firstLine(std::string_view line, size_t n) {
    seenData = true;
    if (isHeaderLine(line) || fields[0].starts_with("//")) {
      std::vector<Column> named(n);
      int found = 0;
      for (size_t i = 0; i < n; ++i) {
        named[i] = columnNamed(fields[i]);
        if (named[i] != kSkip && named[i] <= kZ) found |= 1 << named[i];
      }
      if (found == 7) {
        columns = std::move(named);
        fromHeader = true;
      }
      return false;
    }
    uint64_t ptsCount;
    if (n == 1 &&
        std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), ptsCount).ptr ==
            fields[0].data() + fields[0].size())
      return false;
    return true;
  }

  void fixLayout(size_t n) {
    columns = columnsByCount(n);
    if (columns.empty())
      throw fail("expected 3, 4, 6 or 7 numbers (x y z [intensity] [r g b]), found " +
                 std::to_string(n));
    for (Column c : columns) {
      info.hasColors = info.hasColors || c == kRed;
      info.hasIntensity = info.hasIntensity || c == kIntensity;
    }
  }

  void noteHeaderAttributes() {
    int colorChannels = 0;
    for (Column c : columns) {
      colorChannels += c == kRed || c == kGreen || c == kBlue;
      info.hasIntensity = info.hasIntensity || c == kIntensity;
      info.hasClassification = info.hasClassification || c == kClass;
    }
    info.hasColors = colorChannels == 3;
  }

  uint32_t colorChannel(std::string_view text, double v) {
    if (!unitColors) unitColors = text.find_first_of(".eE") != std::string_view::npos;
    if (*unitColors) {
      if (!(v >= 0.0 && v <= 1.0))
        throw fail("colour " + quoteValue(text) +
                   " is outside 0..1 (this file's colours are 0-1 floats, as its first coloured "
                   "row's)");
      return uint32_t(v * 255.0 + 0.5);
    }
    if (!(v >= 0.0 && v <= 255.0) || v != double(int(v)))
      throw fail("colour " + quoteValue(text) +
                 " is not an integer 0..255 (this file's colours are 0-255 integers, as its first "
                 "coloured row's; write 0-1 floats with a '.')");
    return uint32_t(v);
  }

  void row(PointChunk& c, size_t n) {
    if (n != columns.size())
      throw fail("expected " + std::to_string(columns.size()) + " numbers (" + describe(columns) +
                 "), found " + std::to_string(n));
    glm::dvec3 p(0.0);
    std::array<uint32_t, 3> rgb{0, 0, 0};
    float intensity = 0.0f;
    uint32_t classification = 0;
    for (size_t i = 0; i < n; ++i) {
      double v;
      if (const Number status = parseDouble(fields[i], v); status != Number::Ok)
        throw fail(badNumber(status, fields[i]));
      switch (columns[i]) {
        case kX:
        case kY:
        case kZ:
          p[columns[i]] = v;
          break;
        case kRed:
        case kGreen:
        case kBlue:
          rgb[columns[i] - kRed] = colorChannel(fields[i], v);
          break;
        case kIntensity:
          intensity = float(v);
          break;
        case kClass:
          if (!(v >= 0 && v <= 255) || v != double(int(v)))
            throw fail("classification " + quoteValue(fields[i]) + " is not an integer 0..255");
          classification = uint32_t(v);
          break;
        default:
          break;
      }
    }
    for (int a = 0; a < 3; ++a)
      if (std::isfinite(p[a] - origin[a]) && std::fabs(p[a] - origin[a]) > double(FLT_MAX))
        throw fail(quoteValue(fields[size_t(std::find(columns.begin(), columns.end(), Column(a)) -
                                            columns.begin())]) +
                   " is out of range for float");
    addPosition(c, p);
    if (info.hasColors) c.colors.push_back(packRgba(rgb[0], rgb[1], rgb[2]));
    if (info.hasIntensity) c.intensity.push_back(intensity);
    if (info.hasClassification) c.classification.push_back(uint8_t(classification));
  }

  void readInto(PointChunk& c, size_t maxPoints) override {
    std::string_view line;
    while (c.size() < maxPoints && src.line(line)) {
      if (src.lineNo() == 1 && line.starts_with("\xEF\xBB\xBF")) line.remove_prefix(3);
      if (!line.starts_with("//")) line = line.substr(0, line.find('#'));
      const size_t n = split(line);
      if (n == 0) continue;
      if (!seenData && !firstLine(line, n)) {
        if (fromHeader) noteHeaderAttributes();
        continue;
      }
      seenData = true;
      if (columns.empty()) fixLayout(n);
      row(c, n);
    }
  }
};

}  // namespace

std::unique_ptr<PointReader::Format> openTextPoints(ByteSource src) {
  return std::make_unique<TextPoints>(std::move(src));
}

}  // namespace lookout::scene
