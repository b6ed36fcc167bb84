#include "scene/observer_legend.h"

#include "scene/stroke_font.h"
#include "vk/srgb.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

namespace lookout::scene {

namespace {

// A row of the legend: a swatch (a dot for points, a short line for lines; two lines for the
// eye's axes) and its words.
struct Row {
  enum Swatch { Dot, Line, TwoLines } swatch;
  uint32_t colour, second;
  const char* text;
};

std::vector<Row> rows(const LegendColours& c) {
  return {{Row::Dot, c.kept, 0, "KEPT"},
          {Row::Dot, c.behind, 0, "BEHIND: CULLED"},
          {Row::Dot, c.outside, 0, "OUTSIDE (FRUSTUM MODE)"},
          {Row::Line, c.out, 0, "OUT"},
          {Row::Line, c.frustum, 0, "THE CAMERA'S FRUSTUM"},
          {Row::Line, c.plane, 0, "THE CULL PLANE"},
          {Row::TwoLines, c.right, c.up, "RIGHT, UP"}};
}

// The legend's measures in pixels, from one capital's height.
struct Layout {
  double glyph, pad, pitch, swatch, gap;
  static Layout of(double glyph) {
    return {glyph, 0.6 * glyph, 1.6 * glyph, 1.4 * glyph, 0.6 * glyph};
  }
};

double textWidth(const std::vector<Row>& r, double glyph) {
  double w = 0;
  for (const Row& row : r) w = std::max(w, strokeTextWidth(row.text) / kGlyphHeight * glyph);
  return w;
}

uint32_t backgroundOf(const io::RgbaImage& image, uint32_t x0, uint32_t width) {
  std::unordered_map<uint32_t, size_t> count;
  const uint8_t* p = image.pixels.data();
  for (uint32_t y = 0; y < image.height; y += 2)
    for (uint32_t x = x0; x < x0 + width; x += 2) {
      const uint8_t* q = p + (size_t(y) * image.width + x) * 4;
      ++count[uint32_t(q[0]) | uint32_t(q[1]) << 8 | uint32_t(q[2]) << 16 | uint32_t(q[3]) << 24];
    }
  return std::max_element(count.begin(), count.end(),
                          [](const auto& a, const auto& b) { return a.second < b.second; })
      ->first;
}

// What the legend would hide at `r`: the pixels not of the background, a line's (the camera's
// Out, frustum, axes and plane: what the view is about) counting as many as a patch of points.
size_t coveredIn(const io::RgbaImage& image, const LegendRect& r, uint32_t background,
                 const LegendColours& c) {
  constexpr size_t kLineWeight = 20;
  size_t n = 0;
  for (uint32_t y = r.y; y < r.y + r.height; ++y)
    for (uint32_t x = r.x; x < r.x + r.width; ++x) {
      const uint8_t* q = image.pixels.data() + (size_t(y) * image.width + x) * 4;
      const uint32_t p =
          uint32_t(q[0]) | uint32_t(q[1]) << 8 | uint32_t(q[2]) << 16 | uint32_t(q[3]) << 24;
      if (p == background) continue;
      const bool line = p == c.out || p == c.frustum || p == c.plane || p == c.right || p == c.up;
      n += line ? kLineWeight : 1;
    }
  return n;
}

void drawText(io::RgbaImage image, const char* text, glm::dvec2 baseline, double glyph,
              double stroke, uint32_t colour) {
  std::vector<glm::dvec3> v;
  const double unit = glyph / kGlyphHeight;
  strokeText(v, text, glm::dvec3(baseline, 0), glm::dvec3(unit, 0, 0), glm::dvec3(0, -unit, 0));
  for (size_t i = 0; i + 1 < v.size(); i += 2)
    io::drawSegment(image, glm::dvec2(v[i]), glm::dvec2(v[i + 1]), stroke, colour);
}

}  // namespace

LegendColours observerLegendColours() {
  const auto c = [](float r, float g, float b) { return gpu::packSrgb({r, g, b, 1.0f}); };
  return {c(1.0f, 0.42f, 0.04f), c(0.015f, 0.07f, 0.55f), c(0.2f, 0.05f, 0.25f),
          c(0.3f, 1.0f, 0.15f),  c(0.9f, 0.9f, 0.9f),     c(0.3f, 0.55f, 1.0f),
          c(1.0f, 0.15f, 0.15f), c(0.2f, 0.9f, 1.0f),     c(0.95f, 0.95f, 0.95f)};
}

std::optional<LegendRect> observerLegendSize(uint32_t width, uint32_t height) {
  const std::vector<Row> r = rows(observerLegendColours());
  const Layout l = Layout::of(std::max(8.0, std::round(0.025 * height)));
  const double w = 2 * l.pad + l.swatch + l.gap + textWidth(r, l.glyph);
  const double h = 2 * l.pad + l.pitch * double(r.size() - 1) + l.glyph;
  if (w > kLegendShare * width || h > kLegendShare * height) return std::nullopt;
  return LegendRect{0, 0, uint32_t(std::ceil(w)), uint32_t(std::ceil(h))};
}

std::optional<LegendRect> drawObserverLegend(io::RgbaImage image, uint32_t x0, uint32_t width) {
  std::optional<LegendRect> size = observerLegendSize(width, image.height);
  if (!size || x0 + width > image.width) return std::nullopt;
  const LegendColours colours = observerLegendColours();
  const std::vector<Row> r = rows(colours);
  const Layout l = Layout::of(std::max(8.0, std::round(0.025 * image.height)));
  // The corner where the legend hides the least of the picture; top left on a tie.
  const uint32_t margin = uint32_t(l.pad);
  const uint32_t background = backgroundOf(image, x0, width);
  LegendRect best = *size;
  size_t fewest = SIZE_MAX;
  for (int corner = 0; corner < 4; ++corner) {
    LegendRect c = *size;
    c.x = corner & 1 ? x0 + width - margin - c.width : x0 + margin;
    c.y = corner & 2 ? image.height - margin - c.height : margin;
    const size_t n = coveredIn(image, c, background, colours);
    if (n < fewest) {
      fewest = n;
      best = c;
    }
  }
  io::darkenRect(image, int(best.x), int(best.y), int(best.x + best.width),
                 int(best.y + best.height), 0.15);
  const double stroke = std::max(1.2, l.glyph / 9.0);
  for (size_t i = 0; i < r.size(); ++i) {
    const double top = best.y + l.pad + l.pitch * double(i), mid = top + 0.5 * l.glyph;
    const double left = best.x + l.pad;
    switch (r[i].swatch) {
      case Row::Dot: {
        const int s = int(std::round(0.9 * l.glyph)), cx = int(left + 0.5 * l.swatch);
        io::fillRect(image, cx - s / 2, int(mid) - s / 2, cx - s / 2 + s, int(mid) - s / 2 + s,
                     r[i].colour);
        break;
      }
      case Row::Line:
        io::drawSegment(image, {left, mid}, {left + l.swatch, mid}, 2 * stroke, r[i].colour);
        break;
      case Row::TwoLines:
        io::drawSegment(image, {left, mid}, {left + 0.45 * l.swatch, mid}, 2 * stroke, r[i].colour);
        io::drawSegment(image, {left + 0.55 * l.swatch, mid}, {left + l.swatch, mid}, 2 * stroke,
                        r[i].second);
        break;
    }
    drawText(image, r[i].text, {left + l.swatch + l.gap, top + l.glyph}, l.glyph, stroke,
             colours.text);
  }
  return best;
}

std::span<const uint8_t> withObserverLegend(std::span<const uint8_t> observer, uint32_t width,
                                            uint32_t height, std::vector<uint8_t>& scratch) {
  scratch.assign(observer.begin(),
                 observer.begin() + std::min(observer.size(), size_t(width) * height * 4));
  scratch.resize(size_t(width) * height * 4);
  drawObserverLegend({scratch, width, height}, 0, width);
  return scratch;
}

}  // namespace lookout::scene
