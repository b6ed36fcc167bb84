#include "scene/mesh_file.h"

#include "scene/point_reader.h"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace lookout::scene {

namespace {

// Triangulate: ear clipping, so a concave polygon's triangles stay inside it. SortByPType: one
// primitive type per mesh, so points and lines are told from triangles. Not
// ValidateDataStructure, which refuses a mesh of vertices only (an OBJ point cloud): the face
// indices are checked here instead. The node transforms are applied here too (not
// PreTransformVertices, which merges meshes by material), so each node's mesh keeps its own
// bounding sphere.
constexpr unsigned kFlags = aiProcess_Triangulate | aiProcess_SortByPType;

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](char c) { return char(std::tolower(static_cast<unsigned char>(c))); });
  return text;
}

std::string extensionOf(const std::string& path) {
  const size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return lower(path.substr(dot + 1));
}

struct FormatName {
  const char* extension;
  MeshFormat format;
  const char* name;
};
constexpr FormatName kFormats[] = {
    {"obj", MeshFormat::Obj, "OBJ"},       {"ply", MeshFormat::Ply, "PLY"},
    {"stl", MeshFormat::Stl, "STL"},       {"gltf", MeshFormat::Gltf, "glTF 2.0"},
    {"glb", MeshFormat::Gltf, "glTF 2.0"}, {"off", MeshFormat::Off, "OFF"},
    {"dae", MeshFormat::Other, "COLLADA"}, {"fbx", MeshFormat::Other, "FBX"},
    {"3ds", MeshFormat::Other, "3DS"},     {"3mf", MeshFormat::Other, "3MF"},
};

uint8_t toByte(float v) {
  if (!(v > 0.0f)) return 0;  // NaN too
  return uint8_t(std::lround(std::min(v, 1.0f) * 255.0f));
}

// IEC 61966-2-1, as shaders/srgb.glsl.
float encodeSrgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

uint32_t packColor(const aiColor4D& c, bool linear) {
  const auto channel = [&](float v) { return toByte(linear ? encodeSrgb(v) : v); };
  return packRgba(channel(c.r), channel(c.g), channel(c.b), toByte(c.a));
}

// The material's colour, unless it is the importer's stand-in for "no material".
bool materialColor(const aiScene& scene, unsigned index, aiColor4D& color) {
  if (index >= scene.mNumMaterials) return false;
  const aiMaterial& m = *scene.mMaterials[index];
  aiString name;
  if (m.Get(AI_MATKEY_NAME, name) == AI_SUCCESS &&
      std::string(name.C_Str()) == AI_DEFAULT_MATERIAL_NAME)
    return false;
  return m.Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS ||
         m.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS;
}

struct Reader {
  const aiScene& scene;
  MeshFileData& data;
  const std::string& name;
  size_t lines = 0, strayPoints = 0;

  glm::vec3 place(const aiMatrix4x4& m, const aiVector3D& v, unsigned i) const {
    const aiVector3D p = m * v;
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
      throw std::runtime_error(name + ": vertex " + std::to_string(i + 1) +
                               " is not a finite position");
    return {p.x, p.y, p.z};
  }

