#include "scene/color_mode.h"

#include "scene/point_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace lookout::scene {

namespace {

const char* const kKinds = "file, depth, height, intensity, class or solid:r,g,b";

std::invalid_argument badMode(const std::string& text, const std::string& why = "") {
  return std::invalid_argument("--color: expected " + std::string(kKinds) + ", got '" + text + "'" +
                               why);
}

// "r,g,b", each a number in 0..1.
uint32_t parseSolid(const std::string& text, const std::string& whole) {
  float c[3];
  size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t comma = text.find(',', start);
    if ((i == 2) != (comma == std::string::npos)) throw badMode(whole, " (solid needs r,g,b)");
    const std::string part = text.substr(start, i == 2 ? std::string::npos : comma - start);
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), c[i]);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size() || !(c[i] >= 0.0f) ||
        c[i] > 1.0f)
      throw badMode(whole, " ('" + part + "' is not a number in 0..1)");
    start = comma + 1;
  }
  const auto byte = [](float v) { return uint32_t(std::lround(v * 255.0f)); };
  return packRgba(byte(c[0]), byte(c[1]), byte(c[2]));
}

std::string attributesOf(const PointScene& s) {
  std::string has;
  const auto add = [&](bool present, const char* name) {
    if (present) has += (has.empty() ? "" : ", ") + std::string(name);
  };
  add(!s.fileColors.empty(), "colours");
  add(!s.intensity.empty(), "intensity");
  add(!s.classification.empty(), "classification");
  return has.empty() ? "it has no per-point attributes" : "it has " + has;
}

std::invalid_argument missing(const PointScene& s, const char* mode, const char* what) {
  return std::invalid_argument(std::string("--color ") + mode + ": " + s.name + " has no " + what +
                               " (" + attributesOf(s) + ")");
}

template <class F>
std::vector<float> sampleOf(size_t n, F value) {
  const size_t k = std::min(n, kPercentileSample);
  std::vector<float> out;
  out.reserve(k);
  for (size_t j = 0; j < k; ++j) out.push_back(value(size_t(uint64_t(j) * n / k)));
  return out;
}

// Maps v from [lo, hi] to [0, 1], clamped; the middle where the range is empty.
float unitOf(float v, double lo, double hi) {
  if (!(hi > lo)) return 0.5f;
  return float(std::clamp((double(v) - lo) / (hi - lo), 0.0, 1.0));
}

void rampColors(std::vector<uint32_t>& colors, size_t n, std::span<const float> sample,
                uint32_t (*ramp)(float), const auto& value) {
  const double lo = percentile(sample, 0.01), hi = percentile(sample, 0.99);
  colors.resize(n);
  for (size_t i = 0; i < n; ++i) colors[i] = ramp(unitOf(value(i), lo, hi));
}

uint32_t greyRamp(float t) {
  const uint32_t g = uint32_t(std::lround(std::clamp(t, 0.0f, 1.0f) * 255.0f));
  return packRgba(g, g, g);
}

}  // namespace

