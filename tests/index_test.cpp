// lookout index (index/): an index written by lookout read back by an independent reader written
// here from Potree 2.0's layout (OctreeLoader.js's hierarchy records, the DEFAULT encoding); a
// tiny index written byte by byte read by lookout's reader; the errors.
#include "index/chunk_plan.h"
#include "index/node_build.h"
#include "index/octree_build.h"
#include "index/potree_read.h"
#include "index/potree_write.h"
#include "scene/point_reader.h"
#include "support/bytes.h"
#include "support/files.h"
#include "support/run_command.h"
#include "support/scratch.h"
#include "support/spawn_lookout.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>
#include <tuple>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

uint64_t le(const std::string& b, size_t at, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= uint64_t(uint8_t(b[at + i])) << (8 * i);
  return v;
}

// A point as the test's own reader decodes it: the stored integers and the attributes.
using Decoded = std::tuple<int32_t, int32_t, int32_t, int, int, int, int, int>;

// The test's reader: the hierarchy chunk by chunk from the first (a proxy record names a later
// chunk whose first record is that node's own), each node's box halved from its parent's as
// Potree's loader does, each node's points decoded by the metadata's attribute list; the nodes'
// byte ranges must tile octree.bin.
struct ReadBack {
  json meta;
  size_t nodes = 0, leaves = 0, chunks = 0, proxies = 0;
  uint64_t points = 0;
  std::vector<Decoded> decoded;
  std::vector<std::string> problems;
};

ReadBack readBack(const fs::path& dir) {
  ReadBack r;
  r.meta = json::parse(readText(dir / "metadata.json"));
  const std::string h = readText(dir / "hierarchy.bin"), o = readText(dir / "octree.bin");
  const json& m = r.meta;
  const double scale[3] = {m["scale"][0], m["scale"][1], m["scale"][2]};
  const double offset[3] = {m["offset"][0], m["offset"][1], m["offset"][2]};
  size_t bytesPerPoint = 0;
  for (const json& a : m["attributes"]) bytesPerPoint += a["size"].get<size_t>();
  struct Pending {
    double min[3], max[3];
    int level;
  };
  struct Chunk {
    uint64_t at, size;
    Pending first;
  };
  Pending root;
  for (int a = 0; a < 3; ++a) {
    root.min[a] = m["boundingBox"]["min"][a];
    root.max[a] = m["boundingBox"]["max"][a];
  }
  root.level = 0;
  std::vector<Chunk> chunks{{0, m["hierarchy"]["firstChunkSize"].get<uint64_t>(), root}};
  std::vector<std::pair<uint64_t, uint64_t>> ranges;
  uint64_t recordsRead = 0;
  for (size_t k = 0; k < chunks.size(); ++k) {
    const Chunk chunk = chunks[k];
    ++r.chunks;
    if (chunk.size % 22 != 0 || chunk.at + chunk.size > h.size()) {
      r.problems.push_back("chunk " + std::to_string(k) + " outside hierarchy.bin");
      break;
    }
    std::vector<Pending> queue{chunk.first};
    const size_t records = chunk.size / 22;
    recordsRead += records;
    for (size_t i = 0; i < records; ++i) {
      if (i >= queue.size()) {
        r.problems.push_back("record " + std::to_string(i) + " has no node");
        break;
      }
      const Pending n = queue[i];
      const size_t at22 = chunk.at + 22 * i;
      const int type = uint8_t(h[at22]);
      const int mask = uint8_t(h[at22 + 1]);
      const uint64_t count = le(h, at22 + 2, 4), at = le(h, at22 + 6, 8),
                     size = le(h, at22 + 14, 8);
      if (type == 2) {
        ++r.proxies;
        if (i == 0) r.problems.push_back("a chunk whose first record is a proxy");
        chunks.push_back({at, size, n});
        continue;
      }
      ++r.nodes;
      if (type == 1) ++r.leaves;
      if ((type == 1) != (mask == 0))
        r.problems.push_back("type/mask mismatch at " + std::to_string(i));
      if (size != count * bytesPerPoint) r.problems.push_back("size at " + std::to_string(i));
      if (at + size > o.size()) {
        r.problems.push_back("past the end at " + std::to_string(i));
        break;
      }
      if (size) ranges.push_back({at, size});
      r.points += count;
      for (uint64_t q = 0; q < count; ++q) {
        size_t p = at + q * bytesPerPoint;
        int32_t xyz[3];
        int intensity = -1, cls = -1, rgb[3] = {-1, -1, -1};
        for (const json& a : m["attributes"]) {
          const std::string name = a["name"];
          if (name == "position")
            for (int c = 0; c < 3; ++c) xyz[c] = int32_t(uint32_t(le(o, p + 4 * c, 4)));
          else if (name == "intensity")
            intensity = int(le(o, p, 2));
          else if (name == "classification")
            cls = int(le(o, p, 1));
          else if (name == "rgb")
            for (int c = 0; c < 3; ++c) rgb[c] = int(le(o, p + 2 * c, 2)) >> 8;
          p += a["size"].get<size_t>();
        }
        for (int c = 0; c < 3; ++c) {
          const double v = xyz[c] * scale[c] + offset[c];
          if (!(v >= n.min[c] && v <= n.max[c]))
            r.problems.push_back("a point outside a level-" + std::to_string(n.level) +
                                 " node's box");
        }
        r.decoded.push_back(
            Decoded{xyz[0], xyz[1], xyz[2], intensity, cls, rgb[0], rgb[1], rgb[2]});
      }
      for (int c = 0; c < 8; ++c) {
        if (!(mask >> c & 1)) continue;
        Pending child = n;
        child.level = n.level + 1;
        for (int a = 0; a < 3; ++a) {
          const double half = (n.max[a] - n.min[a]) / 2;
          if (c >> (2 - a) & 1)
            child.min[a] = n.min[a] + half;
          else
            child.max[a] = n.min[a] + half;
        }
        queue.push_back(child);
      }
    }
    if (queue.size() != records)
      r.problems.push_back("masks name " + std::to_string(queue.size()) + " of " +
                           std::to_string(records));
  }
  if (recordsRead * 22 != h.size()) r.problems.push_back("hierarchy.bin has records no chunk has");
  std::sort(ranges.begin(), ranges.end());
  uint64_t next = 0;
  for (const auto& [at, size] : ranges) {
    if (at != next)
      r.problems.push_back("octree.bin: a gap or an overlap at " + std::to_string(at));
    next = at + size;
  }
  if (next != o.size()) r.problems.push_back("octree.bin has bytes no node names");
  return r;
}

