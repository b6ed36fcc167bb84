// Point and sphere file loaders for `lookout cull` and `lookout render`.
//
// Formats (the rules in full: docs/conventions.md, "Point files"):
//   text  one point a line, fields separated by commas and/or whitespace (.xyz .csv .txt .pts
//         ...): x y z, optionally intensity and/or r g b (0-255 integers or 0-1 floats), or the
//         columns a header line names. Blank lines and `#` comments (whole-line or trailing) are
//         skipped; CRLF and a UTF-8 BOM are accepted. A first data line made only of words is a
//         header; any other non-number is an error. Numbers are read in double; "nan" and "inf"
//         are legal (the cull counts and culls them); a value that overflows float (1e40) is an
//         error; one too small for float (1e-50) becomes 0 or a denormal.
//   PLY   ascii, binary_little_endian or binary_big_endian 1.0; vertex x, y, z of any scalar
//         type, colours, intensity and classification (scene/ply_file.cpp); other properties
//         and elements, lists included, are skipped. Unknown header lines are warnings.
//   .f32  raw little-endian float32 x y z triples.
//   LAS   1.0-1.4, uncompressed, point formats 0-10 (scene/las_file.cpp); .laz is an error.
//
// Every error is a PointFileError whose what() is one line:
//   "<path>:<line>: <reason>"         text and the PLY header / ascii body (lines count from 1)
//   "<path>: byte <offset>: <reason>" binary data (offset from the start of the file)
//   "<path>: <reason>"                the file as a whole (cannot open, cannot read)
// Malformed input never crashes, never reads past the end and never allocates more than the
// data could hold (a lying vertex count is rejected before allocating).
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lookout::scene {

enum class PointFileFormat {
  Auto,  // by extension: .ply -> Ply, .f32 -> F32, .las -> Las, .pcd -> Pcd; otherwise by magic
         // ("ply\n", "LASF"), else Text
  Text,
  Ply,
  F32,
  Las,
  Pcd,  // PCL's Point Cloud Data (pcd_file.cpp)
};

struct PointFileError : std::runtime_error {
  std::string path;
  std::string reason;
  size_t line = 0;    // 1-based; 0 if the error is not at a line
  int64_t byte = -1;  // offset from the start of the file; -1 if the error is not at a byte

  static PointFileError atLine(const std::string& path, size_t line, const std::string& reason);
  static PointFileError atByte(const std::string& path, uint64_t byte, const std::string& reason);
  static PointFileError whole(const std::string& path, const std::string& reason);

 private:
  PointFileError(const std::string& message, std::string path_, std::string reason_)
      : std::runtime_error(message), path(std::move(path_)), reason(std::move(reason_)) {}
};

// The positions of the whole file as they are in it (no origin; scene/point_cloud.h loads a
// scene with its origin and attributes). Points have w = 1. An empty text or .f32 file gives
// zero points; a PLY file needs at least a header.
std::vector<glm::vec4> loadPoints(const std::string& path,
                                  PointFileFormat format = PointFileFormat::Auto);

// Text only: `x y z r` or `x,y,z,r` per line, same rules as points. Returns vec4(centre, r); r must
// be finite and >= 0 (the centre may be non-finite, like a point's).
std::vector<glm::vec4> loadSpheres(const std::string& path);

// The parsing cores, on in-memory data. `nameForErrors` is the path the messages name.
std::vector<glm::vec4> parsePointText(std::string_view text, const std::string& nameForErrors);
std::vector<glm::vec4> parseSphereText(std::string_view text, const std::string& nameForErrors);
std::vector<glm::vec4> parsePly(std::span<const std::byte> bytes, const std::string& nameForErrors);
std::vector<glm::vec4> parseF32(std::span<const std::byte> bytes, const std::string& nameForErrors);

}  // namespace lookout::scene
