#include "index/potree_write.h"

#include "index/index_axes.h"
#include "io/json_out.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <deque>
#include <memory>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace lookout::index {

namespace {

struct CloseFile {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

class Output {
 public:
  explicit Output(std::string path) : path_(std::move(path)), f_(std::fopen(path_.c_str(), "wb")) {
    if (!f_) fail();
  }
  void write(const void* data, size_t n) {
    if (n && std::fwrite(data, 1, n, f_.get()) != n) fail();
  }
  void close() {
    std::FILE* f = f_.release();
    if (std::fflush(f) != 0 || std::ferror(f)) {
      const int e = errno;
      std::fclose(f);
      errno = e;
      fail();
    }
    if (std::fclose(f) != 0) fail();
  }

 private:
  [[noreturn]] void fail() const {
    throw std::runtime_error("cannot write '" + path_ + "': " + std::strerror(errno));
  }
  std::string path_;
  std::unique_ptr<std::FILE, CloseFile> f_;
};

void put16(unsigned char* out, uint16_t v) {
  out[0] = uint8_t(v);
  out[1] = uint8_t(v >> 8);
}

void put32(unsigned char* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out[i] = uint8_t(v >> (8 * i));
}

io::Json vec(const glm::dvec3& v) {
  return io::Json::array({v.x, v.y, v.z});
}

io::Json attribute(const char* name, uint32_t elements, uint32_t elementSize, const char* type,
                   io::Json min, io::Json max) {
  return io::Json{{"name", name},
                  {"description", ""},
                  {"size", elements * elementSize},
                  {"numElements", elements},
                  {"elementSize", elementSize},
                  {"type", type},
                  {"min", std::move(min)},
                  {"max", std::move(max)}};
}

io::Json metadata(const Octree& t, const HierarchyLayout& h) {
  const AttributeRanges& r = t.ranges;
  io::Json attributes = io::Json::array();
  attributes.push_back(attribute("position", 3, 4, "int32", vec(t.tight.min), vec(t.tight.max)));
  if (t.hasIntensity)
    attributes.push_back(
        attribute("intensity", 1, 2, "uint16", {r.intensityMin}, {r.intensityMax}));
  if (t.hasClassification)
    attributes.push_back(attribute("classification", 1, 1, "uint8", {r.classMin}, {r.classMax}));
  if (t.hasColors) {
    const glm::uvec3 lo = r.rgbMin * 257u, hi = r.rgbMax * 257u;  // 8-bit to 16-bit
    attributes.push_back(attribute("rgb", 3, 2, "uint16", {lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z}));
  }
  const scene::FileAxes& a = t.axes;
  const scene::FileAxes& src = t.sourceAxes;
  io::Json j;
  j["version"] = "2.0";
  j["name"] = t.name;
  j["description"] = "";
  j["points"] = t.totalPoints;
  j["projection"] = "";
  j["hierarchy"] = {
      {"firstChunkSize", h.firstChunkBytes}, {"stepSize", h.stepSize}, {"depth", t.depth}};
  j["offset"] = vec(t.quantization.offset);
  j["scale"] = vec(t.quantization.scale);
  j["spacing"] = t.spacing;
  j["boundingBox"] = {{"min", vec(t.cube.min)}, {"max", vec(t.cube.max)}};
  j["encoding"] = "DEFAULT";
  j["attributes"] = attributes;
  j["lookout"] = {
      {"axes",
       {{"up", std::string(a.upSign < 0 ? "-" : "") + char('x' + a.up)},
        {"handedness", a.rightHanded ? "right" : "left"},
        {"source", scene::describe(src)},
        {"fromSource", describe(axisMap(src))}}},
      {"quantization", {{"exact", t.quantization.exact}, {"source", t.quantization.source}}}};
  return j;
}

}  // namespace

void encodePoint(const Octree& t, const IndexPoint& p, unsigned char* out) {
  put32(out, uint32_t(p.x));
  put32(out + 4, uint32_t(p.y));
  put32(out + 8, uint32_t(p.z));
  out += 12;
  if (t.hasIntensity) {
    put16(out, p.intensity);
    out += 2;
  }
  if (t.hasClassification) *out++ = p.classification;
  if (t.hasColors)
    for (int ch = 0; ch < 3; ++ch, out += 2)
      put16(out, uint16_t((p.color >> (8 * ch) & 0xff) * 257));
}

struct NodeWriter::File : Output {
  using Output::Output;
};

NodeWriter::NodeWriter(const std::string& dir)
    : file_(std::make_unique<File>(dir + "/" + kOctreeFile)) {}

NodeWriter::~NodeWriter() = default;

void NodeWriter::write(const Octree& t, OctreeNode& node, std::span<const IndexPoint> points) {
  const size_t bytes = bytesPerPoint(t);
  buffer_.resize(points.size() * bytes);
  for (size_t i = 0; i < points.size(); ++i) encodePoint(t, points[i], buffer_.data() + i * bytes);
  file_->write(buffer_.data(), buffer_.size());
  node.byteOffset = at_;
  node.byteSize = buffer_.size();
  at_ += buffer_.size();
}

void NodeWriter::close() {
  file_->close();
}

HierarchyLayout writeHierarchy(const Octree& t, const std::string& dir, int stepSize) {
  if (stepSize < 1)
    throw std::invalid_argument("index: a hierarchy step of " + std::to_string(stepSize) +
                                " levels");
  const std::vector<HierarchyChunk> chunks = hierarchyChunks(t, stepSize);
  std::vector<uint64_t> chunkAt(chunks.size());
  std::vector<size_t> chunkOfRoot(t.nodes.size(), SIZE_MAX);
  uint64_t at = 0;
  for (size_t c = 0; c < chunks.size(); ++c) {
    chunkAt[c] = at;
    chunkOfRoot[chunks[c].nodes[0]] = c;
    at += chunks[c].nodes.size() * kHierarchyRecordBytes;
  }
  Output hierarchy(dir + "/" + kHierarchyFile);
  std::vector<unsigned char> records;
  for (const HierarchyChunk& chunk : chunks) {
    records.assign(chunk.nodes.size() * kHierarchyRecordBytes, 0);
    for (size_t i = 0; i < chunk.nodes.size(); ++i) {
      const OctreeNode& n = t.nodes[chunk.nodes[i]];
      if (n.count > UINT32_MAX)  // a record counts in u32: only a pile of equal points gets here
        throw std::runtime_error("node " + n.name + " holds " + std::to_string(n.count) +
                                 " points, more than a Potree node can (4294967295)");
      HierarchyRecord r{n.type, n.childMask, uint32_t(n.count), n.byteOffset, n.byteSize};
      if (i > 0 && chunkOfRoot[chunk.nodes[i]] != SIZE_MAX) {
        // A proxy: its chunk's place in hierarchy.bin, where the node's own record comes first.
        const size_t c = chunkOfRoot[chunk.nodes[i]];
        r.type = NodeType::Proxy;
        r.byteOffset = chunkAt[c];
        r.byteSize = chunks[c].nodes.size() * kHierarchyRecordBytes;
      }
      encodeRecord(r, records.data() + i * kHierarchyRecordBytes);
    }
    hierarchy.write(records.data(), records.size());
  }
  hierarchy.close();
  return {chunks[0].nodes.size() * kHierarchyRecordBytes, stepSize};
}

std::vector<HierarchyChunk> hierarchyChunks(const Octree& t, int stepSize) {
  std::unordered_map<std::string, size_t> byName;
  for (size_t i = 0; i < t.nodes.size(); ++i) byName.emplace(t.nodes[i].name, i);
  std::vector<HierarchyChunk> chunks;
  std::deque<size_t> roots{0};
  while (!roots.empty()) {
    HierarchyChunk chunk;
    const size_t root = roots.front();
    roots.pop_front();
    std::deque<size_t> queue{root};
    while (!queue.empty()) {
      const size_t i = queue.front();
      queue.pop_front();
      chunk.nodes.push_back(i);
      const OctreeNode& n = t.nodes[i];
      if (n.level == t.nodes[root].level + stepSize && n.childMask) {
        roots.push_back(i);  // a proxy here, the root of a chunk of its own
        continue;
      }
      for (int c = 0; c < 8; ++c) {
        if (!(n.childMask >> c & 1)) continue;
        const auto child = byName.find(n.name + char('0' + c));
        if (child == byName.end())
          throw std::logic_error("index: node " + n.name + "'s child " + std::to_string(c) +
                                 " is missing");
        queue.push_back(child->second);
      }
    }
    chunks.push_back(std::move(chunk));
  }
  return chunks;
}

void writeMetadata(const Octree& t, const std::string& dir, const HierarchyLayout& h) {
  Output meta(dir + "/" + kMetadataFile);
  const std::string text =
      io::jsonText(metadata(t, h), io::JsonLayout::Pretty, io::JsonDigits::Shortest) + "\n";
  meta.write(text.data(), text.size());
  meta.close();
}

void writePotree(Octree& t, const std::string& dir, int stepSize) {
  NodeWriter nodes(dir);
  for (OctreeNode& n : t.nodes)
    nodes.write(t, n, std::span<const IndexPoint>(t.points.data() + n.first, n.count));
  nodes.close();
  writeMetadata(t, dir, writeHierarchy(t, dir, stepSize));
}

}  // namespace lookout::index