// A text cloud with every attribute: x y z intensity r g b class, on a jittered grid and a dense
// cluster so that the tree has several levels.
std::string cloudText(int n, std::vector<std::array<double, 8>>& rows) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::ostringstream s;
  s << "x y z intensity r g b class\n";
  for (int i = 0; i < n; ++i) {
    const bool cluster = i % 3 == 0;
    std::array<double, 8> v{cluster ? 10 + 0.05 * u(rng) : 100 * u(rng),
                            cluster ? 5 + 0.05 * u(rng) : 50 * u(rng),
                            cluster ? 0.05 * u(rng) : 20 * u(rng),
                            double(int(u(rng) * 4000)),
                            double(i % 256),
                            double((i * 7) % 256),
                            double((i * 13) % 256),
                            double(i % 19)};
    char line[256];
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f %g %g %g %g %g\n", v[0], v[1], v[2], v[3],
                  v[4], v[5], v[6], v[7]);
    std::sscanf(line, "%lf %lf %lf", &v[0], &v[1], &v[2]);
    rows.push_back(v);
    s << line;
  }
  return s.str();
}

scene::PointReader textReader(const std::string& text) {
  return scene::PointReader::fromMemory(std::as_bytes(std::span(text.data(), text.size())),
                                        "cloud.txt", scene::PointFileFormat::Text);
}

// What the independent reader must find in an index of cloudText's `rows`.
ReadBack expectIndexOf(const fs::path& dir, const std::vector<std::array<double, 8>>& rows) {
  const ReadBack r = readBack(dir);
  for (const std::string& p : r.problems) ADD_FAILURE() << p;
  EXPECT_EQ(r.points, rows.size());
  EXPECT_EQ(r.meta["points"], rows.size());
  EXPECT_EQ(r.meta["version"], "2.0");
  EXPECT_EQ(r.meta["encoding"], "DEFAULT");
  EXPECT_GT(r.nodes, 9u);  // more than a root and its children
  EXPECT_GE(r.meta["hierarchy"]["depth"], 3);
  EXPECT_GT(r.leaves, 0u);
  // The spacing rule: the root's is its cube's side / 128.
  const double side =
      double(r.meta["boundingBox"]["max"][0]) - double(r.meta["boundingBox"]["min"][0]);
  EXPECT_DOUBLE_EQ(double(r.meta["spacing"]), side / 128);
  // Every input point, once, with its attributes: the expected integers computed here from the
  // metadata's scale and offset.
  const double s = r.meta["scale"][0];
  std::vector<Decoded> expected;
  for (const auto& v : rows) {
    int32_t q[3];
    for (int a = 0; a < 3; ++a)
      q[a] = int32_t(std::lround((v[a] - double(r.meta["offset"][a])) / s));
    expected.push_back(
        Decoded{q[0], q[1], q[2], int(v[3]), int(v[7]), int(v[4]), int(v[5]), int(v[6])});
  }
  std::vector<Decoded> got = r.decoded;
  std::sort(expected.begin(), expected.end());
  std::sort(got.begin(), got.end());
  EXPECT_TRUE(got == expected);
  // How far a point moved: at most half a step.
  EXPECT_LE(s, 1e-6);
  // Text is right-handed, z up: the index's own axes, the coordinates kept.
  EXPECT_EQ(r.meta["lookout"]["axes"]["up"], "z");
  EXPECT_EQ(r.meta["lookout"]["axes"]["handedness"], "right");
  return r;
}