double percentile(std::span<const float> values, double q) {
  std::vector<float> v;
  v.reserve(std::min(values.size(), kPercentileSample));
  const size_t n = values.size(), k = std::min(n, kPercentileSample);
  for (size_t j = 0; j < k; ++j) {
    const float x = values[size_t(uint64_t(j) * n / k)];
    if (!std::isnan(x)) v.push_back(x);
  }
  if (v.empty()) return 0.0;
  const size_t at = size_t(std::lround(std::clamp(q, 0.0, 1.0) * double(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + ptrdiff_t(at), v.end());
  return v[at];
}

uint32_t heightRamp(float t) {
  // Five stops of viridis (perceptually even, readable in grey), linear between them in sRGB.
  static constexpr uint8_t kStops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const float x = std::clamp(std::isnan(t) ? 0.0f : t, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(int(x), 3);
  const float f = x - float(i);
  uint32_t c[3];
  for (int k = 0; k < 3; ++k)
    c[k] = uint32_t(std::lround(float(kStops[i][k]) + f * float(kStops[i + 1][k] - kStops[i][k])));
  return packRgba(c[0], c[1], c[2]);
}

uint32_t classColor(uint8_t classification) {
  // ASPRS LAS 1.4 standard classes 0-18 (table 17), in the colours viewers commonly use.
  static constexpr uint8_t kClasses[19][3] = {
      {160, 160, 160},  // 0 created, never classified
      {200, 200, 200},  // 1 unclassified
      {166, 118, 60},   // 2 ground
      {150, 210, 100},  // 3 low vegetation
      {70, 170, 60},    // 4 medium vegetation
      {20, 110, 30},    // 5 high vegetation
      {220, 60, 50},    // 6 building
      {255, 0, 255},    // 7 low point (noise)
      {255, 255, 0},    // 8 reserved (model key-point in 1.0-1.3)
      {40, 100, 230},   // 9 water
      {140, 90, 50},    // 10 rail
      {90, 90, 90},     // 11 road surface
      {255, 200, 0},    // 12 reserved (overlap in 1.0-1.3)
      {255, 230, 120},  // 13 wire - guard (shield)
      {255, 160, 0},    // 14 wire - conductor (phase)
      {255, 110, 0},    // 15 transmission tower
      {200, 140, 255},  // 16 wire-structure connector
      {120, 200, 230},  // 17 bridge deck
      {255, 80, 160},   // 18 high noise
  };
  if (classification >= 19) return packRgba(255, 255, 255);  // reserved and user classes
  const uint8_t* c = kClasses[classification];
  return packRgba(c[0], c[1], c[2]);
}

std::vector<uint32_t> intensityColors(std::span<const float> intensity) {
  std::vector<uint32_t> colors;
  rampColors(colors, intensity.size(), intensity, greyRamp, [&](size_t i) { return intensity[i]; });
  return colors;
}

ColorMode parseColorMode(const std::string& text) {
  static const std::pair<const char*, ColorKind> kNames[] = {{"file", ColorKind::File},
                                                             {"depth", ColorKind::Depth},
                                                             {"height", ColorKind::Height},
                                                             {"intensity", ColorKind::Intensity},
                                                             {"class", ColorKind::Class}};
  for (const auto& [name, kind] : kNames)
    if (text == name) return {kind, 0};
  if (text.starts_with("solid:")) return {ColorKind::Solid, parseSolid(text.substr(6), text)};
  throw badMode(text);
}

std::string colorModeName(const ColorMode& mode) {
  switch (mode.kind) {
    case ColorKind::Auto:
      return "auto";
    case ColorKind::File:
      return "file";
    case ColorKind::Depth:
      return "depth";
    case ColorKind::Height:
      return "height";
    case ColorKind::Intensity:
      return "intensity";
    case ColorKind::Class:
      return "class";
    case ColorKind::Solid:
      break;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "solid:%.3g,%.3g,%.3g", (mode.solid & 255) / 255.0,
                (mode.solid >> 8 & 255) / 255.0, (mode.solid >> 16 & 255) / 255.0);
  return buf;
}

ColorKind applyColorMode(PointScene& s, const ColorMode& mode, const glm::dvec3& worldUp) {
  s.colors.clear();
  ColorKind kind = mode.kind;
  if (kind == ColorKind::Auto) kind = s.fileColors.empty() ? ColorKind::Depth : ColorKind::File;
  switch (kind) {
    case ColorKind::File:
      if (s.fileColors.empty()) throw missing(s, "file", "colours");
      s.colors = s.fileColors;
      break;
    case ColorKind::Height: {
      const glm::vec3 up(glm::normalize(worldUp));
      const auto height = [&](size_t i) { return glm::dot(glm::vec3(s.points[i]), up); };
      rampColors(s.colors, s.points.size(), sampleOf(s.points.size(), height), heightRamp, height);
      break;
    }
    case ColorKind::Intensity: {
      if (s.intensity.empty()) throw missing(s, "intensity", "intensity");
      s.colors = intensityColors(s.intensity);
      break;
    }
    case ColorKind::Class:
      if (s.classification.empty()) throw missing(s, "class", "classification");
      s.colors.resize(s.points.size());
      for (size_t i = 0; i < s.points.size(); ++i) s.colors[i] = classColor(s.classification[i]);
      break;
    case ColorKind::Solid:
      s.colors.assign(s.points.size(), mode.solid);
      break;
    default:
      break;  // Depth: the GPU's ramp
  }
  return kind;
}

}  // namespace lookout::scene
