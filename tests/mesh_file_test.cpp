// The mesh importer (scene/mesh_file.h) over third-party files: Debian's assimp-testmodels
// (/usr/share/assimp/models, installed by scripts/setup). The expected values are read from the
// files here independently (the MTL's Kd, the OBJ's vertex colours, the glTF's JSON), not from
// Assimp.
#include "scene/mesh_file.h"
#include "support/errors.h"
#include "support/files.h"

#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace lookout::test {
namespace {

const std::string kModels = "/usr/share/assimp/models";

uint32_t rgb8(double r, double g, double b) {
  const auto c = [](double v) { return uint32_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  return c(r) | c(g) << 8 | c(b) << 16;
}

std::string errorOf(const std::string& path) {
  return test::errorOf<std::runtime_error>([&] { scene::readMeshFile(path); });
}

TEST(MeshFile, ObjWithMtlTakesEachMaterialsDiffuseColour) {
  std::set<uint32_t> kd;  // the MTL's Kd lines, read here
  std::istringstream mtl(readText(kModels + "/OBJ/spider.mtl"));
  for (std::string line; std::getline(mtl, line);) {
    std::istringstream words(line);
    std::string key;
    double r, g, b;
    if (words >> key && key == "Kd" && words >> r >> g >> b) kd.insert(rgb8(r, g, b));
  }
  ASSERT_GE(kd.size(), 3u);
  const scene::MeshFileData d = scene::readMeshFile(kModels + "/OBJ/spider.obj");
  EXPECT_EQ(d.formatName, "OBJ");
  EXPECT_GT(d.parts.size(), 1u) << "each group its own mesh";
  EXPECT_GT(d.triangles(), 1000u);
  for (const scene::MeshPart& p : d.parts) {
    ASSERT_TRUE(p.fileColors) << p.name;
    for (const uint32_t c : p.colors) EXPECT_TRUE(kd.count(c & 0xFFFFFF)) << p.name << " " << c;
  }
}

TEST(MeshFile, VertexColoursComeFromTheFile) {
  // "v x y z r g b": the colour of each position, read here.
  std::map<std::vector<float>, uint32_t> expected;
  std::istringstream obj(readText(kModels + "/OBJ/cube_with_vertexcolors.obj"));
  for (std::string line; std::getline(obj, line);) {
    std::istringstream words(line);
    std::string key;
    float x, y, z;
    double r, g, b;
    if (words >> key && key == "v" && words >> x >> y >> z >> r >> g >> b)
      expected[{x, y, z}] = rgb8(r, g, b);
  }
  ASSERT_EQ(expected.size(), 8u);
  const scene::MeshFileData d = scene::readMeshFile(kModels + "/OBJ/cube_with_vertexcolors.obj");
  ASSERT_EQ(d.triangles(), 12u);
  std::set<uint32_t> seen;
  for (const scene::MeshPart& p : d.parts) {
    ASSERT_EQ(p.colors.size(), p.positions.size());
    for (size_t i = 0; i < p.positions.size(); ++i) {
      const std::vector<float> v = {p.positions[i].x, p.positions[i].y, p.positions[i].z};
      ASSERT_TRUE(expected.count(v));
      EXPECT_EQ(p.colors[i] & 0xFFFFFF, expected[v]);
      seen.insert(p.colors[i] & 0xFFFFFF);
    }
  }
  EXPECT_EQ(seen.size(), 8u);
}

// The ring is one concave polygon (its outline and its hole joined by a seam): triangulated
// right, the triangles cover exactly the polygon's area (Newell's vector area, computed here);
// a fan across the hole would cover more.
TEST(MeshFile, AConcavePolygonIsTriangulatedInsideItself) {
  std::vector<glm::dvec3> v;
  double polygonArea = 0;
  std::istringstream obj(readText(kModels + "/OBJ/concave_polygon.obj"));
  for (std::string line; std::getline(obj, line);) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "v") {
      glm::dvec3 p;
      words >> p.x >> p.y >> p.z;
      v.push_back(p);
    } else if (key == "f") {
      std::vector<glm::dvec3> face;
      for (std::string w; words >> w;) face.push_back(v[size_t(std::stoi(w)) - 1]);
      glm::dvec3 sum(0.0);
      for (size_t i = 0; i < face.size(); ++i)
        sum += glm::cross(face[i], face[(i + 1) % face.size()]);
      polygonArea += 0.5 * glm::length(sum);
    }
  }
  ASSERT_GT(polygonArea, 0.0);
  const scene::MeshFileData d = scene::readMeshFile(kModels + "/OBJ/concave_polygon.obj");
  double area = 0;
  for (const scene::MeshPart& p : d.parts)
    for (size_t t = 0; t < p.indices.size(); t += 3) {
      const glm::dvec3 a(p.positions[p.indices[t]]), b(p.positions[p.indices[t + 1]]),
          c(p.positions[p.indices[t + 2]]);
      area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
  EXPECT_NEAR(area, polygonArea, 1e-4 * polygonArea);
  EXPECT_TRUE(d.parts[0].fileColors);  // Kd 0.141176 0.184314 0.411765
  EXPECT_EQ(d.parts[0].colors[0] & 0xFFFFFF, rgb8(0.141176, 0.184314, 0.411765));
}

TEST(MeshFile, PlyWithFacesIsAMeshAndWithoutIsAPointFile) {
  EXPECT_TRUE(scene::isMeshFile(kModels + "/PLY/cube.ply"));
  EXPECT_FALSE(scene::isMeshFile(kModels + "/PLY/points.ply"));
  EXPECT_TRUE(scene::isMeshFile(kModels + "/STL/Spider_ascii.stl"));
  EXPECT_TRUE(scene::isMeshFile("a.GLB"));
  EXPECT_FALSE(scene::isMeshFile("a.las"));
  const scene::MeshFileData d = scene::readMeshFile(kModels + "/PLY/cube.ply");
  EXPECT_EQ(d.formatName, "PLY");
  EXPECT_EQ(d.triangles(), 12u);  // 6 quads
  const glm::vec4 s = scene::meshBoundingSphere(d);
  EXPECT_NEAR(s.w, std::sqrt(3.0f) / 2.0f, 1e-5f);  // the unit cube 0..1
}

TEST(MeshFile, AsciiAndBinaryStlGiveTheSameMesh) {
  const scene::MeshFileData a = scene::readMeshFile(kModels + "/STL/Spider_ascii.stl");
  const scene::MeshFileData b = scene::readMeshFile(kModels + "/STL/Spider_binary.stl");
  EXPECT_EQ(a.formatName, "STL");
  EXPECT_EQ(a.triangles(), b.triangles());
  EXPECT_GT(a.triangles(), 1000u);
  const glm::vec4 sa = scene::meshBoundingSphere(a), sb = scene::meshBoundingSphere(b);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(sa[k], sb[k], 1e-4f * sa.w);
  for (const scene::MeshPart& p : a.parts) EXPECT_FALSE(p.fileColors) << "STL has no colour";
}

// glTF's baseColorFactor is linear (the glTF 2.0 spec): the colours are its sRGB encoding. Each
// node's mesh is a part of its own.
TEST(MeshFile, GltfBinaryTakesTheBaseColourPerNode) {
  const std::string path = kModels + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
  const std::string glb = readText(path);
  uint32_t jsonLength = 0;
  std::memcpy(&jsonLength, glb.data() + 12, 4);  // chunk 0: length, type "JSON", the JSON
  const nlohmann::json j = nlohmann::json::parse(glb.substr(20, jsonLength));
  const auto srgb = [](double c) {
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  };
  std::set<uint32_t> expected;
  for (const auto& m : j["materials"]) {
    const auto& f = m["pbrMetallicRoughness"]["baseColorFactor"];
    expected.insert(rgb8(srgb(f[0]), srgb(f[1]), srgb(f[2])));
  }
  const scene::MeshFileData d = scene::readMeshFile(path);
  EXPECT_EQ(d.formatName, "glTF 2.0");
  EXPECT_GT(d.parts.size(), 20u);
  std::set<uint32_t> seen;
  for (const scene::MeshPart& p : d.parts)
    for (const uint32_t c : p.colors) seen.insert(c & 0xFFFFFF);
  EXPECT_GT(seen.size(), 3u);
  for (const uint32_t c : seen) EXPECT_TRUE(expected.count(c)) << std::hex << c;
}

TEST(MeshFile, AFileOfVerticesOnlyIsPoints) {
  const std::string path = kModels + "/OBJ/point_cloud.obj";
  size_t vLines = 0;
  std::istringstream obj(readText(path));
  for (std::string line; std::getline(obj, line);) vLines += line.rfind("v ", 0) == 0;
  const scene::MeshFileData d = scene::readMeshFile(path);
  EXPECT_TRUE(d.parts.empty());
  EXPECT_EQ(d.points.size(), vLines);
}

TEST(MeshFile, Utf16AndOffAreRead) {
  EXPECT_EQ(scene::readMeshFile(kModels + "/OBJ/box_UTF16BE.obj").triangles(), 12u);
  EXPECT_EQ(scene::readMeshFile(kModels + "/OFF/Cube.off").triangles(), 12u);
}

TEST(MeshFile, EmptyAndBrokenFilesAreOneLineNamingTheFile) {
  const std::string empty = std::string(LOOKOUT_TEST_OUT) + "/mesh_empty.stl";
  std::ofstream(empty).flush();
  // A binary STL header (80 bytes) that promises 1000 triangles and holds none.
  const std::string cut = std::string(LOOKOUT_TEST_OUT) + "/mesh_cut.stl";
  std::ofstream(cut, std::ios::binary) << std::string(80, 'x') << std::string("\xE8\x03\0\0", 4);
  const std::string objEmpty = std::string(LOOKOUT_TEST_OUT) + "/mesh_empty.obj";
  std::ofstream(objEmpty) << "# no vertices\n";
  for (const std::string& path : {empty, cut, objEmpty}) {
    const std::string e = errorOf(path);
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace lookout::test