  void addMesh(const aiMesh& mesh, const aiMatrix4x4& m) {
    const bool linear = data.format == MeshFormat::Gltf;
    const bool vertexColors = mesh.HasVertexColors(0);
    aiColor4D material;
    const bool hasMaterial = !vertexColors && materialColor(scene, mesh.mMaterialIndex, material);
    const auto colorOf = [&](unsigned i) {
      return packColor(vertexColors ? mesh.mColors[0][i] : material, linear);
    };
    if (!mesh.mVertices) return;
    if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || mesh.mNumFaces == 0 || !mesh.mFaces) {
      if (mesh.mPrimitiveTypes & aiPrimitiveType_LINE) ++lines;
      for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
        data.points.push_back(place(m, mesh.mVertices[i], i));
        if (vertexColors || hasMaterial) data.pointColors.push_back(colorOf(i));
      }
      return;
    }
    MeshPart part;
    part.name =
        mesh.mName.length ? mesh.mName.C_Str() : "mesh " + std::to_string(data.parts.size());
    part.positions.reserve(mesh.mNumVertices);
    for (unsigned i = 0; i < mesh.mNumVertices; ++i)
      part.positions.push_back(place(m, mesh.mVertices[i], i));
    part.indices.reserve(size_t(mesh.mNumFaces) * 3);
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3 || !face.mIndices) continue;  // SortByPType: triangles only
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= mesh.mNumVertices)
          throw std::runtime_error(name + ": face " + std::to_string(f + 1) + " uses vertex " +
                                   std::to_string(face.mIndices[k] + 1) + "; the mesh has " +
                                   std::to_string(mesh.mNumVertices));
      part.indices.insert(part.indices.end(), face.mIndices, face.mIndices + 3);
    }
    if (part.indices.empty()) return;
    if (vertexColors || hasMaterial) {
      part.fileColors = true;
      part.colors.reserve(mesh.mNumVertices);
      for (unsigned i = 0; i < mesh.mNumVertices; ++i) part.colors.push_back(colorOf(i));
    }
    data.parts.push_back(std::move(part));
  }

  void walk(const aiNode& node, const aiMatrix4x4& parent, int depth) {
    if (depth > 256) throw std::runtime_error(name + ": the node tree is deeper than 256");
    const aiMatrix4x4 m = parent * node.mTransformation;
    for (unsigned i = 0; i < node.mNumMeshes; ++i)
      if (node.mMeshes && node.mMeshes[i] < scene.mNumMeshes && scene.mMeshes[node.mMeshes[i]])
        addMesh(*scene.mMeshes[node.mMeshes[i]], m);
    for (unsigned i = 0; i < node.mNumChildren; ++i)
      if (node.mChildren && node.mChildren[i]) walk(*node.mChildren[i], m, depth + 1);
  }
};

std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && (text.back() == ' ' || text.back() == '\r')) text.pop_back();
  return text.empty() ? std::string("cannot be read") : text;
}

MeshFileData fromScene(const aiScene* scene, Assimp::Importer& importer, const std::string& ext,
                       const std::string& name) {
  if (!scene) throw std::runtime_error(name + ": " + oneLine(importer.GetErrorString()));
  MeshFileData data;
  data.formatName = ext;
  for (const FormatName& f : kFormats)
    if (ext == f.extension) {
      data.format = f.format;
      data.formatName = f.name;
    }
  Reader reader{*scene, data, name};
  if (scene->mRootNode) reader.walk(*scene->mRootNode, aiMatrix4x4(), 0);
  if (!data.parts.empty() && !data.points.empty()) {
    data.warnings.push_back(name + ": " + std::to_string(data.points.size()) +
                            " vertices of points or lines beside the triangles are not drawn");
    data.points.clear();
    data.pointColors.clear();
  } else if (data.parts.empty() && reader.lines > 0) {
    data.warnings.push_back(name +
                            ": the file has lines but no faces: its vertices are drawn as "
                            "points");
  }
  if (data.parts.empty() && data.points.empty())
    throw std::runtime_error(name + ": no vertices: nothing to draw");
  return data;
}

}  // namespace

size_t MeshFileData::triangles() const {
  size_t n = 0;
  for (const MeshPart& p : parts) n += p.indices.size() / 3;
  return n;
}

namespace {

// A UTF-16 text file (BOM FE FF or FF FE) as UTF-8, or "" if it is not one. Assimp's OBJ reader
// takes UTF-8 only; modellers on Windows write UTF-16.
std::string utf16AsUtf8(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char bom[2] = {};
  if (!in.read(bom, 2)) return "";
  const bool big = bom[0] == '\xFE' && bom[1] == '\xFF',
             little = bom[0] == '\xFF' && bom[1] == '\xFE';
  if (!big && !little) return "";
  std::string out;
  for (char u[2]; in.read(u, 2);) {
    const uint32_t c = big ? uint32_t(uint8_t(u[0])) << 8 | uint8_t(u[1])
                           : uint32_t(uint8_t(u[1])) << 8 | uint8_t(u[0]);
    if (c < 0x80) {
      out += char(c);
    } else if (c < 0x800) {
      out += char(0xC0 | c >> 6);
      out += char(0x80 | (c & 0x3F));
    } else {  // surrogates pass through as three bytes each: names only, never numbers
      out += char(0xE0 | c >> 12);
      out += char(0x80 | (c >> 6 & 0x3F));
      out += char(0x80 | (c & 0x3F));
    }
  }
  return out;
}

}  // namespace

MeshFileData readMeshFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error(path + ": is a directory, not a file");
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error("no such file: " + path);
  const std::string ext = extensionOf(path);
  if (ext == "obj")
    if (const std::string text = utf16AsUtf8(path); !text.empty())
      return readMeshMemory(std::as_bytes(std::span(text.data(), text.size())), ext, path);
  Assimp::Importer importer;
  return fromScene(importer.ReadFile(path, kFlags), importer, ext, path);
}

