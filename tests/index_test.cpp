// lookout index (index/): an index written by lookout read back by an independent reader written
// here from Potree 2.0's layout (OctreeLoader.js's hierarchy records, the DEFAULT encoding); a
// tiny index written byte by byte read by lookout's reader; the errors.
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

// The test's reader: the whole hierarchy breadth first from the first chunk (lookout writes no
// proxies), each node's box halved from its parent's as Potree's loader does, each node's points
// decoded by the metadata's attribute list.
struct ReadBack {
  json meta;
  size_t nodes = 0, leaves = 0;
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
  std::vector<Pending> queue;
  Pending root;
  for (int a = 0; a < 3; ++a) {
    root.min[a] = m["boundingBox"]["min"][a];
    root.max[a] = m["boundingBox"]["max"][a];
  }
  root.level = 0;
  queue.push_back(root);
  const size_t records = h.size() / 22;
  EXPECT_EQ(h.size() % 22, 0u);
  EXPECT_EQ(m["hierarchy"]["firstChunkSize"].get<size_t>(), h.size());
  uint64_t nextByte = 0;
  for (size_t i = 0; i < records; ++i) {
    if (i >= queue.size()) {
      r.problems.push_back("record " + std::to_string(i) + " has no node");
      break;
    }
    const Pending n = queue[i];
    const int type = uint8_t(h[22 * i]);
    const int mask = uint8_t(h[22 * i + 1]);
    const uint64_t count = le(h, 22 * i + 2, 4), at = le(h, 22 * i + 6, 8),
                   size = le(h, 22 * i + 14, 8);
    ++r.nodes;
    if (type == 1) ++r.leaves;
    if ((type == 1) != (mask == 0))
      r.problems.push_back("type/mask mismatch at " + std::to_string(i));
    if (size != count * bytesPerPoint) r.problems.push_back("size at " + std::to_string(i));
    if (at != nextByte) r.problems.push_back("not packed at " + std::to_string(i));
    nextByte = at + size;
    if (at + size > o.size()) {
      r.problems.push_back("past the end at " + std::to_string(i));
      break;
    }
    r.points += count;
    for (uint64_t k = 0; k < count; ++k) {
      size_t p = at + k * bytesPerPoint;
      Decoded d{};
      int32_t q[3];
      int intensity = -1, cls = -1, rgb[3] = {-1, -1, -1};
      for (const json& a : m["attributes"]) {
        const std::string name = a["name"];
        if (name == "position")
          for (int c = 0; c < 3; ++c) q[c] = int32_t(uint32_t(le(o, p + 4 * c, 4)));
        else if (name == "intensity")
          intensity = int(le(o, p, 2));
        else if (name == "classification")
          cls = int(le(o, p, 1));
        else if (name == "rgb")
          for (int c = 0; c < 3; ++c) rgb[c] = int(le(o, p + 2 * c, 2)) >> 8;
        p += a["size"].get<size_t>();
      }
      for (int c = 0; c < 3; ++c) {
        const double v = q[c] * scale[c] + offset[c];
        if (!(v >= n.min[c] && v <= n.max[c]))
          r.problems.push_back("a point outside node " + std::to_string(i) + "'s box");
      }
      d = Decoded{q[0], q[1], q[2], intensity, cls, rgb[0], rgb[1], rgb[2]};
      r.decoded.push_back(d);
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
  if (queue.size() != records) r.problems.push_back("masks name " + std::to_string(queue.size()));
  if (nextByte != o.size()) r.problems.push_back("octree.bin has bytes no node names");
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

TEST(Index, WrittenIndexReadBackByAnIndependentReader) {
  std::vector<std::array<double, 8>> rows;
  const std::string text = cloudText(6000, rows);
  const fs::path dir = scratchFile("index_scratch", "cloud.idx");
  fs::remove_all(dir);
  fs::create_directories(dir);
  index::BuildOptions options;
  options.maxLeafPoints = 300;
  options.chunkPoints = 1000;
  index::Octree t = index::buildOctree(
      [&] {
        return scene::PointReader::fromMemory(std::as_bytes(std::span(text.data(), text.size())),
                                              "cloud.txt", scene::PointFileFormat::Text);
      },
      options);
  t.axes = scene::FileAxes{2, 1, true, "text"};
  index::assignByteRanges(t);
  index::writePotree(t, dir.string());

  const ReadBack r = readBack(dir);
  for (const std::string& p : r.problems) ADD_FAILURE() << p;
  EXPECT_EQ(r.points, 6000u);
  EXPECT_EQ(r.meta["points"], 6000);
  EXPECT_EQ(r.meta["version"], "2.0");
  EXPECT_EQ(r.meta["encoding"], "DEFAULT");
  EXPECT_EQ(r.nodes, t.nodes.size());
  EXPECT_GT(r.nodes, 9u);  // more than a root and its children
  EXPECT_GE(t.depth, 3);
  EXPECT_EQ(r.meta["hierarchy"]["depth"], t.depth);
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
  // The axes recorded: text is right-handed, z up.
  EXPECT_EQ(r.meta["lookout"]["axes"]["up"], "z");
}

TEST(Index, InnerNodesHoldOnePointPerGridCell) {
  std::vector<std::array<double, 8>> rows;
  const std::string text = cloudText(4000, rows);
  index::BuildOptions options;
  options.maxLeafPoints = 200;
  index::Octree t = index::buildOctree(
      [&] {
        return scene::PointReader::fromMemory(std::as_bytes(std::span(text.data(), text.size())),
                                              "c.txt", scene::PointFileFormat::Text);
      },
      options);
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
  writeBytes(dir / "octree.bin", truncateOctree ? octree.first(octree.size() - 1) : octree.span());
  writeBytes(dir / "hierarchy.bin", h.span());
  std::ofstream(dir / "metadata.json") << R"({
  "version": "2.0", "name": "tiny", "description": "", "points": 4, "projection": "",
  "hierarchy": {"firstChunkSize": 66, "stepSize": 4, "depth": 1},
  "offset": [1000, 2000, 3000], "scale": [0.01, 0.01, 0.01], "spacing": 0.078125,
  "boundingBox": {"min": [1000, 2000, 3000], "max": [1010, 2010, 3010]},
  "encoding": "DEFAULT",
  "attributes": [
    {"name": "position", "description": "", "size": 12, "numElements": 3, "elementSize": 4,
     "type": "int32", "min": [1001, 2001, 3003], "max": [1009.5, 2005, 3009.5]},
    {"name": "gps-time", "description": "", "size": 8, "numElements": 1, "elementSize": 8,
     "type": "double", "min": [0], "max": [2000]},
    {"name": "rgb", "description": "", "size": 6, "numElements": 3, "elementSize": 2,
     "type": "uint16", "min": [0, 0, 0], "max": [65535, 65535, 65535]}
  ]
})";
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
  EXPECT_NE(editMeta("\"DEFAULT\"", "\"BROTLI\"").find("BROTLI is not read yet"),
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
