#include "app/render/frame_outputs.h"

#include "app/cli/usage_error.h"
#include "image/depth_image.h"
#include "io/png_gray16.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace lookout::app {

void addFrameOutputOptions(CLI::App& cmd, FrameOutputArgs& a) {
  cmd.add_option("--depth-out", a.depthOut,
                 "Also write a 16-bit greyscale PNG of every pixel's distance along Out (view z, "
                 "meshes included): 0 where nothing was drawn, else v in 1..65535 with z = near + "
                 "(v - 1) * (far - near) / 65534, near and far the frame's nearest and farthest "
                 "drawn pixel, printed and kept in the PNG's tEXt chunks depth_near and depth_far "
                 "(with --path: NAME_0001.png, ...)")
      ->type_name("F.png");
  cmd.add_option("--index-out", a.indexOut,
                 "Also write every pixel's point as its input index (its place in the file or "
                 "scene): width*height little-endian uint32, row 0 at the top, 0xFFFFFFFF where "
                 "no point won the pixel (nothing drawn, or a mesh in front); of points at the "
                 "very same depth, the lowest index (with --path: NAME_0001.u32, ...)")
      ->type_name("F.u32");
  cmd.add_option("--shade", a.shade,
                 "Shading after the draw. edl: eye-dome lighting (Boucheny 2009, as in Potree and "
                 "CloudCompare): each pixel darkened by exp(-300 * STRENGTH * m), m the mean of "
                 "how far (log2 of the distance along Out) its 8 neighbours RADIUS pixels away "
                 "are in front of it; edges and creases darken, faces square to Out stay. It "
                 "shows the shape of a point cloud with no normals (a scan, a photogrammetry "
                 "cloud), most with one colour (--color solid:r,g,b or file) where the depth "
                 "ramp says little. STRENGTH 1, RADIUS 1.4 by default")
      ->type_name("none|edl[:STRENGTH[,RADIUS]]")
      ->capture_default_str();
}