MeshFileData readMeshMemory(std::span<const std::byte> bytes, const std::string& hint,
                            const std::string& name) {
  Assimp::Importer importer;
  return fromScene(importer.ReadFileFromMemory(bytes.data(), bytes.size(), kFlags, hint.c_str()),
                   importer, lower(hint), name);
}

namespace {

void growBox(std::span<const glm::vec3> positions, glm::vec3& lo, glm::vec3& hi) {
  for (const glm::vec3& v : positions) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
}

float farthest(std::span<const glm::vec3> positions, const glm::vec3& c, float r) {
  for (const glm::vec3& v : positions) r = std::max(r, glm::length(v - c));
  return r;
}

}  // namespace

glm::vec4 meshBoundingSphere(const MeshFileData& data) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const MeshPart& p : data.parts) growBox(p.positions, lo, hi);
  const glm::vec3 c = 0.5f * (lo + hi);
  float r = 0.0f;
  for (const MeshPart& p : data.parts) r = farthest(p.positions, c, r);
  return {c, r};
}

MeshObjects addMeshParts(MeshLibrary& library, const MeshFileData& data, const std::string& path,
                         bool merge) {
  std::vector<MeshPart> merged;
  if (merge && data.parts.size() > 1) {
    MeshPart all;
    all.name = path;
    for (const MeshPart& p : data.parts) {
      const uint32_t base = uint32_t(all.positions.size());
      all.positions.insert(all.positions.end(), p.positions.begin(), p.positions.end());
      for (const uint32_t i : p.indices) all.indices.push_back(base + i);
      if (p.colors.empty())
        all.colors.insert(all.colors.end(), p.positions.size(), 0u);
      else
        all.colors.insert(all.colors.end(), p.colors.begin(), p.colors.end());
      all.fileColors = all.fileColors || p.fileColors;
    }
    if (!all.fileColors) all.colors.clear();
    merged.push_back(std::move(all));
  }
  const std::vector<MeshPart>& parts = merged.empty() ? data.parts : merged;
  MeshObjects objects;
  const size_t slash = path.find_last_of('/');
  const std::string file = slash == std::string::npos ? path : path.substr(slash + 1);
  for (const MeshPart& p : parts) {
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    growBox(p.positions, lo, hi);
    const glm::vec3 c = 0.5f * (lo + hi);
    const glm::vec4 sphere(c, farthest(p.positions, c, 0.0f));
    if (!(sphere.w > 0.0f))
      throw std::runtime_error(path + ": every vertex of '" + p.name +
                               "' is at one point: nothing to draw");
    Mesh mesh;
    mesh.name = parts.size() == 1 ? file : file + ": " + p.name;
    mesh.firstIndex = uint32_t(library.indices.size());
    mesh.indexCount = uint32_t(p.indices.size());
    mesh.vertexOffset = int32_t(library.vertices.size());
    // A merged part without colours has 0 (transparent black) for its vertices: the palette.
    for (size_t i = 0; i < p.positions.size(); ++i)
      library.vertices.emplace_back(
          (p.positions[i] - c) / sphere.w,
          p.colors.empty() || p.colors[i] == 0 ? kMeshPalette : meshVertexColor(p.colors[i]));
    library.indices.insert(library.indices.end(), p.indices.begin(), p.indices.end());
    objects.meshIds.push_back(uint32_t(library.meshes.size()));
    objects.spheres.push_back(sphere);
    library.meshes.push_back(std::move(mesh));
  }
  return objects;
}

const char* meshFileExtensions() {
  return ".obj .ply .stl .gltf .glb .off .dae .fbx .3ds .3mf";
}

namespace {

// A PLY header's "element face N" with N > 0, read from at most the first 64 KiB.
bool plyHasFaces(const std::string& path) {
  // A FIFO is read once, by the point reader: peeking here would take its data.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (size_t bytes = 0; bytes < 65536 && std::getline(in, line); bytes += line.size() + 1) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line == "end_header") return false;
    if (line.rfind("element face ", 0) == 0) {
      const std::string n = line.substr(13);
      return n.find_first_not_of("0 ") != std::string::npos;
    }
  }
  return false;
}

}  // namespace

bool isMeshFile(const std::string& path) {
  const std::string ext = extensionOf(path);
  if (ext == "ply") return plyHasFaces(path);
  for (const FormatName& f : kFormats)
    if (ext == f.extension) return true;
  return false;
}

}  // namespace lookout::scene
