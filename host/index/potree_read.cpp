#include "index/potree_read.h"

#include <brotli/decode.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lookout::index {

namespace {

using nlohmann::json;

struct Failure {
  const std::string& dir;
  const char* file;
  [[noreturn]] void operator()(const std::string& reason) const {
    throw std::runtime_error("index '" + dir + "': " + file + ": " + reason);
  }
};

std::string readWhole(const std::string& path, const Failure& fail) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot open it");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) fail("cannot read it");
  return s.str();
}

const json& member(const json& j, const char* key, const Failure& fail) {
  if (!j.is_object() || !j.contains(key)) fail(std::string("no \"") + key + "\"");
  return j.at(key);
}

double number(const json& j, const char* key, const Failure& fail) {
  const json& v = member(j, key, fail);
  if (!v.is_number()) fail(std::string("\"") + key + "\" is not a number");
  return v.get<double>();
}

glm::dvec3 vec3(const json& j, const char* key, const Failure& fail) {
  const json& v = member(j, key, fail);
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    fail(std::string("\"") + key + "\" is not three numbers");
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

void readAxes(const json& j, scene::FileAxes& axes) {
  // lookout's own key; PotreeConverter's indexes are LAS-sourced: right-handed, z up.
  axes = scene::FileAxes{2, 1, true, "Potree index"};
  if (!j.contains("lookout") || !j["lookout"].contains("axes")) return;
  const json& a = j["lookout"]["axes"];
  try {
    if (a.contains("up")) scene::parseUp(a["up"].get<std::string>(), axes);
    if (a.contains("handedness")) scene::parseHandedness(a["handedness"].get<std::string>(), axes);
    axes.source = "stated in the index";
  } catch (const std::exception&) {
    axes = scene::FileAxes{2, 1, true, "Potree index"};
  }
}

void readMetadata(PotreeIndex& ix, const json& j, const Failure& fail) {
  Octree& t = ix.tree;
  const json& version = member(j, "version", fail);
  if (!version.is_string() || version.get<std::string>() != "2.0")
    fail("version " + version.dump() + " is not 2.0");
  const json& encoding = member(j, "encoding", fail);
  if (!encoding.is_string()) fail("\"encoding\" is not a string");
  ix.encoding = encoding.get<std::string>();
  if (ix.encoding != "DEFAULT" && ix.encoding != "BROTLI")
    fail("encoding \"" + ix.encoding + "\" is neither DEFAULT nor BROTLI");
  const double points = number(j, "points", fail);
  if (!(points >= 0 && points < 1e15)) fail("\"points\" is out of range");
  t.totalPoints = uint64_t(points);
  t.quantization.scale = vec3(j, "scale", fail);
  t.quantization.offset = vec3(j, "offset", fail);
  if (!glm::all(glm::greaterThan(t.quantization.scale, glm::dvec3(0.0))))
    fail("\"scale\" is not positive");
  t.spacing = number(j, "spacing", fail);
  const json& box = member(j, "boundingBox", fail);
  t.cube = Box{vec3(box, "min", fail), vec3(box, "max", fail)};
  if (!glm::all(glm::lessThan(t.cube.min, t.cube.max))) fail("\"boundingBox\" is empty");
  if (j.contains("name") && j["name"].is_string()) t.name = j["name"].get<std::string>();
  const json& attributes = member(j, "attributes", fail);
  if (!attributes.is_array()) fail("\"attributes\" is not an array");
  bool position = false;
  for (const json& a : attributes) {
    AttributeLayout l;
    const json& name = member(a, "name", fail);
    if (!name.is_string()) fail("an attribute's \"name\" is not a string");
    l.name = name.get<std::string>();
    const double size = number(a, "size", fail);
    if (!(size >= 0 && size <= 1024)) fail("attribute \"" + l.name + "\" has size out of range");
    l.size = uint32_t(size);
    l.type = a.contains("type") && a["type"].is_string() ? a["type"].get<std::string>() : "";
    l.offset = ix.pointBytes;
    ix.pointBytes += l.size;
    const auto need = [&](const char* type, uint32_t bytes) {
      if (l.type != type || l.size != bytes)
        fail("attribute \"" + l.name + "\" is " + l.type + " of " + std::to_string(l.size) +
             " bytes, not " + type + " of " + std::to_string(bytes));
    };
    if (l.name == "position") {
      need("int32", 12);
      if (l.offset != 0) fail("attribute \"position\" is not the first");
      position = true;
      t.tight = Box{vec3(a, "min", fail), vec3(a, "max", fail)};
    } else if (l.name == "rgb") {
      need("uint16", 6);
      t.hasColors = true;
      // PotreeConverter keeps a LAS's 16-bit colours; some writers store 8-bit values in them.
      if (a.contains("max") && a["max"].is_array()) {
        l.eightBit = true;
        for (const json& m : a["max"]) l.eightBit = l.eightBit && m.is_number() && m <= 255;
      }
    } else if (l.name == "intensity") {
      need("uint16", 2);
      t.hasIntensity = true;
    } else if (l.name == "classification") {
      need("uint8", 1);
      t.hasClassification = true;
    }
    ix.attributes.push_back(l);
  }
  if (!position) fail("no \"position\" attribute");
  member(member(j, "hierarchy", fail), "firstChunkSize", fail);
  readAxes(j, t.axes);
  t.quantization.source = "the index's";
}

// Parses the hierarchy chunk at [offset, offset + size) whose first record is node `first`.
void parseChunk(Octree& t, const std::string& bytes, uint64_t offset, uint64_t size, size_t first,
                const Failure& fail, int depth) {
  if (depth > 64) fail("proxies nested more than 64 deep");
  if (size % kHierarchyRecordBytes != 0 || size == 0)
    fail("a chunk of " + std::to_string(size) + " bytes is not a whole number of 22-byte records");
  if (offset > bytes.size() || size > bytes.size() - offset)
    fail("a chunk at byte " + std::to_string(offset) + " of " + std::to_string(size) +
         " bytes passes the end (" + std::to_string(bytes.size()) + " bytes)");
  const uint64_t records = size / kHierarchyRecordBytes;
  std::vector<size_t> nodes{first};
  struct Proxy {
    size_t node;
    uint64_t offset, size;
  };
  std::vector<Proxy> proxies;
  for (uint64_t i = 0; i < records; ++i) {
    if (i >= nodes.size())
      fail("record " + std::to_string(i) + " of the chunk at byte " + std::to_string(offset) +
           " belongs to no node (the child masks name fewer)");
    const HierarchyRecord r = decodeRecord(
        reinterpret_cast<const unsigned char*>(bytes.data() + offset + i * kHierarchyRecordBytes));
    const size_t n = nodes[i];
    if (uint8_t(r.type) > 2)
      fail("node " + t.nodes[n].name + " has type " + std::to_string(int(r.type)));
    if (r.type == NodeType::Proxy) {
      proxies.push_back({n, r.byteOffset, r.byteSize});
      continue;  // its record and children are in the chunk it names
    }
    OctreeNode& node = t.nodes[n];
    node.type = r.type;
    node.childMask = r.childMask;
    node.count = r.numPoints;
    node.byteOffset = r.byteOffset;
    node.byteSize = r.byteSize;
    for (int c = 0; c < 8; ++c) {
      if (!(r.childMask >> c & 1)) continue;
      if (t.nodes[n].level >= 40) fail("node " + t.nodes[n].name + " is more than 40 levels deep");
      OctreeNode child;
      child.name = t.nodes[n].name + char('0' + c);
      child.level = t.nodes[n].level + 1;
      child.box = childBox(t.nodes[n].box, c);
      t.depth = std::max(t.depth, child.level);
      t.nodes.push_back(child);
      nodes.push_back(t.nodes.size() - 1);
    }
  }
  if (nodes.size() != records)
    fail("the chunk at byte " + std::to_string(offset) + " holds " + std::to_string(records) +
         " records but its child masks name " + std::to_string(nodes.size()) + " nodes");
  for (const Proxy& p : proxies) parseChunk(t, bytes, p.offset, p.size, p.node, fail, depth + 1);
}

uint16_t get16(const unsigned char* p) {
  return uint16_t(p[0] | p[1] << 8);
}

int32_t get32(const unsigned char* p) {
  return int32_t(uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 |
                 uint32_t(p[3]) << 24);
}

}  // namespace

