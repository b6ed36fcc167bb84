#include "index/potree_write.h"

#include "io/json_out.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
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

io::Json metadata(const Octree& t) {
  uint32_t iMin = 65535, iMax = 0, cMin = 255, cMax = 0;
  glm::uvec3 rgbMin(65535), rgbMax(0);
  for (const IndexPoint& p : t.points) {
    iMin = std::min<uint32_t>(iMin, p.intensity);
    iMax = std::max<uint32_t>(iMax, p.intensity);
    cMin = std::min<uint32_t>(cMin, p.classification);
    cMax = std::max<uint32_t>(cMax, p.classification);
    for (int ch = 0; ch < 3; ++ch) {
      const uint32_t v = (p.color >> (8 * ch) & 0xff) * 257;
      rgbMin[ch] = std::min(rgbMin[ch], v);
      rgbMax[ch] = std::max(rgbMax[ch], v);
    }
  }
  io::Json attributes = io::Json::array();
  attributes.push_back(attribute("position", 3, 4, "int32", vec(t.tight.min), vec(t.tight.max)));
  if (t.hasIntensity) attributes.push_back(attribute("intensity", 1, 2, "uint16", {iMin}, {iMax}));
  if (t.hasClassification)
    attributes.push_back(attribute("classification", 1, 1, "uint8", {cMin}, {cMax}));
  if (t.hasColors)
    attributes.push_back(attribute("rgb", 3, 2, "uint16", {rgbMin.x, rgbMin.y, rgbMin.z},
                                   {rgbMax.x, rgbMax.y, rgbMax.z}));
  const scene::FileAxes& a = t.axes;
  io::Json j;
  j["version"] = "2.0";
  j["name"] = t.name;
  j["description"] = "";
  j["points"] = t.totalPoints;
  j["projection"] = "";
  j["hierarchy"] = {{"firstChunkSize", t.nodes.size() * kHierarchyRecordBytes},
                    {"stepSize", t.depth + 1},
                    {"depth", t.depth}};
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
        {"source", a.source}}},
      {"quantization", {{"exact", t.quantization.exact}, {"source", t.quantization.source}}}};
  return j;
}

}  // namespace

void assignByteRanges(Octree& t) {
  const uint64_t bytes = bytesPerPoint(t);
  uint64_t at = 0;
  for (OctreeNode& n : t.nodes) {
    n.byteOffset = at;
    n.byteSize = n.count * bytes;
    at += n.byteSize;
  }
}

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

void writePotree(const Octree& t, const std::string& dir) {
  const size_t bytes = bytesPerPoint(t);
  {
    Output octree(dir + "/" + kOctreeFile);
    std::vector<unsigned char> buffer;
    for (const OctreeNode& n : t.nodes) {
      buffer.resize(size_t(n.count) * bytes);
      for (uint64_t i = 0; i < n.count; ++i)
        encodePoint(t, t.points[n.first + i], buffer.data() + i * bytes);
      octree.write(buffer.data(), buffer.size());
    }
    octree.close();
  }
  {
    Output hierarchy(dir + "/" + kHierarchyFile);
    std::vector<unsigned char> records(t.nodes.size() * kHierarchyRecordBytes);
    for (size_t i = 0; i < t.nodes.size(); ++i) {
      const OctreeNode& n = t.nodes[i];
      if (n.count >
          UINT32_MAX)  // a record counts in u32: only a pile of identical points gets here
        throw std::runtime_error("node " + n.name + " holds " + std::to_string(n.count) +
                                 " points, more than a Potree node can (4294967295)");
      encodeRecord({n.type, n.childMask, uint32_t(n.count), n.byteOffset, n.byteSize},
                   records.data() + i * kHierarchyRecordBytes);
    }
    hierarchy.write(records.data(), records.size());
    hierarchy.close();
  }
  Output meta(dir + "/" + kMetadataFile);
  const std::string text =
      io::jsonText(metadata(t), io::JsonLayout::Pretty, io::JsonDigits::Shortest) + "\n";
  meta.write(text.data(), text.size());
  meta.close();
}

}  // namespace lookout::index