TEST(Index, WrittenIndexReadBackByAnIndependentReader) {
  std::vector<std::array<double, 8>> rows;
  const std::string text = cloudText(6000, rows);
  const fs::path dir = scratchFile("index_scratch", "cloud.idx");
  fs::remove_all(dir);
  fs::create_directories(dir);
  index::BuildOptions options;
  options.maxLeafPoints = 300;
  options.chunkPoints = 1000;
  index::Octree t = index::buildOctree([&] { return textReader(text); }, options);
  index::writePotree(t, dir.string());
  const ReadBack r = expectIndexOf(dir, rows);
  EXPECT_EQ(r.nodes, t.nodes.size());
  EXPECT_EQ(r.meta["hierarchy"]["depth"], t.depth);
}

// Out of core: 6000 points in chunks of at most 700, through the chunk files; the same checks.
TEST(Index, ChunkedBuildReadBackByAnIndependentReader) {
  std::vector<std::array<double, 8>> rows;
  const std::string text = cloudText(6000, rows);
  const fs::path dir = scratchFile("index_scratch", "chunked.idx");
  fs::remove_all(dir);
  fs::create_directories(dir);
  index::BuildOptions options;
  options.maxLeafPoints = 300;
  options.chunkPoints = 1000;
  options.maxChunkPoints = 700;
  options.scratchDir = (dir / "chunks").string();
  std::vector<index::BuildPhase> phases;
  index::NodeWriter writer(dir.string());
  index::Octree t =
      index::buildOctree([&] { return textReader(text); }, options,
                         [&](const index::Octree& tree, index::OctreeNode& n,
                             std::span<const index::IndexPoint> p) { writer.write(tree, n, p); },
                         [&](index::BuildPhase phase, uint64_t, uint64_t) {
                           if (phases.empty() || phases.back() != phase) phases.push_back(phase);
                         });
  writer.close();
  EXPECT_FALSE(fs::exists(dir / "chunks"));  // the chunk files are gone with their directory
  index::writeMetadata(t, dir.string(), index::writeHierarchy(t, dir.string(), 4));
  const ReadBack r = expectIndexOf(dir, rows);
  EXPECT_EQ(r.nodes, t.nodes.size());
  const std::vector<index::BuildPhase> all{index::BuildPhase::Counting, index::BuildPhase::Cells,
                                           index::BuildPhase::Storing, index::BuildPhase::Nodes};
  EXPECT_EQ(phases, all);
}

// A hierarchy of step 2: the nodes two levels below a chunk's root with children are proxies
// there and roots of chunks of their own; both readers find the tree the writer had.
TEST(Index, HierarchyInChunksOfTwoLevels) {
  std::vector<std::array<double, 8>> rows;
  const std::string text = cloudText(6000, rows);
  const fs::path dir = scratchFile("index_scratch", "step2.idx");
  fs::remove_all(dir);
  fs::create_directories(dir);
  index::BuildOptions options;
  options.maxLeafPoints = 100;
  index::Octree t = index::buildOctree([&] { return textReader(text); }, options);
  ASSERT_GE(t.depth, 5);
  index::writePotree(t, dir.string(), 2);
  const ReadBack r = expectIndexOf(dir, rows);
  EXPECT_EQ(r.nodes, t.nodes.size());
  EXPECT_GT(r.chunks, 2u);
  EXPECT_EQ(r.proxies, r.chunks - 1);
  EXPECT_EQ(r.meta["hierarchy"]["stepSize"], 2);
  // The first chunk: the root, then every node of levels 1 and 2, no deeper one.
  size_t upToTwo = 0;
  for (const index::OctreeNode& n : t.nodes) upToTwo += n.level <= 2;
  EXPECT_EQ(r.meta["hierarchy"]["firstChunkSize"], 22 * upToTwo);
  index::PotreeIndex ix = index::openPotree(dir.string());
  ASSERT_EQ(ix.tree.nodes.size(), t.nodes.size());
  for (size_t i = 0; i < t.nodes.size(); ++i) {
    EXPECT_EQ(ix.tree.nodes[i].name, t.nodes[i].name);
    EXPECT_EQ(ix.tree.nodes[i].childMask, t.nodes[i].childMask);
    EXPECT_EQ(ix.tree.nodes[i].count, t.nodes[i].count);
    EXPECT_EQ(ix.tree.nodes[i].byteOffset, t.nodes[i].byteOffset);
    EXPECT_EQ(ix.tree.nodes[i].type, t.nodes[i].type) << t.nodes[i].name;
  }
}

// The grid rule: an inner node holds at most one point in each of its box's 128³ cells.
void expectOnePointPerCell(const index::Octree& t) {
  size_t inner = 0;
  for (const index::OctreeNode& n : t.nodes) {
    if (n.type != index::NodeType::Normal) continue;
    ++inner;
    std::vector<std::array<int, 3>> cells;
    for (uint64_t i = 0; i < n.count; ++i) {
      const glm::dvec3 p = index::decode(t.quantization, t.points[n.first + i]);
      std::array<int, 3> c;
      for (int a = 0; a < 3; ++a)
        c[a] = std::min(127, int((p[a] - n.box.min[a]) / (n.box.max[a] - n.box.min[a]) * 128));
      cells.push_back(c);
    }
    std::sort(cells.begin(), cells.end());
    EXPECT_TRUE(std::adjacent_find(cells.begin(), cells.end()) == cells.end()) << n.name;
  }
  EXPECT_GT(inner, 0u);
}

