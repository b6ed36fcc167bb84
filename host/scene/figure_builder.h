// Drawing a figure's lines (scene/figures.h) in world space: arrows whose heads face the
// observer, dashes, circles and arcs, and labels that face the observer at a constant height in
// the image. Every primitive appends LINE_LIST vertices, w = a kObserverLine* colour.
#pragma once

#include "math/camera.h"

#include <glm/glm.hpp>

#include <string_view>
#include <vector>

namespace lookout::scene {

class FigureBuilder {
 public:
  // `observer` sees the figure with vertical field of view `fovYDegrees`; labels are
  // `labelHeight` of the image's height.
  FigureBuilder(const Camera& observer, double fovYDegrees, double labelHeight = 0.038);

  void line(const glm::dvec3& a, const glm::dvec3& b, unsigned kind);
  void dashed(const glm::dvec3& a, const glm::dvec3& b, unsigned kind, double dash = 0.08);
  // A shaft from a to b and a head at b, in the plane that faces the observer.
  void arrow(const glm::dvec3& a, const glm::dvec3& b, unsigned kind, double head = 0.12);
  // A circle about `centre` in the plane of the unit vectors u, v.
  void circle(const glm::dvec3& centre, const glm::dvec3& u, const glm::dvec3& v, double radius,
              unsigned kind, int segments = 72);
  // The circle of a sphere's outline as the observer sees it.
  void outline(const glm::dvec3& centre, double radius, unsigned kind);
  // An arc about `centre` from unit vector `from` to unit vector `to` (the shorter way), radius
  // `radius`, with an arrowhead at its end.
  void arc(const glm::dvec3& centre, const glm::dvec3& from, const glm::dvec3& to, double radius,
           unsigned kind);
  // A small cross (three short lines along the world axes) marking a point.
  void mark(const glm::dvec3& p, unsigned kind, double size = 0.06);
  // `text` facing the observer, its lower left corner at `at` moved by (dx, dy) label heights
  // along the observer's Right and Up. dx = -0.5 * widthOf(text) centres it.
  void label(std::string_view text, const glm::dvec3& at, unsigned kind, double dx = 0.3,
             double dy = 0.3);
  double widthOf(std::string_view text) const;  // in label heights

  std::vector<glm::vec4> take() { return std::move(lines_); }

 private:
  double unitAt(const glm::dvec3& p) const;  // one glyph grid unit at p, in world units
  Camera observer_;
  double tanHalfFov_;
  double labelHeight_;
  std::vector<glm::vec4> lines_;
};

}  // namespace lookout::scene