PotreeIndex openPotree(const std::string& dir) {
  PotreeIndex ix;
  ix.dir = dir;
  const Failure metaFail{dir, kMetadataFile};
  json j;
  try {
    j = json::parse(readWhole(dir + "/" + kMetadataFile, metaFail));
  } catch (const json::parse_error& e) {
    metaFail(std::string("not JSON: ") + e.what());
  }
  readMetadata(ix, j, metaFail);
  const Failure hierFail{dir, kHierarchyFile};
  const std::string bytes = readWhole(dir + "/" + kHierarchyFile, hierFail);
  const double firstChunk = number(j["hierarchy"], "firstChunkSize", metaFail);
  if (!(firstChunk >= 0 && firstChunk <= double(bytes.size())))
    hierFail("firstChunkSize " + j["hierarchy"]["firstChunkSize"].dump() +
             " is more than the file's " + std::to_string(bytes.size()) + " bytes");
  OctreeNode root;
  root.name = "r";
  root.box = ix.tree.cube;
  ix.tree.nodes.push_back(root);
  parseChunk(ix.tree, bytes, 0, uint64_t(firstChunk), 0, hierFail, 0);
  sortBreadthFirst(ix.tree.nodes);  // the proxies' chunks were appended after their parents'
  // Byte ranges against octree.bin's size, before any point is read.
  const Failure octFail{dir, kOctreeFile};
  std::error_code ec;
  const uint64_t octreeBytes = std::filesystem::file_size(dir + "/" + kOctreeFile, ec);
  if (ec) octFail("cannot open it: " + ec.message());
  uint64_t total = 0;
  for (const OctreeNode& n : ix.tree.nodes) {
    if (n.byteOffset > octreeBytes || n.byteSize > octreeBytes - n.byteOffset)
      octFail("node " + n.name + "'s bytes " + std::to_string(n.byteOffset) + "+" +
              std::to_string(n.byteSize) + " pass the end (" + std::to_string(octreeBytes) +
              " bytes)");
    if (ix.encoding == "DEFAULT" && n.byteSize != n.count * ix.pointBytes)
      octFail("node " + n.name + " has " + std::to_string(n.byteSize) + " bytes for " +
              std::to_string(n.count) + " points of " + std::to_string(ix.pointBytes) + " bytes");
    total += n.count;
  }
  if (total != ix.tree.totalPoints)
    hierFail("the nodes hold " + std::to_string(total) + " points, metadata.json says " +
             std::to_string(ix.tree.totalPoints));
  return ix;
}

