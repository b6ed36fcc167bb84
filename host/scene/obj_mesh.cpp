#include "scene/obj_mesh.h"

#include "io/read_input.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lookout::scene {

namespace {

// tinyobjloader's messages end in newlines and may hold several lines: one line for ours.
std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

// The next blank-separated word of `line` from `at`, or "" at the end.
std::string_view nextWord(std::string_view line, size_t& at) {
  while (at < line.size() && isBlank(line[at])) ++at;
  const size_t start = at;
  while (at < line.size() && !isBlank(line[at])) ++at;
  return line.substr(start, at - start);
}

std::string vertexProblem(std::string_view line) {
  size_t at = 0;
  nextWord(line, at);  // "v"
  int count = 0;
  for (std::string_view word; !(word = nextWord(line, at)).empty(); ++count) {
    double v = 0;
    const std::string_view digits = word.size() > 1 && word[0] == '+' ? word.substr(1) : word;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(v)) {
      std::string problem = "'";  // appended, not '+': GCC 12's -Wrestrict misfires on that
      problem.append(word).append("' is not a finite number");
      return problem;
    }
  }
  // x y z, then an optional w, or a colour r g b (tinyobjloader's extension).
  if (count < 3 || count == 5 || count > 7)
    return "expected x y z [w] or x y z r g b, found " + std::to_string(count) + " numbers";
  return "";
}

}  // namespace

void checkObjVertices(std::string_view text, const std::string& path) {
  size_t lineNo = 0;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++lineNo;
    size_t at = 0;
    if (nextWord(line, at) != "v") continue;
    if (const std::string problem = vertexProblem(line); !problem.empty()) {
      std::string shown(line.substr(0, 60));
      while (!shown.empty() && isBlank(shown.back())) shown.pop_back();
      throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": vertex '" + shown +
                               "': " + problem);
    }
  }
}

bool isObjFile(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](char c) { return char(std::tolower(static_cast<unsigned char>(c))); });
  return ext == ".obj";
}

ObjMesh addObjMesh(MeshLibrary& library, const std::string& path) {
  return addObjMeshText(library, std::string(io::readInput(path).text()), path);
}

ObjMesh addObjMeshText(MeshLibrary& library, const std::string& text, const std::string& path) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = "";  // materials are not used; a missing .mtl is only a warning
  // tinyobjloader reads "nan", "inf", a word or a missing coordinate as 0: refused first.
  checkObjVertices(text, path);
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, "", config))
    throw std::runtime_error(
        path + ": " +
        (reader.Error().empty() ? std::string("cannot be read as OBJ") : oneLine(reader.Error())));
  const std::vector<tinyobj::real_t>& xyz = reader.GetAttrib().vertices;
  const size_t vertexCount = xyz.size() / 3;
  std::vector<glm::vec3> positions(vertexCount);
  for (size_t i = 0; i < vertexCount; ++i) {
    positions[i] = glm::vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    if (!(std::isfinite(positions[i].x) && std::isfinite(positions[i].y) &&
          std::isfinite(positions[i].z)))
      throw std::runtime_error(path + ": vertex " + std::to_string(i + 1) +
                               " is not a finite position");
  }

  std::vector<uint32_t> indices;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    size_t at = 0;
    for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const size_t n = shape.mesh.num_face_vertices[f];
      for (size_t k = 0; k < n; ++k) {
        const int v = shape.mesh.indices[at + k].vertex_index;
        if (v < 0 || size_t(v) >= vertexCount)
          throw std::runtime_error(path + ": face " + std::to_string(f + 1) + " of '" + shape.name +
                                   "' uses vertex " + std::to_string(v + 1) + "; the file has " +
                                   std::to_string(vertexCount));
      }
      if (n == 3)  // triangulate = true: anything else is a degenerate line or point face
        for (size_t k = 0; k < 3; ++k)
          indices.push_back(uint32_t(shape.mesh.indices[at + k].vertex_index));
      at += n;
    }
  }
  if (indices.empty()) throw std::runtime_error(path + ": no triangles (no 'f' lines)");

  // The bounding sphere: the centre of the box of the used vertices, the farthest one's distance.
  glm::vec3 lo = positions[indices[0]], hi = lo;
  for (const uint32_t i : indices) {
    lo = glm::min(lo, positions[i]);
    hi = glm::max(hi, positions[i]);
  }
  ObjMesh info;
  info.centre = 0.5f * (lo + hi);
  for (const uint32_t i : indices)
    info.radius = std::max(info.radius, glm::length(positions[i] - info.centre));
  if (!(info.radius > 0.0f))
    throw std::runtime_error(path + ": every vertex is at one point: nothing to draw");

  Mesh mesh;
  const size_t slash = path.find_last_of('/');
  mesh.name = slash == std::string::npos ? path : path.substr(slash + 1);
  mesh.firstIndex = uint32_t(library.indices.size());
  mesh.indexCount = uint32_t(indices.size());
  mesh.vertexOffset = int32_t(library.vertices.size());
  for (const glm::vec3& p : positions)
    library.vertices.emplace_back((p - info.centre) / info.radius, 1.0f);
  library.indices.insert(library.indices.end(), indices.begin(), indices.end());
  info.meshId = uint32_t(library.meshes.size());
  info.triangles = indices.size() / 3;
  library.meshes.push_back(std::move(mesh));
  return info;
}

}  // namespace lookout::scene