namespace {

float shadeNumber(const std::string& text, const std::string& whole) {
  try {
    size_t used = 0;
    const float v = std::stof(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw UsageError("--shade: expected none, edl or edl:STRENGTH[,RADIUS], got '" + whole + "'");
}

}  // namespace

FrameOutputs frameOutputs(const FrameOutputArgs& a) {
  FrameOutputs o;
  o.depthOut = a.depthOut;
  o.indexOut = a.indexOut;
  if (a.shade == "none") return o;
  if (a.shade != "edl" && !a.shade.starts_with("edl:"))
    throw UsageError("--shade: expected none, edl or edl:STRENGTH[,RADIUS], got '" + a.shade + "'");
  image::EdlParams p;
  if (a.shade.size() > 4) {
    const std::string rest = a.shade.substr(4);
    const size_t comma = rest.find(',');
    p.strength = shadeNumber(rest.substr(0, comma), a.shade);
    if (comma != std::string::npos) p.radius = shadeNumber(rest.substr(comma + 1), a.shade);
  }
  if (!(p.strength > 0.0f && p.strength <= 100.0f))
    throw UsageError("--shade: expected STRENGTH in (0, 100], got '" + a.shade + "'");
  if (!(p.radius >= 1.0f && p.radius <= 16.0f))
    throw UsageError("--shade: expected RADIUS in 1..16 pixels, got '" + a.shade + "'");
  o.edl = p;
  return o;
}

std::string numberedName(const std::string& path, uint64_t number, int digits) {
  const std::filesystem::path p(path);
  const std::string ext = p.extension().string();
  const std::string stem = path.substr(0, path.size() - ext.size());
  char buf[32];
  std::snprintf(buf, sizeof buf, "_%0*llu", digits, (unsigned long long)number);
  return stem + buf + ext;
}

void prepareOutputs(const FrameOutputs& o, bool numbered) {
  for (const std::string* out : {&o.depthOut, &o.indexOut}) {
    if (out->empty()) continue;
    io::checkWritable(numbered ? numberedName(*out, 1, 4) : *out);
    if (!numbered) io::removeStaleTemps(*out);
  }
}

void checkDistinctFiles(const std::vector<NamedPath>& outputs,
                        const std::vector<NamedPath>& inputs) {
  struct Keyed {
    const NamedPath* named;
    std::string key;
  };
  const auto keyed = [](const std::vector<NamedPath>& paths) {
    std::vector<Keyed> k;
    for (const NamedPath& p : paths)
      if (!p.path.empty()) k.push_back({&p, io::fileIdentity(p.path)});
    return k;
  };
  const std::vector<Keyed> outs = keyed(outputs), ins = keyed(inputs);
  const auto text = [](const Keyed& k) { return k.named->option + " '" + k.named->path + "'"; };
  // `inner` is `outer` itself or a file under it (an output directory's).
  const auto within = [](const std::string& inner, const std::string& outer) {
    return !outer.empty() && inner.starts_with(outer) &&
           (inner.size() == outer.size() || inner[outer.size()] == '/');
  };
  for (size_t i = 0; i < outs.size(); ++i) {
    for (size_t k = 0; k < i; ++k)
      if (within(outs[i].key, outs[k].key) || within(outs[k].key, outs[i].key))
        throw UsageError(text(outs[i]) + " and " + text(outs[k]) +
                         " name one file: each output needs its own");
    for (const Keyed& in : ins)
      if (within(in.key, outs[i].key))
        throw UsageError(text(outs[i]) + " would replace the input " + text(in));
  }
}

FrameData frameData(const FrameOutputs& o, const gpu::Renderer& renderer,
                    const gpu::ViewSettings& view) {
  FrameData f;
  f.width = view.width;
  f.height = view.height;
  const gpu::ReadbackRequest r = o.request();
  if (r.depth)
    f.viewZ =
        image::viewDepths(renderer.depthTexels(), renderer.depthFormat() != VK_FORMAT_D32_SFLOAT,
                          gpu::projection(view));
  if (r.index) f.indices = renderer.pixelIndices();
  return f;
}

OutImage shadeImage(const FrameOutputs& o, const FrameData& f, OutImage image,
                    std::vector<uint8_t>& scratch) {
  if (!o.edl) return image;
  scratch.assign(image.pixels.begin(), image.pixels.end());
  image::eyeDomeLighting(scratch, f.viewZ, f.width, f.height, *o.edl);
  return {scratch, image.width, image.height};
}

void PendingOutputs::commit() {
  for (auto& f : files) f->commit();
}

PendingOutputs writeOutputs(const FrameOutputs& o, const FrameData& f, uint64_t number,
                            int digits) {
  PendingOutputs p;
  const auto name = [&](const std::string& path) {
    return number == 0 ? path : numberedName(path, number, digits);
  };
  if (!o.depthOut.empty()) {
    const image::DepthImage d = image::quantizeDepths(f.viewZ);
    const std::string mapping = image::depthMappingText(d.nearZ, d.farZ);
    const io::PngText texts[3] = {{"depth_near", image::shortest(d.nearZ)},
                                  {"depth_far", image::shortest(d.farZ)},
                                  {"Comment", "lookout --depth-out: " + mapping}};
    const std::vector<uint8_t> png = io::encodeGray16Png(d.values, f.width, f.height, texts);
    const std::string path = name(o.depthOut);
    p.files.push_back(std::make_unique<io::OutputFile>(path));
    std::fwrite(png.data(), 1, png.size(), p.files.back()->file());
    p.files.back()->close();
    p.lines.push_back("depth   " + path + " (16-bit, " + std::to_string(d.drawn) +
                      " pixels drawn): " + mapping);
  }
  if (!o.indexOut.empty()) {
    std::vector<uint8_t> bytes(f.indices.size() * 4);
    uint64_t hit = 0;
    for (size_t i = 0; i < f.indices.size(); ++i) {
      const uint32_t v = f.indices[i];
      hit += v != gpu::kRasterEmpty;
      for (int b = 0; b < 4; ++b) bytes[4 * i + b] = uint8_t(v >> (8 * b));  // little-endian
    }
    const std::string path = name(o.indexOut);
    p.files.push_back(std::make_unique<io::OutputFile>(path));
    std::fwrite(bytes.data(), 1, bytes.size(), p.files.back()->file());
    p.files.back()->close();
    p.lines.push_back("index   " + path + " (" + std::to_string(f.width) + "x" +
                      std::to_string(f.height) + " uint32 LE, " + std::to_string(hit) +
                      " pixels with a point; 0xFFFFFFFF: none)");
  }
  return p;
}

void StreamedIndices::add(std::span<const uint32_t> chunk, std::span<const uint32_t> texels,
                          bool unorm24, uint64_t base) {
  const uint32_t mask = unorm24 ? 0x00FFFFFFu : 0xFFFFFFFFu;
  if (indices.empty()) {
    indices.assign(chunk.size(), gpu::kRasterEmpty);
    depths.assign(chunk.size(), mask);  // above any depth a point can have
  }
  for (size_t i = 0; i < chunk.size(); ++i) {
    const uint32_t depth = texels[i] & mask;
    if (chunk[i] != gpu::kRasterEmpty && (indices[i] == gpu::kRasterEmpty || depth < depths[i])) {
      const uint64_t global = base + chunk[i];
      if (global >= gpu::kRasterEmpty)
        throw std::runtime_error("--index-out: input index " + std::to_string(global) +
                                 " does not fit a uint32 below 0xFFFFFFFF");
      indices[i] = uint32_t(global);
    }
    depths[i] = depth;
  }
}

}  // namespace lookout::app