// The chunk plan's cell of a point is the level-7 node the octree's descent reaches (childBox's
// middles), also for points exactly on a boundary.
TEST(Index, CellCountsAgreeWithTheDescent) {
  const index::Box cube{glm::dvec3(-3.7, 0.1, 1e5), glm::dvec3(-3.7, 0.1, 1e5) + glm::dvec3(9.3)};
  const index::CellCounts cells(cube);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 3000; ++i) {
    glm::dvec3 p = cube.min + glm::dvec3(u(rng), u(rng), u(rng)) * 9.3;
    index::Box box = cube;
    uint32_t x = 0, y = 0, z = 0;
    if (i % 2) {  // on a boundary: a level-k middle along each axis
      for (int a = 0; a < 3; ++a) {
        index::Box b = cube;
        for (int k = 0; k < 1 + i % 7; ++k) b = index::childBox(b, (i >> k & 1) ? 7 : 0);
        p[a] = index::childBox(b, 7).min[a];
      }
    }
    for (int level = 0; level < 7; ++level) {
      const int c = index::childIndex(box, p);
      x = 2 * x + (c >> 2 & 1);
      y = 2 * y + (c >> 1 & 1);
      z = 2 * z + (c & 1);
      box = index::childBox(box, c);
    }
    EXPECT_EQ(cells.cellOf(p), (x * 128 + y) * 128 + z) << i;
  }
}

TEST(Index, InnerNodesHoldOnePointPerGridCell) {
  std::vector<std::array<double, 8>> rows;
  const std::string text = cloudText(4000, rows);
  index::BuildOptions options;
  options.maxLeafPoints = 200;
  expectOnePointPerCell(index::buildOctree([&] { return textReader(text); }, options));
  // Chunked: the upper nodes sample as the points stream past, by the same rule.
  options.maxChunkPoints = 500;
  options.scratchDir = scratchFile("index_scratch", "cells.chunks").string();
  expectOnePointPerCell(index::buildOctree([&] { return textReader(text); }, options));
}

// One entry of metadata.json's "attributes", as PotreeConverter 2.0 writes it.
std::string attributeJson(const char* name, int size, int elements, const char* type,
                          const char* min, const char* max) {
  return std::string("    {\"name\": \"") + name +
         "\", \"description\": \"\", \"size\": " + std::to_string(size) +
         ", \"numElements\": " + std::to_string(elements) +
         ", \"elementSize\": " + std::to_string(size / elements) + ",\n     \"type\": \"" + type +
         "\", \"min\": [" + min + "], \"max\": [" + max + "]}";
}

// The keys of a hand-made index's metadata.json that differ from one test's index to another's.
struct IndexMetadata {
  const char* name;
  int points, firstChunkSize, depth;
  const char* offset;  // "x, y, z", as are scale and the box's corners
  const char* scale;
  const char* spacing;
  const char* boxMin;
  const char* boxMax;
  const char* encoding;
  std::vector<std::string> attributes;  // attributeJson
};

// A hand-made index's three files in `dir`.
void writeIndexFiles(const fs::path& dir, std::span<const std::byte> octree,
                     std::span<const std::byte> hierarchy, const IndexMetadata& m) {
  writeBytes(dir / "octree.bin", octree);
  writeBytes(dir / "hierarchy.bin", hierarchy);
  std::string attributes;
  for (const std::string& a : m.attributes) attributes += (attributes.empty() ? "" : ",\n") + a;
  std::ofstream(dir / "metadata.json")
      << "{\n  \"version\": \"2.0\", \"name\": \"" << m.name
      << "\", \"description\": \"\", \"points\": " << m.points << ", \"projection\": \"\",\n"
      << "  \"hierarchy\": {\"firstChunkSize\": " << m.firstChunkSize
      << ", \"stepSize\": 4, \"depth\": " << m.depth << "},\n"
      << "  \"offset\": [" << m.offset << "], \"scale\": [" << m.scale
      << "], \"spacing\": " << m.spacing << ",\n"
      << "  \"boundingBox\": {\"min\": [" << m.boxMin << "], \"max\": [" << m.boxMax << "]},\n"
      << "  \"encoding\": \"" << m.encoding << "\",\n"
      << "  \"attributes\": [\n"
      << attributes << "\n  ]\n}";
}

