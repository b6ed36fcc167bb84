#include "scene/file_axes.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace lookout::scene {

namespace {

glm::dvec3 unit(int axis) {
  glm::dvec3 v(0.0);
  v[axis] = 1.0;
  return v;
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "right-handed, z up" (the axes line's own words) anywhere after "axes:" in a comment.
std::optional<FileAxes> parseStated(std::string_view comment) {
  const size_t at = comment.find("axes:");
  if (at == std::string_view::npos) return std::nullopt;
  const std::string rest = lower(std::string(comment.substr(at + 5)));
  FileAxes a;
  if (rest.find("right-handed") != std::string::npos)
    a.rightHanded = true;
  else if (rest.find("left-handed") == std::string::npos)
    return std::nullopt;
  const size_t upAt = rest.find(" up");
  if (upAt == std::string::npos || upAt < 1) return std::nullopt;
  const char axis = rest[upAt - 1];
  if (axis < 'x' || axis > 'z') return std::nullopt;
  a.up = axis - 'x';
  a.upSign = upAt >= 2 && rest[upAt - 2] == '-' ? -1 : 1;
  a.source = "stated in the file";
  return a;
}

// The header comments of a PLY (before end_header) or the '#' lines of a text file.
std::optional<FileAxes> statedIn(std::string_view head, bool ply) {
  size_t start = 0;
  while (start < head.size()) {
    size_t end = head.find('\n', start);
    if (end == std::string_view::npos) end = head.size();
    const std::string_view line = head.substr(start, end - start);
    start = end + 1;
    if (ply && line.starts_with("end_header")) break;
    const bool comment = ply ? line.starts_with("comment ") : line.starts_with("#");
    if (comment)
      if (auto a = parseStated(line)) return a;
  }
  return std::nullopt;
}

std::string extension(const std::string& path) {
  return lower(std::filesystem::path(path).extension().string());
}

// The first bytes of a regular file; "" for anything else (a FIFO's data belong to the load).
std::string head(const std::string& path, size_t bytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return "";
  std::ifstream f(path, std::ios::binary);
  std::string s(bytes, '\0');
  f.read(s.data(), std::streamsize(bytes));
  s.resize(size_t(std::max<std::streamsize>(0, f.gcount())));
  return s;
}

FileAxes rightHanded(int up, const char* source) {
  return FileAxes{up, 1, true, source};
}

}  // namespace

bool isIdentity(const FileAxes& a) {
  return a.up == 1 && a.upSign == 1 && !a.rightHanded;
}

void parseUp(const std::string& text, FileAxes& a) {
  const bool negative = text.size() == 2 && text[0] == '-';
  const std::string axis = negative ? text.substr(1) : text;
  if (axis.size() != 1 || axis[0] < 'x' || axis[0] > 'z')
    throw std::invalid_argument("--up: expected x, y, z, -x, -y or -z, got '" + text + "'");
  a.up = axis[0] - 'x';
  a.upSign = negative ? -1 : 1;
}

void parseHandedness(const std::string& text, FileAxes& a) {
  if (text != "left" && text != "right")
    throw std::invalid_argument("--handedness: expected left or right, got '" + text + "'");
  a.rightHanded = text == "right";
}

std::optional<FileAxes> statedAxes(const std::string& path) {
  const std::string ext = extension(path);
  const std::string h = head(path, 65536);
  const bool ply = ext == ".ply" || h.starts_with("ply");
  if (ext == ".las" || ext == ".f32" || h.starts_with("LASF")) return std::nullopt;
  return statedIn(h, ply);
}

FileAxes defaultAxes(const std::string& path) {
  if (std::optional<FileAxes> stated = statedAxes(path)) return *stated;
  const std::string ext = extension(path);
  if (ext == ".las" || ext == ".laz") return rightHanded(2, "LAS");
  if (ext == ".gltf" || ext == ".glb") return rightHanded(1, "glTF");
  if (ext == ".obj") return rightHanded(1, "OBJ");
  if (ext == ".stl") return rightHanded(2, "STL");
  if (ext == ".ply") return rightHanded(1, "PLY");
  if (ext == ".pcd") return rightHanded(2, "PCD");
  if (ext == ".3mf") return rightHanded(2, "3MF");
  if (ext == ".3ds") return rightHanded(2, "3DS");
  if (ext == ".off" || ext == ".dae" || ext == ".fbx") return rightHanded(1, "mesh");
  if (ext == ".f32") return FileAxes{1, 1, false, "lookout's .f32"};
  // No known extension: the point reader's choice by magic, else text.
  const std::string h = head(path, 4);
  if (h == "LASF") return rightHanded(2, "LAS");
  if (h.starts_with("ply")) return rightHanded(1, "PLY");
  return rightHanded(2, "text");
}

std::string describe(const FileAxes& a) {
  std::string s = a.rightHanded ? "right-handed, " : "left-handed, ";
  s += a.upSign < 0 ? "-" : "";
  s += char('x' + a.up);
  s += " up";
  if (!a.source.empty()) s += " (" + a.source + ")";
  return s;
}

glm::dmat3 fileToWorld(const FileAxes& a) {
  const glm::dvec3 up = double(a.upSign) * unit(a.up);
  const glm::dvec3 right = unit(a.up == 0 ? 1 : 0);
  const glm::dvec3 forward = a.rightHanded ? glm::cross(up, right) : glm::cross(right, up);
  return glm::transpose(glm::dmat3(right, up, forward));  // GLM's columns are our rows
}

double determinant(const FileAxes& a) {
  return glm::determinant(fileToWorld(a));
}

glm::dvec3 toWorld(const FileAxes& a, const glm::dvec3& p) {
  return fileToWorld(a) * p + glm::dvec3(0.0);  // + 0: no -0 where an axis was negated
}

glm::dvec3 fromWorld(const FileAxes& a, const glm::dvec3& p) {
  return glm::transpose(fileToWorld(a)) * p + glm::dvec3(0.0);
}

glm::vec4 toWorld(const FileAxes& a, const glm::vec4& p) {
  // Each row has one entry +-1, so each product is a copy or a negation: exact.
  const glm::mat3 m(fileToWorld(a));
  return glm::vec4(m * glm::vec3(p), p.w);
}

void toWorld(const FileAxes& a, PointScene& s) {
  if (isIdentity(a)) return;
  for (glm::vec4& p : s.points) p = toWorld(a, p);
  s.origin = toWorld(a, s.origin);
  const Bounds b = toWorld(a, Bounds{glm::dvec3(s.boundsMin), glm::dvec3(s.boundsMax)});
  s.boundsMin = glm::vec3(b.min);
  s.boundsMax = glm::vec3(b.max);
}

void toWorld(const FileAxes& a, PointChunk& c) {
  if (isIdentity(a)) return;
  for (glm::vec4& p : c.points) p = toWorld(a, p);
}

Bounds toWorld(const FileAxes& a, const Bounds& b) {
  const glm::dvec3 p = toWorld(a, b.min), q = toWorld(a, b.max);
  return Bounds{glm::min(p, q), glm::max(p, q)};
}

void meshToWorld(const FileAxes& a, MeshLibrary& lib, uint32_t meshId) {
  if (isIdentity(a)) return;
  const Mesh& m = lib.meshes.at(meshId);
  uint32_t last = 0;
  bool any = false;
  for (uint32_t i = 0; i < m.indexCount; ++i) {
    last = std::max(last, lib.indices[m.firstIndex + i]);
    any = true;
  }
  if (any)
    for (uint32_t v = 0; v <= last; ++v) {
      glm::vec4& p = lib.vertices.at(size_t(int64_t(m.vertexOffset) + v));
      p = toWorld(a, p);
    }
  if (determinant(a) < 0)
    for (uint32_t t = 0; t + 2 < m.indexCount; t += 3)
      std::swap(lib.indices[m.firstIndex + t + 1], lib.indices[m.firstIndex + t + 2]);
}

}  // namespace lookout::scene
