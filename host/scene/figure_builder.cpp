#include "scene/figure_builder.h"

#include "math/angles.h"
#include "scene/figure_layout.h"
#include "scene/stroke_font.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace lookout::scene {

FigureBuilder::FigureBuilder(const Camera& observer, double fovYDegrees, double labelHeight)
    : observer_(observer),
      tanHalfFov_(std::tan(fovYDegrees * kPi / 360.0)),
      labelHeight_(labelHeight) {}

void FigureBuilder::line(const glm::dvec3& a, const glm::dvec3& b, unsigned kind) {
  lines_.emplace_back(glm::vec3(a), float(kind));
  lines_.emplace_back(glm::vec3(b), float(kind));
}

void FigureBuilder::dashed(const glm::dvec3& a, const glm::dvec3& b, unsigned kind, double dash) {
  const double length = glm::length(b - a);
  const int n = std::max(1, int(std::round(length / (2 * dash))));
  for (int i = 0; i < n; ++i)
    line(a + (b - a) * (double(2 * i) / (2 * n - 1)),
         a + (b - a) * (double(2 * i + 1) / (2 * n - 1)), kind);
}

void FigureBuilder::arrow(const glm::dvec3& a, const glm::dvec3& b, unsigned kind, double head) {
  // A zero vector (d Out when Out is level) has no direction to point a head along.
  if (glm::length(b - a) < 1e-12) return;
  line(a, b, kind);
  const glm::dvec3 along = glm::normalize(b - a);
  // Across the shaft and across the line of sight: the head is seen flat, never edge-on.
  glm::dvec3 side = glm::cross(along, b - observer_.eye);
  if (glm::length(side) < 1e-9) side = right(observer_.R);
  side = glm::normalize(side);
  line(b, b - head * (along * 1.8 + side), kind);
  line(b, b - head * (along * 1.8 - side), kind);
}

void FigureBuilder::circle(const glm::dvec3& centre, const glm::dvec3& u, const glm::dvec3& v,
                           double radius, unsigned kind, int segments) {
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2 * kPi * i / segments, a1 = 2 * kPi * (i + 1) / segments;
    line(centre + radius * (std::cos(a0) * u + std::sin(a0) * v),
         centre + radius * (std::cos(a1) * u + std::sin(a1) * v), kind);
  }
}

void FigureBuilder::outline(const glm::dvec3& centre, double radius, unsigned kind) {
  // Seen from a finite distance the outline is a slightly smaller circle nearer the observer;
  // at a figure's distances the difference is under a pixel, so the great circle facing the
  // observer is drawn.
  const glm::dvec3 toEye = glm::normalize(observer_.eye - centre);
  glm::dvec3 u = glm::normalize(glm::cross(toEye, up(observer_.R)));
  const glm::dvec3 v = glm::cross(u, toEye);
  circle(centre, u, v, radius, kind);
}

void FigureBuilder::arc(const glm::dvec3& centre, const glm::dvec3& from, const glm::dvec3& to,
                        double radius, unsigned kind) {
  const double angle = std::acos(std::clamp(glm::dot(from, to), -1.0, 1.0));
  glm::dvec3 ortho = to - glm::dot(to, from) * from;  // from and ortho span the arc's plane
  if (glm::length(ortho) < 1e-9) return;
  ortho = glm::normalize(ortho);
  const int n = std::max(4, int(angle / (kPi / 48)));
  auto at = [&](double a) { return centre + radius * (std::cos(a) * from + std::sin(a) * ortho); };
  for (int i = 0; i < n; ++i) line(at(angle * i / n), at(angle * (i + 1) / n), kind);
  const glm::dvec3 tip = at(angle);
  const glm::dvec3 tangent = glm::normalize(-std::sin(angle) * from + std::cos(angle) * ortho);
  const glm::dvec3 inward = glm::normalize(centre - tip);
  const double head = 0.09 * radius + 0.02;
  line(tip, tip - head * (1.6 * tangent + inward), kind);
  line(tip, tip - head * (1.6 * tangent - inward), kind);
}

void FigureBuilder::mark(const glm::dvec3& p, unsigned kind, double size) {
  const glm::dvec3 r = right(observer_.R), u = up(observer_.R);
  line(p - size * (r + u), p + size * (r + u), kind);
  line(p - size * (r - u), p + size * (r - u), kind);
}

double FigureBuilder::unitAt(const glm::dvec3& p) const {
  // The view's height at p's depth, times the label's share of it, over the glyph's height.
  const double depth = std::max(1e-6, glm::dot(p - observer_.eye, out(observer_.R)));
  return 2 * tanHalfFov_ * depth * labelHeight_ / kGlyphHeight;
}