// A tiny index by hand: the root (1 point) with children 0 and 5; child 5 a proxy whose chunk
// follows; an extra attribute (gps-time, double) to skip; 16-bit colours.
void writeTinyIndex(const fs::path& dir, bool truncateOctree = false) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const int pointBytes = 12 + 8 + 6;
  Bytes octree;
  const auto point = [&](int32_t x, int32_t y, int32_t z, uint16_t r, uint16_t g, uint16_t b) {
    octree.le(x).le(y).le(z).le(1234.5).le(r).le(g).le(b);
  };
  point(500, 500, 500, 0xff00, 0x8000, 0x0100);  // root
  point(100, 200, 300, 0x0000, 0xffff, 0x0000);  // r0
  point(900, 100, 800, 0x1200, 0x3400, 0x5600);  // r5 (x upper, z upper)
  point(950, 150, 950, 0xab00, 0xcd00, 0xef00);  // r5
  Bytes h;
  const auto record = [&](uint8_t type, uint8_t mask, uint32_t n, uint64_t at, uint64_t size) {
    h.le(type).le(mask).le(n).le(at).le(size);
  };
  record(0, 0b00100001, 1, 0, pointBytes);
  record(1, 0, 1, pointBytes, pointBytes);
  record(2, 0, 0, 66, 22);  // proxy: the chunk at byte 66
  record(1, 0, 2, 2 * pointBytes, 2 * pointBytes);
  writeIndexFiles(
      dir, truncateOctree ? octree.first(octree.size() - 1) : octree.span(), h.span(),
      {"tiny",
       4,
       66,
       1,
       "1000, 2000, 3000",
       "0.01, 0.01, 0.01",
       "0.078125",
       "1000, 2000, 3000",
       "1010, 2010, 3010",
       "DEFAULT",
       {attributeJson("position", 12, 3, "int32", "1001, 2001, 3003", "1009.5, 2005, 3009.5"),
        attributeJson("gps-time", 8, 1, "double", "0", "2000"),
        attributeJson("rgb", 6, 3, "uint16", "0, 0, 0", "65535, 65535, 65535")}});
}

TEST(Index, ReadsAHandMadeIndexWithAProxyAndAnAttributeItSkips) {
  const fs::path dir = scratchFile("index_scratch", "tiny.idx");
  writeTinyIndex(dir);
  index::PotreeIndex ix = index::openPotree(dir.string());
  index::readAllPoints(ix);
  const index::Octree& t = ix.tree;
  ASSERT_EQ(t.nodes.size(), 3u);
  EXPECT_EQ(t.nodes[0].name, "r");
  EXPECT_EQ(t.nodes[1].name, "r0");
  EXPECT_EQ(t.nodes[2].name, "r5");
  EXPECT_EQ(t.nodes[0].childMask, 0b00100001);
  EXPECT_EQ(t.nodes[2].count, 2u);
  EXPECT_EQ(t.nodes[2].byteOffset, 52u);
  // r5: x upper half, y lower, z upper.
  EXPECT_EQ(t.nodes[2].box.min, glm::dvec3(1005, 2000, 3005));
  EXPECT_EQ(t.nodes[2].box.max, glm::dvec3(1010, 2005, 3010));
  EXPECT_EQ(t.depth, 1);
  ASSERT_EQ(t.points.size(), 4u);
  EXPECT_EQ(index::decode(t.quantization, t.points[0]), glm::dvec3(1005, 2005, 3005));
  EXPECT_EQ(index::decode(t.quantization, t.points[3]), glm::dvec3(1009.5, 2001.5, 3009.5));
  EXPECT_EQ(t.points[0].color, scene::packRgba(0xff, 0x80, 0x01));
  EXPECT_EQ(t.points[3].color, scene::packRgba(0xab, 0xcd, 0xef));
  EXPECT_TRUE(t.hasColors);
  EXPECT_FALSE(t.hasIntensity);
  // No "lookout" key: a PotreeConverter index, from a LAS: right-handed, z up.
  EXPECT_EQ(t.axes.up, 2);
  EXPECT_TRUE(t.axes.rightHanded);
}

// A BROTLI index of one node of two points, by hand. The node's bytes once decompressed (52,
// PotreeConverter's layout: each attribute for every point, in metadata order):
//   position, 16 bytes a point: u64 Morton code of the coordinates' upper 16 bits, then of the
//     lower 16 bits (x bit i at code bit 3i, y at 3i + 1, z at 3i + 2):
//     point 0 (1, 2, 3):          upper 0,  lower 2^0 (x0) + 2^2 (z0) + 2^4 (y1) + 2^5 (z1) = 53
//     point 1 (65541, 7, 131072): upper 2^0 (x16) + 2^5 (z17) = 33,
//                                 lower 2^0 + 2^6 (x = 5) + 2^1 + 2^4 + 2^7 (y = 7) = 211
//   intensity, u16: 1000, 7
//   rgb, 8 bytes a point: u64 Morton code of the 16-bit r, g, b (r bit i at 3i, g 3i+1, b 3i+2):
//     point 0 (0x0100, 0x0300, 0x8000): 2^24 + 2^25 + 2^28 + 2^47;  point 1 (0, 0, 0x0100): 2^26
// compressed by Debian's brotli 1.0.9 CLI when this test was written (brotli -q 6 -c raw.bin |
// xxd -i), not by the library the reader uses.
constexpr unsigned char kBrotliNode[] = {
    0xa1, 0x98, 0x01, 0x00, 0x20, 0x50, 0x93, 0xbb, 0xed, 0x7f, 0xfb, 0x79, 0x40, 0x09,
    0xe4, 0x1e, 0x80, 0x27, 0x12, 0x6c, 0xc0, 0x01, 0x05, 0x12, 0x20, 0x6c, 0x03, 0x0d,
    0x76, 0x0e, 0xce, 0x97, 0xdd, 0x3b, 0xd1, 0x9c, 0xaf, 0xac, 0x58, 0x37, 0x00};

