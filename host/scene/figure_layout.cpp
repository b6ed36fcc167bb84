#include "scene/figure_layout.h"

#include "math/angles.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lookout::scene {

namespace {

constexpr double kNearest = 1e-6;  // view depth: what is nearer is behind the observer

glm::dvec3 toView(const Camera& observer, const glm::dvec3& p) {
  const glm::dvec3 d = p - observer.eye;
  return {glm::dot(d, right(observer.R)), glm::dot(d, up(observer.R)),
          glm::dot(d, out(observer.R))};
}

// Liang-Barsky: clips the parameter range [t0, t1] of p + t d to one slab p.i + t d.i in [lo, hi].
bool clip(double p, double d, double lo, double hi, double& t0, double& t1) {
  if (std::abs(d) < 1e-300) return p >= lo && p <= hi;
  double a = (lo - p) / d, b = (hi - p) / d;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}

// What the segment starting at lines[vertex] is: a label's stroke, or a shape of one colour.
std::string whatCrosses(const FigureScene& f, size_t vertex) {
  for (const FigureLabel& other : f.labels)
    if (vertex >= other.first && vertex < other.first + other.count)
      return "the label '" + other.text + "'";
  return "a line of colour " + std::to_string(unsigned(f.lines[vertex].w));
}

}  // namespace

ImageRect onImagePlane(const Camera& observer, const FigureLabel& box, double margin) {
  ImageRect r{glm::dvec2(std::numeric_limits<double>::max()),
              glm::dvec2(std::numeric_limits<double>::lowest())};
  double depth = 0;
  for (const glm::dvec3& c : {box.corner, box.corner + box.across, box.corner + box.upward,
                              box.corner + box.across + box.upward}) {
    const glm::dvec3 v = toView(observer, c);
    depth = std::max(kNearest, v.z);
    r.lo = glm::min(r.lo, glm::dvec2(v) / depth);
    r.hi = glm::max(r.hi, glm::dvec2(v) / depth);
  }
  // The box faces the observer, so its corners share one depth.
  const double pad = margin * glm::length(box.upward) / depth;
  r.lo -= pad;
  r.hi += pad;
  return r;
}

bool insideView(const ImageRect& rect, double tanHalfFovY, double aspect) {
  const glm::dvec2 edge(tanHalfFovY * aspect, tanHalfFovY);
  return rect.lo.x >= -edge.x && rect.lo.y >= -edge.y && rect.hi.x <= edge.x && rect.hi.y <= edge.y;
}

bool segmentCrossesRect(const Camera& observer, const glm::vec4& a, const glm::vec4& b,
                        const ImageRect& rect) {
  glm::dvec3 p = toView(observer, glm::dvec3(a)), q = toView(observer, glm::dvec3(b));
  if (p.z < kNearest && q.z < kNearest) return false;
  // The part in front of the observer.
  if (p.z < kNearest) p = q + (p - q) * ((q.z - kNearest) / (q.z - p.z));
  if (q.z < kNearest) q = p + (q - p) * ((p.z - kNearest) / (p.z - q.z));
  const glm::dvec2 s = glm::dvec2(p) / p.z, d = glm::dvec2(q) / q.z - s;
  double t0 = 0, t1 = 1;
  return clip(s.x, d.x, rect.lo.x, rect.hi.x, t0, t1) &&
         clip(s.y, d.y, rect.lo.y, rect.hi.y, t0, t1);
}

std::vector<std::string> labelCrossings(const FigureScene& f) {
  std::vector<std::string> out;
  for (const FigureLabel& label : f.labels) {
    const ImageRect rect = onImagePlane(f.observer, label, kCheckMargin);
    std::vector<std::string> what;
    for (size_t v = 0; v + 1 < f.lines.size(); v += 2) {
      if (v >= label.first && v < label.first + label.count) continue;
      if (!segmentCrossesRect(f.observer, f.lines[v], f.lines[v + 1], rect)) continue;
      const std::string w = whatCrosses(f, v);
      if (std::find(what.begin(), what.end(), w) == what.end()) what.push_back(w);
    }
    if (what.empty()) continue;
    std::string line = f.name + ": '" + label.text + "' is crossed by ";
    for (size_t i = 0; i < what.size(); ++i) line += (i ? "; " : "") + what[i];
    out.push_back(line);
  }
  return out;
}

std::vector<std::string> labelsOutside(const FigureScene& f, double aspect) {
  std::vector<std::string> out;
  const double tanHalf = std::tan(f.fovYDegrees * kPi / 360.0);
  for (const FigureLabel& label : f.labels)
    if (!insideView(onImagePlane(f.observer, label, 0.0), tanHalf, aspect))
      out.push_back(f.name + ": '" + label.text + "' is not wholly inside the image");
  return out;
}

}  // namespace lookout::scene