double FigureBuilder::widthOf(std::string_view text) const {
  return strokeTextWidth(text) / kGlyphHeight;
}

FigureLabel FigureBuilder::boxOf(std::string_view text, const glm::dvec3& at, double dx,
                                 double dy) const {
  const double unit = unitAt(at);
  const glm::dvec3 r = right(observer_.R) * unit, u = up(observer_.R) * unit;
  FigureLabel box;
  box.text = text;
  box.corner = at + kGlyphHeight * (dx * r + dy * u);
  box.across = strokeTextWidth(text) * r;
  box.upward = kGlyphHeight * u;
  return box;
}

void FigureBuilder::label(std::string_view text, const glm::dvec3& at, unsigned kind, double dx,
                          double dy) {
  FigureLabel box = boxOf(text, at, dx, dy);
  const double unit = unitAt(at);
  const glm::dvec3 r = right(observer_.R) * unit, u = up(observer_.R) * unit;
  std::vector<glm::dvec3> strokes;
  strokeText(strokes, text, box.corner, r, u);
  box.first = lines_.size();
  for (size_t i = 0; i + 1 < strokes.size(); i += 2) line(strokes[i], strokes[i + 1], kind);
  box.count = lines_.size() - box.first;
  labels_.push_back(std::move(box));
}

void FigureBuilder::labelCentred(std::string_view text, const glm::dvec3& at, unsigned kind,
                                 double dy) {
  label(text, at, kind, -0.5 * widthOf(text), dy);
}

size_t FigureBuilder::labelClear(std::span<const std::string> lines, unsigned kind,
                                 std::span<const Spot> spots, double aspect) {
  double width = 0;
  for (const std::string& l : lines) width = std::max(width, widthOf(l));
  const double height = blockHeight(lines.size());
  size_t best = 0, fewest = SIZE_MAX;
  for (size_t i = 0; i < spots.size() && fewest > 0; ++i) {
    // The block's box: a label of its width whose capitals are `height` label heights tall.
    FigureLabel box = boxOf("", spots[i].at, spots[i].dx, spots[i].dy);
    box.across = right(observer_.R) * (unitAt(spots[i].at) * kGlyphHeight * width);
    box.upward *= height;
    const ImageRect rect = onImagePlane(observer_, box, kPlacementMargin / height);
    size_t n = insideView(rect, tanHalfFov_, aspect) ? 0 : SIZE_MAX / 2;
    for (size_t v = 0; v + 1 < lines_.size(); v += 2)
      n += segmentCrossesRect(observer_, lines_[v], lines_[v + 1], rect);
    if (n < fewest) {
      fewest = n;
      best = i;
    }
  }
  const Spot& s = spots[best];
  for (size_t l = 0; l < lines.size(); ++l)
    label(lines[l], s.at, kind, s.dx + 0.5 * (width - widthOf(lines[l])),
          s.dy + kLineStep * double(lines.size() - 1 - l));
  return best;
}

size_t FigureBuilder::labelClear(const std::string& text, unsigned kind,
                                 std::span<const Spot> spots, double aspect) {
  return labelClear(std::span<const std::string>(&text, 1), kind, spots, aspect);
}

std::vector<FigureBuilder::Spot> FigureBuilder::spotsAround(const glm::dvec3& centre, double radius,
                                                            double width, double height) const {
  const glm::dvec3 r = right(observer_.R), u = up(observer_.R);
  const double label = unitAt(centre) * kGlyphHeight;  // one label height at the centre
  const double degrees[16] = {-90,   90,     0,    180,   -45,   -135,   45,   135,
                              -67.5, -112.5, 67.5, 112.5, -22.5, -157.5, 22.5, 157.5};
  std::vector<Spot> spots;
  for (const double gap : {0.3, 1.0, 2.0, 3.0, 4.5})
    for (const double a : degrees) {
      const double c = std::cos(a * kPi / 180), s = std::sin(a * kPi / 180);
      // The block's nearest edge faces the shape: left of it when it is to the left, etc.
      const double cx = std::abs(c) < 1e-9 ? 0 : c, sy = std::abs(s) < 1e-9 ? 0 : s;
      spots.push_back({centre + (radius + gap * label) * (cx * r + sy * u), -0.5 * width * (1 - cx),
                       -0.5 * height * (1 - sy)});
    }
  return spots;
}

void FigureBuilder::finish(FigureScene& f) {
  f.lines = std::move(lines_);
  f.labels = std::move(labels_);
}

}  // namespace lookout::scene