void writeBrotliIndex(const fs::path& dir, size_t bytes = sizeof kBrotliNode) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  Bytes octree;
  for (size_t i = 0; i < bytes; ++i) octree.le(kBrotliNode[i]);
  Bytes h;
  h.le(uint8_t(1)).le(uint8_t(0)).le(uint32_t(2)).le(uint64_t(0)).le(uint64_t(bytes));
  writeIndexFiles(dir, octree.span(), h.span(),
                  {"brotli",
                   2,
                   22,
                   0,
                   "10, 20, 30",
                   "0.001, 0.001, 0.001",
                   "2",
                   "10, 20, 30",
                   "266, 276, 286",
                   "BROTLI",
                   {attributeJson("position", 12, 3, "int32", "10.001, 20.002, 30.003",
                                  "75.541, 20.007, 161.072"),
                    attributeJson("intensity", 2, 1, "uint16", "7", "1000"),
                    attributeJson("rgb", 6, 3, "uint16", "0, 0, 256", "256, 768, 32768")}});
}

TEST(Index, ReadsAHandMadeBrotliNode) {
  const fs::path dir = scratchFile("index_scratch", "brotli.idx");
  writeBrotliIndex(dir);
  index::PotreeIndex ix = index::openPotree(dir.string());
  EXPECT_EQ(ix.encoding, "BROTLI");
  const std::vector<index::IndexPoint> p = index::readNodePoints(ix, 0);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(std::tie(p[0].x, p[0].y, p[0].z), std::make_tuple(1, 2, 3));
  EXPECT_EQ(std::tie(p[1].x, p[1].y, p[1].z), std::make_tuple(65541, 7, 131072));
  EXPECT_EQ(p[0].intensity, 1000);
  EXPECT_EQ(p[1].intensity, 7);
  EXPECT_EQ(p[0].color, scene::packRgba(0x01, 0x03, 0x80));  // 16-bit colours, the upper byte
  EXPECT_EQ(p[1].color, scene::packRgba(0x00, 0x00, 0x01));
  EXPECT_EQ(index::decode(ix.tree.quantization, p[1]),
            glm::dvec3(10, 20, 30) + glm::dvec3(65541, 7, 131072) * 0.001);
  // A cut stream is one line naming the node, never points made up.
  writeBrotliIndex(dir, 30);
  ix = index::openPotree(dir.string());
  try {
    index::readNodePoints(ix, 0);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("octree.bin: node r's 30 BROTLI bytes do not decode to 2 "
                                         "points of 26 bytes"),
              std::string::npos)
        << e.what();
  }
}

