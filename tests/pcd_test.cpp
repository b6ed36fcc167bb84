// PCD (PCL's Point Cloud Data, v0.7) files written here byte by byte from PCL's documented
// format (pointclouds.org, "The PCD (Point Cloud Data) file format") in its three encodings:
// read with their colours and intensity, and culled (`lookout cull --attributes`) to the same
// rows as the same points written as PLY; rendered with their colours.
#include "io/png_write.h"
#include "scene/point_cloud.h"
#include "scene/point_reader.h"
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

struct P {
  float x, y, z;
  uint8_t r, g, b;
  float intensity;
};

// A small cloud: a 5 x 4 grid at z = 2..5, each point its own colour and intensity.
std::vector<P> cloud() {
  std::vector<P> p;
  for (int i = 0; i < 20; ++i)
    p.push_back({float(i % 5) - 2.0f, float(i / 5) - 1.5f, 2.0f + 0.25f * float(i),
                 uint8_t(200 + i), uint8_t(10 * i), uint8_t(255 - 5 * i), float(100 + i)});
  return p;
}

// PCL's packed rgb: the bytes of 0x00RRGGBB, written in a float field.
uint32_t packed(const P& p) {
  return uint32_t(p.r) << 16 | uint32_t(p.g) << 8 | p.b;
}

template <class T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));  // little-endian: this test runs on x86-64 and arm64
  out.append(b, sizeof(T));
}

std::string header(size_t n, const char* data, const char* viewpoint = "0 0 0 1 0 0 0") {
  std::ostringstream h;
  h << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb intensity\n"
    << "SIZE 4 4 4 4 4\nTYPE F F F F F\nCOUNT 1 1 1 1 1\nWIDTH " << n << "\nHEIGHT 1\n"
    << "VIEWPOINT " << viewpoint << "\nPOINTS " << n << "\nDATA " << data << "\n";
  return h.str();
}

std::string pcdAscii(const std::vector<P>& pts) {
  std::ostringstream s;
  s.precision(9);
  s << header(pts.size(), "ascii");
  for (const P& p : pts)
    s << p.x << ' ' << p.y << ' ' << p.z << ' ' << std::bit_cast<float>(packed(p)) << ' '
      << p.intensity << '\n';
  return s.str();
}

std::string pcdBinary(const std::vector<P>& pts) {
  std::string s = header(pts.size(), "binary");
  for (const P& p : pts) {
    put(s, p.x), put(s, p.y), put(s, p.z), put(s, packed(p)), put(s, p.intensity);
  }
  return s;
}

// binary_compressed: each field's values for all points, then the next field's; LZF-coded as
// literal runs (LZF: a control byte 0..31 is a run of that many plus one literal bytes).
std::string pcdCompressed(const std::vector<P>& pts) {
  std::string raw;
  for (const P& p : pts) put(raw, p.x);
  for (const P& p : pts) put(raw, p.y);
  for (const P& p : pts) put(raw, p.z);
  for (const P& p : pts) put(raw, packed(p));
  for (const P& p : pts) put(raw, p.intensity);
  std::string lzf;
  for (size_t at = 0; at < raw.size(); at += 32) {
    const size_t n = std::min<size_t>(32, raw.size() - at);
    lzf += char(n - 1);
    lzf += raw.substr(at, n);
  }
  std::string s = header(pts.size(), "binary_compressed");
  put(s, uint32_t(lzf.size()));
  put(s, uint32_t(raw.size()));
  return s + lzf;
}

std::string plyAscii(const std::vector<P>& pts) {
  std::ostringstream s;
  s.precision(9);
  s << "ply\nformat ascii 1.0\nelement vertex " << pts.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
       "property uchar green\nproperty uchar blue\nproperty float intensity\nend_header\n";
  for (const P& p : pts)
    s << p.x << ' ' << p.y << ' ' << p.z << ' ' << int(p.r) << ' ' << int(p.g) << ' ' << int(p.b)
      << ' ' << p.intensity << '\n';
  return s.str();
}

fs::path scratch() {
  fs::path dir = fs::path(LOOKOUT_TEST_OUT) / "pcd";
  fs::create_directories(dir);
  return dir;
}

fs::path write(const std::string& name, const std::string& bytes) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

