#include "scene/point_file.h"

#include "io/read_input.h"
#include "scene/parse_fields.h"
#include "scene/point_reader.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <new>
#include <optional>
#include <type_traits>
#include <utility>

namespace lookout::scene {

PointFileError PointFileError::atLine(const std::string& path, size_t line,
                                      const std::string& reason) {
  PointFileError e(path + ":" + std::to_string(line) + ": " + reason, path, reason);
  e.line = line;
  return e;
}

PointFileError PointFileError::atByte(const std::string& path, uint64_t byte,
                                      const std::string& reason) {
  PointFileError e(path + ": byte " + std::to_string(byte) + ": " + reason, path, reason);
  e.byte = int64_t(byte);
  return e;
}

PointFileError PointFileError::whole(const std::string& path, const std::string& reason) {
  return PointFileError(path + ": " + reason, path, reason);
}

namespace {

using Error = PointFileError;
using namespace parse;

// --- text ----------------------------------------------------------------------------------

// Rows of `wanted` numbers (3: points, w = 1; 4: spheres, w = r).
std::vector<glm::vec4> parseRows(std::string_view text, const std::string& name, int wanted) {
  const char* expected = wanted == 3 ? " numbers (x y z), found " : " numbers (x y z r), found ";
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 BOM
  // Reserving up front saves the regrowth copies and page faults (about half the time of a 10M
  // line file). A data row takes at least 2 * wanted bytes ("1 2 3\n"), which bounds a file of
  // blank lines; untouched reserved pages cost no memory.
  const size_t lineCount = size_t(std::count(text.begin(), text.end(), '\n')) + 1;
  std::vector<glm::vec4> rows;
  rows.reserve(std::min(lineCount, text.size() / (2 * size_t(wanted)) + 1));
  bool seenData = false;
  LineReader lines{text};
  for (std::string_view line; lines.next(line);) {
    line = line.substr(0, line.find('#'));  // comment to the end of the line
    FieldSplitter fields{line};
    float v[4] = {0, 0, 0, 1};
    std::string_view radiusText;
    int count = 0;
    bool header = false;
    std::string_view field;
    for (FieldSplitter::Result r; (r = fields.next(field)) != FieldSplitter::End; ++count) {
      if (r == FieldSplitter::Empty)
        throw Error::atLine(name, lines.lineNo, "empty field (a ',' with no value beside it)");
      float value;
      if (const Number status = parseFloat(field, value); status != Number::Ok) {
        if (!seenData && isHeaderLine(line)) {
          header = true;
          break;
        }
        throw Error::atLine(name, lines.lineNo, badNumber(status, field));
      }
      if (count < wanted) v[count] = value;
      if (count == 3) radiusText = field;
    }
    if (count == 0 && !header) continue;  // blank or comment-only line
    seenData = true;
    if (header) continue;
    if (count != wanted)
      throw Error::atLine(name, lines.lineNo,
                          "expected " + std::to_string(wanted) + expected + std::to_string(count));
    if (wanted == 4 && !(std::isfinite(v[3]) && v[3] >= 0.0f))
      throw Error::atLine(name, lines.lineNo,
                          "radius " + quoteValue(radiusText) + " must be finite and >= 0");
    rows.emplace_back(v[0], v[1], v[2], v[3]);
  }
  return rows;
}

// --- files ---------------------------------------------------------------------------------

using FileBytes = io::InputBytes;

FileBytes readFile(const std::string& path) {
  try {
    return io::readInput(path);
  } catch (const io::InputError& e) {
    throw Error::whole(path, e.reason);
  }
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return ext;
}

std::span<const std::byte> bytesOfText(std::string_view text) {
  return {reinterpret_cast<const std::byte*>(text.data()), text.size()};
}

bool hasPlyMagic(std::string_view text) {
  return text.starts_with("ply\n") || text.starts_with("ply\r\n");
}

}  // namespace

namespace {

std::vector<glm::vec4> readAll(PointReader reader) {
  std::vector<glm::vec4> points;
  points.reserve(size_t(reader.info().checkedCount));
  for (PointChunk c; reader.next(c, size_t(1) << 20);)
    points.insert(points.end(), c.points.begin(), c.points.end());
  return points;
}

}  // namespace

std::vector<glm::vec4> parsePointText(std::string_view text, const std::string& nameForErrors) {
  return readAll(PointReader::fromMemory(bytesOfText(text), nameForErrors, PointFileFormat::Text));
}

std::vector<glm::vec4> parseSphereText(std::string_view text, const std::string& nameForErrors) {
  return parseRows(text, nameForErrors, 4);
}

std::vector<glm::vec4> parsePly(std::span<const std::byte> bytes,
                                const std::string& nameForErrors) {
  return readAll(PointReader::fromMemory(bytes, nameForErrors, PointFileFormat::Ply));
}

std::vector<glm::vec4> parseF32(std::span<const std::byte> bytes,
                                const std::string& nameForErrors) {
  return readAll(PointReader::fromMemory(bytes, nameForErrors, PointFileFormat::F32));
}

std::vector<glm::vec4> loadPoints(const std::string& path, PointFileFormat format) {
  return readAll(PointReader::open(path, format));
}

std::vector<glm::vec4> loadSpheres(const std::string& path) {
  const FileBytes file = readFile(path);
  const std::string ext = lowerExtension(path);
  // Said plainly, instead of "'format' is not a number" from deep inside a PLY header.
  if (ext == ".ply" || ext == ".f32" || hasPlyMagic(file.text()))
    throw Error::whole(path, "spheres are read from text only (x y z r per line), not PLY or .f32");
  return parseSphereText(file.text(), path);
}

}  // namespace lookout::scene