std::string openError(const fs::path& dir) {
  try {
    index::openPotree(dir.string());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Index, ReaderNamesWhatIsWrong) {
  const fs::path dir = scratchFile("index_scratch", "bad.idx");
  writeTinyIndex(dir, true);
  EXPECT_NE(openError(dir).find("octree.bin: node r5's bytes 52+52 pass the end (103 bytes)"),
            std::string::npos)
      << openError(dir);

  const auto editMeta = [&](const std::string& from, const std::string& to) {
    writeTinyIndex(dir);
    std::string m = readText(dir / "metadata.json");
    m.replace(m.find(from), from.size(), to);
    std::ofstream(dir / "metadata.json") << m;
    return openError(dir);
  };
  EXPECT_NE(
      editMeta("\"DEFAULT\"", "\"LAZ\"").find("encoding \"LAZ\" is neither DEFAULT nor BROTLI"),
      std::string::npos);
  EXPECT_NE(editMeta("\"2.0\"", "\"1.8\"").find("version \"1.8\" is not 2.0"), std::string::npos);
  EXPECT_NE(editMeta("\"points\": 4", "\"points\": 5").find("the nodes hold 4 points"),
            std::string::npos);
  EXPECT_NE(editMeta("{", "[").find("metadata.json: not JSON"), std::string::npos);

  // A child mask naming a node the chunk does not hold.
  writeTinyIndex(dir);
  std::string h = readText(dir / "hierarchy.bin");
  h[1] = char(0b00100011);
  std::ofstream(dir / "hierarchy.bin", std::ios::binary) << h;
  EXPECT_NE(openError(dir).find("hierarchy.bin: the chunk at byte 0 holds 3 records but its child "
                                "masks name 4 nodes"),
            std::string::npos)
      << openError(dir);
  EXPECT_NE(openError(scratchFile("index_scratch", "none")).find("metadata.json: cannot open it"),
            std::string::npos);
}

TEST(Index, CommandKeepsALasExactAndWritesAtomically) {
  const fs::path work = scratchFile("index_scratch", "cli");
  fs::remove_all(work);
  fs::create_directories(work);
  ASSERT_EQ(runCommand("gen-points --count 5000 --colors --offset 500000,4200000,30 --out t.las",
                       work.string())
                .exitCode,
            0);
  const CommandResult r =
      runCommand("index t.las --out t.idx --max-leaf-points 500", work.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("scale   0.001, the LAS's own: every point exact"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("axes    right-handed, z up (LAS)"), std::string::npos) << r.out;
  // Every point decodes to the double the LAS reader gives, with its colour, intensity, class.
  index::PotreeIndex ix = index::openPotree((work / "t.idx").string());
  index::readAllPoints(ix);
  using Full = std::tuple<double, double, double, uint32_t, uint16_t, uint8_t>;
  std::vector<Full> got, want;
  for (const index::IndexPoint& p : ix.tree.points) {
    const glm::dvec3 v = index::decode(ix.tree.quantization, p);
    got.push_back({v.x, v.y, v.z, p.color, p.intensity, p.classification});
  }
  scene::PointReader reader = scene::PointReader::open((work / "t.las").string());
  reader.keepFilePositions(true);
  for (scene::PointChunk c; reader.next(c, 4096);)
    for (size_t i = 0; i < c.size(); ++i)
      want.push_back({c.filePositions[i].x, c.filePositions[i].y, c.filePositions[i].z, c.colors[i],
                      uint16_t(c.intensity[i]), c.classification[i]});
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got.size(), 5000u);
  EXPECT_TRUE(got == want);
  EXPECT_GT(ix.tree.nodes.size(), 1u);

  // Rebuilt over an index: replaced; nothing else left beside it.
  ASSERT_EQ(runCommand("index t.las --out t.idx", work.string()).exitCode, 0);
  size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(work)) ++entries;
  EXPECT_EQ(entries, 2u);  // t.las, t.idx
}

// lookout's .f32 is the article's world (left-handed, y up): its index is right-handed, z up
// like every other, each point (x, y, z) stored as (x, z, y), so Potree shows it upright.
TEST(Index, AnF32IndexIsZUp) {
  const fs::path work = scratchFile("index_scratch", "f32");
  fs::remove_all(work);
  fs::create_directories(work);
  ASSERT_EQ(runCommand("gen-points --count 3000 --out t.f32", work.string()).exitCode, 0);
  const CommandResult r = runCommand("index t.f32 --out t.idx", work.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("axes    left-handed, y up (lookout's .f32), into the index's right-handed "
                       "z up: index x = x, index y = z, index z = y"),
            std::string::npos)
      << r.out;
  const json meta = json::parse(readText(work / "t.idx" / "metadata.json"));
  EXPECT_EQ(meta["lookout"]["axes"]["up"], "z");
  EXPECT_EQ(meta["lookout"]["axes"]["handedness"], "right");
  EXPECT_EQ(meta["lookout"]["axes"]["source"], "left-handed, y up (lookout's .f32)");
  index::PotreeIndex ix = index::openPotree((work / "t.idx").string());
  EXPECT_EQ(ix.tree.axes.up, 2);
  EXPECT_TRUE(ix.tree.axes.rightHanded);
  index::readAllPoints(ix);
  std::vector<std::array<double, 3>> got, want;
  for (const index::IndexPoint& p : ix.tree.points) {
    const glm::dvec3 v = index::decode(ix.tree.quantization, p);
    got.push_back({v.x, v.y, v.z});
  }
  // The .f32's floats read here as raw little-endian triples; each within half a step.
  const std::string raw = readText(work / "t.f32");
  ASSERT_EQ(raw.size(), 3000u * 12);
  for (size_t i = 0; i < 3000; ++i) {
    float f[3];
    std::memcpy(f, raw.data() + 12 * i, 12);
    want.push_back({f[0], f[2], f[1]});
  }
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  ASSERT_EQ(got.size(), want.size());
  const double half = ix.tree.quantization.scale.x / 2 * 1.000001;
  double worst = 0;
  for (size_t i = 0; i < got.size(); ++i)
    for (int a = 0; a < 3; ++a) worst = std::max(worst, std::fabs(got[i][a] - want[i][a]));
  EXPECT_LE(worst, half);
}