TEST(Pcd, EachEncodingReadsThePointsColoursAndIntensity) {
  const std::vector<P> pts = cloud();
  for (const auto& [name, bytes] : {std::pair{"a.pcd", pcdAscii(pts)},
                                    {"b.pcd", pcdBinary(pts)},
                                    {"c.pcd", pcdCompressed(pts)}}) {
    scene::PointReader r = scene::PointReader::open(write(name, bytes).string());
    EXPECT_EQ(r.info().format, scene::PointFileFormat::Pcd) << name;
    ASSERT_EQ(r.info().count, pts.size()) << name;
    EXPECT_TRUE(r.info().hasColors && r.info().hasIntensity) << name;
    EXPECT_TRUE(r.warnings().empty()) << name;
    std::vector<scene::PointChunk> chunks;
    size_t i = 0;
    for (scene::PointChunk c; r.next(c, 7);)  // chunk seams inside the file
      for (size_t k = 0; k < c.size(); ++k, ++i) {
        ASSERT_LT(i, pts.size());
        EXPECT_EQ(glm::vec3(c.points[k]), glm::vec3(pts[i].x, pts[i].y, pts[i].z)) << name << i;
        EXPECT_EQ(c.colors[k], scene::packRgba(pts[i].r, pts[i].g, pts[i].b)) << name << i;
        EXPECT_EQ(c.intensity[k], pts[i].intensity) << name << i;
      }
    EXPECT_EQ(i, pts.size()) << name;
  }
}

TEST(Pcd, CullsToTheSameRowsAsThePlyOfTheSamePoints) {
  const std::vector<P> pts = cloud();
  write("same.ply", plyAscii(pts));
  write("a.pcd", pcdAscii(pts));
  write("b.pcd", pcdBinary(pts));
  write("c.pcd", pcdCompressed(pts));
  // The same axes for both (their formats' defaults differ: PLY y up, PCD z up).
  const std::string cull = " --up z --backend cpu --eye 0,0,0 --target 0.5,0,1 --attributes --out ";
  ASSERT_EQ(runCommand("cull --points same.ply" + cull + "ply.csv", scratch().string()).exitCode,
            0);
  std::ifstream plyRows(scratch() / "ply.csv");
  const std::string expected((std::istreambuf_iterator<char>(plyRows)), {});
  ASSERT_GT(std::count(expected.begin(), expected.end(), '\n'), 3);
  for (const char* name : {"a", "b", "c"}) {
    const CommandResult r = runCommand(
        std::string("cull --points ") + name + ".pcd" + cull + name + ".csv", scratch().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream rows(scratch() / (std::string(name) + ".csv"));
    EXPECT_EQ(std::string((std::istreambuf_iterator<char>(rows)), {}), expected) << name;
  }
}

TEST(Pcd, RendersWithItsColours) {
  std::vector<P> pts = cloud();
  for (P& p : pts) p.r = 255, p.g = 0, p.b = 0;  // all red
  write("red.pcd", pcdBinary(pts));
  const CommandResult r = runCommand(
      "render --scene red.pcd --size 64x48 --point-size 4 --out red.png", scratch().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const io::PngImage img = io::readPng((scratch() / "red.png").string());
  size_t red = 0;
  for (size_t i = 0; i < img.rgba.size(); i += 4) red += img.rgba[i] == 255 && img.rgba[i + 1] == 0;
  EXPECT_GT(red, 20u);
}

TEST(Pcd, AViewpointIsStatedAndBadHeadersAreOneLine) {
  const std::vector<P> pts = cloud();
  std::string moved = pcdBinary(pts);
  moved.replace(moved.find("VIEWPOINT 0 0 0 1 0 0 0"), 23, "VIEWPOINT 1 2 3 1 0 0 0");
  scene::PointReader r = scene::PointReader::open(write("vp.pcd", moved).string());
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_NE(r.warnings()[0].find("VIEWPOINT 1 2 3 1 0 0 0"), std::string::npos);
  const auto error = [&](std::string bytes) {
    try {
      scene::PointReader::open(write("bad.pcd", bytes).string());
    } catch (const scene::PointFileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string noZ = pcdBinary(pts);
  noZ.replace(noZ.find("FIELDS x y z"), 12, "FIELDS x y w");
  EXPECT_NE(error(noZ).find("no x y z"), std::string::npos) << error(noZ);
  std::string shortBin = pcdBinary(pts);
  shortBin.resize(shortBin.size() - 10);
  EXPECT_NE(error(shortBin).find("the file holds 19 points"), std::string::npos) << error(shortBin);
  std::string sizes = pcdBinary(pts);
  sizes.replace(sizes.find("SIZE 4 4 4 4 4"), 14, "SIZE 4 4 4 4");
  EXPECT_NE(error(sizes).find("SIZE has 4 entries for 5 FIELDS"), std::string::npos)
      << error(sizes);
}

}  // namespace
}  // namespace lookout::test