namespace {

void decodeAttribute(const AttributeLayout& a, const unsigned char* v, IndexPoint& p) {
  if (a.name == "position") {
    p.x = get32(v);
    p.y = get32(v + 4);
    p.z = get32(v + 8);
  } else if (a.name == "rgb") {
    uint32_t c = 0xff000000u;
    for (int ch = 0; ch < 3; ++ch) {
      const uint16_t s = get16(v + 2 * ch);
      c |= uint32_t(a.eightBit ? s & 0xff : s >> 8) << (8 * ch);
    }
    p.color = c;
  } else if (a.name == "intensity") {
    p.intensity = get16(v);
  } else if (a.name == "classification") {
    p.classification = *v;
  }
}

// Every third bit of `code` from bit `first` on: one coordinate of a Morton code.
uint32_t everyThirdBit(uint64_t code, int first) {
  uint32_t v = 0;
  for (int k = 0; 3 * k + first < 64; ++k) v |= uint32_t(code >> (3 * k + first) & 1) << k;
  return v;
}

uint64_t get64(const unsigned char* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= uint64_t(p[i]) << (8 * i);
  return v;
}

// A BROTLI node once decompressed (PotreeConverter's compress(), Potree's DecoderWorker_brotli):
// the attributes one after another in metadata order, each for every point; the points in
// Morton order. Position: 16 bytes a point, a u64 Morton code of the coordinates' upper 16 bits
// then one of their lower 16 bits (x in bit 0, y in bit 1, z in bit 2, then every third bit on).
// rgb: 8 bytes, a u64 Morton code of the three 16-bit values. Any other: its size, as DEFAULT's.
uint32_t brotliBytes(const AttributeLayout& a) {
  return a.name == "position" ? 16 : a.name == "rgb" ? 8 : a.size;
}

std::vector<IndexPoint> decodeBrotliNode(const PotreeIndex& ix, const OctreeNode& n,
                                         const std::vector<unsigned char>& packed,
                                         const Failure& fail) {
  uint64_t perPoint = 0;
  for (const AttributeLayout& a : ix.attributes) perPoint += brotliBytes(a);
  std::vector<IndexPoint> points(n.count);
  if (n.count == 0) return points;
  // One byte more than expected: a node that decodes to more is an error, not a truncation.
  std::vector<unsigned char> bytes(n.count * perPoint + 1);
  size_t size = bytes.size();
  if (BrotliDecoderDecompress(packed.size(), packed.data(), &size, bytes.data()) !=
          BROTLI_DECODER_RESULT_SUCCESS ||
      size != n.count * perPoint)
    fail("node " + n.name + "'s " + std::to_string(packed.size()) +
         " BROTLI bytes do not decode to " + std::to_string(n.count) + " points of " +
         std::to_string(perPoint) + " bytes");
  for (IndexPoint& p : points) p.color = 0xffffffffu;
  const unsigned char* at = bytes.data();
  for (const AttributeLayout& a : ix.attributes) {
    for (uint64_t i = 0; i < n.count; ++i, at += brotliBytes(a)) {
      IndexPoint& p = points[i];
      if (a.name == "position") {
        const uint64_t upper = get64(at), lower = get64(at + 8);
        p.x = int32_t(everyThirdBit(lower, 0) | everyThirdBit(upper, 0) << 16);
        p.y = int32_t(everyThirdBit(lower, 1) | everyThirdBit(upper, 1) << 16);
        p.z = int32_t(everyThirdBit(lower, 2) | everyThirdBit(upper, 2) << 16);
      } else if (a.name == "rgb") {
        const uint64_t code = get64(at);
        uint32_t c = 0xff000000u;
        for (int ch = 0; ch < 3; ++ch) {
          const uint32_t s = everyThirdBit(code, ch) & 0xffff;
          c |= (a.eightBit ? s & 0xff : s >> 8) << (8 * ch);
        }
        p.color = c;
      } else {
        decodeAttribute(a, at, p);
      }
    }
  }
  return points;
}

}  // namespace