TEST(Index, CommandErrors) {
  const fs::path work = scratchFile("index_scratch", "errors");
  fs::remove_all(work);
  fs::create_directories(work / "notes");
  std::ofstream(work / "notes" / "a.txt") << "keep me\n";
  std::ofstream(work / "nan.xyz") << "1 2 3\nnan 0 0\n";
  std::ofstream(work / "empty.xyz") << "# nothing\n";
  std::ofstream(work / "bad.xyz") << "1 2 3\n4 five 6\n";
  const auto run = [&](const std::string& args) { return runCommand(args, work.string()); };
  CommandResult r = run("index nan.xyz --out n.idx");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "lookout: point 1 is not finite; an index holds only finite positions\n");
  r = run("index empty.xyz --out e.idx");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "lookout: the file has no points to index\n");
  r = run("index bad.xyz --out b.idx");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("bad.xyz:2:"), std::string::npos) << r.err;
  r = run("index nan.xyz --out notes");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err,
            "lookout: cannot write index 'notes': it is a directory that holds no index (no "
            "metadata.json); not replacing it\n");
  EXPECT_TRUE(fs::exists(work / "notes" / "a.txt"));
  EXPECT_EQ(run("index nan.xyz").exitCode, 64);
  EXPECT_EQ(run("index --out x.idx").exitCode, 64);
  // No failed build left an index or a temp directory.
  for (const auto& e : fs::directory_iterator(work))
    EXPECT_EQ(e.path().filename().string().find(".idx"), std::string::npos) << e.path();
}

// A file of more points than a chunk, by the command: the index is whole, the progress of every
// phase is on stderr (stdout stays the report), and no chunk file is left.
TEST(Index, CommandBuildsOutOfCoreWithProgress) {
  const fs::path work = scratchFile("index_scratch", "ooc");
  fs::remove_all(work);
  fs::create_directories(work);
  ASSERT_EQ(runCommand("gen-points --count 20000 --out t.f32", work.string()).exitCode, 0);
  const CommandResult r = runCommand(
      "index t.f32 --out t.idx --chunk-points 3000 --max-leaf-points 1000", work.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* phase : {"counting", "cells", "storing", "nodes"})
    EXPECT_NE(r.err.find(std::string("index   ") + phase), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("index   "), std::string::npos) << r.out;
  const ReadBack back = readBack(work / "t.idx");
  for (const std::string& p : back.problems) ADD_FAILURE() << p;
  EXPECT_EQ(back.points, 20000u);
  EXPECT_GT(back.nodes, 20u);
  size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::recursive_directory_iterator(work)) ++entries;
  EXPECT_EQ(entries, 5u);  // t.f32, t.idx and its three files
}

// A chunk file on a full disk: one line naming it.
TEST(Index, ChunkFileOnAFullDiskIsOneLine) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  std::vector<std::array<double, 8>> rows;
  const std::string text = cloudText(3000, rows);
  const fs::path chunks = scratchFile("index_scratch", "full.chunks");
  fs::remove_all(chunks);
  fs::create_directories(chunks);
  for (int c = 0; c < 64; ++c)
    fs::create_symlink("/dev/full", chunks / (std::to_string(c) + ".points"));
  index::BuildOptions options;
  options.maxChunkPoints = 500;
  options.scratchDir = chunks.string();
  try {
    index::buildOctree([&] { return textReader(text); }, options);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(".points': No space left on device"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(chunks));
}

// Starts `index t.f32 --out t.idx` in `work`, sends `signal` once its temp directory exists;
// returns the exit status (128 + the signal if killed) and the temp directory's path.
std::pair<int, fs::path> interruptedBuild(const fs::path& work, int signal) {
  const pid_t pid = spawnLookout({"index", "t.f32", "--out", "t.idx"}, work);
  const fs::path temp = work / ("t.idx.tmp." + std::to_string(pid));
  for (int i = 0; i < 5000 && !fs::exists(temp); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, signal);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return {WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status), temp};
}

TEST(Index, AStoppedOrKilledBuildLeavesNoIndex) {
  const fs::path work = scratchFile("index_scratch", "killed");
  fs::remove_all(work);
  fs::create_directories(work);
  ASSERT_EQ(runCommand("gen-points --count 300000 --out t.f32", work.string()).exitCode, 0);
  // SIGINT: the build stops at its next check and removes its temp directory.
  auto [code, temp] = interruptedBuild(work, SIGINT);
  EXPECT_EQ(code, 130);
  EXPECT_FALSE(fs::exists(work / "t.idx"));
  EXPECT_FALSE(fs::exists(temp));
  // SIGKILL: the temp directory stays, never the final name; the next build removes it.
  std::tie(code, temp) = interruptedBuild(work, SIGKILL);
  EXPECT_EQ(code, 128 + SIGKILL);
  EXPECT_FALSE(fs::exists(work / "t.idx"));
  EXPECT_TRUE(fs::exists(temp));
  ASSERT_EQ(runCommand("index t.f32 --out t.idx", work.string()).exitCode, 0);
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_TRUE(fs::exists(work / "t.idx" / "metadata.json"));
}

TEST(Index, FullDiskIsOneLine) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  // octree.bin a link to /dev/full: the writer's error names the file and the reason.
  const fs::path dir = scratchFile("index_scratch", "full.idx");
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_symlink("/dev/full", dir / "octree.bin");
  index::Octree t;
  t.points.resize(100000);
  index::OctreeNode n;
  n.count = t.points.size();
  t.nodes.push_back(n);
  try {
    index::writePotree(t, dir.string());
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("octree.bin': No space left on device"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace lookout::test