std::vector<IndexPoint> readNodePoints(const PotreeIndex& ix, size_t node) {
  const OctreeNode& n = ix.tree.nodes.at(node);
  const Failure fail{ix.dir, kOctreeFile};
  std::vector<unsigned char> bytes(n.byteSize);
  std::FILE* f = std::fopen((ix.dir + "/" + kOctreeFile).c_str(), "rb");
  if (!f) fail("cannot open it");
  const bool ok = std::fseek(f, long(n.byteOffset), SEEK_SET) == 0 &&
                  std::fread(bytes.data(), 1, bytes.size(), f) == bytes.size();
  std::fclose(f);
  if (!ok) fail("cannot read node " + n.name + "'s bytes");
  if (ix.encoding == "BROTLI") return decodeBrotliNode(ix, n, bytes, fail);
  std::vector<IndexPoint> points(n.count);
  for (uint64_t i = 0; i < n.count; ++i) {
    const unsigned char* r = bytes.data() + i * ix.pointBytes;
    IndexPoint& p = points[i];
    p.color = 0xffffffffu;
    for (const AttributeLayout& a : ix.attributes) decodeAttribute(a, r + a.offset, p);
  }
  return points;
}

void readAllPoints(PotreeIndex& ix) {
  Octree& t = ix.tree;
  t.points.clear();
  for (size_t i = 0; i < t.nodes.size(); ++i) {
    std::vector<IndexPoint> p = readNodePoints(ix, i);
    t.nodes[i].first = t.points.size();
    t.points.insert(t.points.end(), p.begin(), p.end());
  }
}

}  // namespace lookout::index
