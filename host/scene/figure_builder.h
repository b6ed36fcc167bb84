// Drawing a figure's lines (scene/figures.h) in world space: arrows whose heads face the
// observer, dashes, circles and arcs, and labels that face the observer at a constant height in
// the image. Every primitive appends LINE_LIST vertices, w = a kObserverLine* colour.
#pragma once

#include "math/camera.h"
#include "scene/figures.h"

#include <glm/glm.hpp>

#include <span>
#include <string>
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
  // The same, centred on `at` across the image.
  void labelCentred(std::string_view text, const glm::dvec3& at, unsigned kind, double dy);
  double widthOf(std::string_view text) const;  // in label heights

  // A place a label may go: as label()'s `at`, `dx`, `dy` (for a block of lines, its lower
  // left corner).
  struct Spot {
    glm::dvec3 at;
    double dx, dy;
  };
  // Draws `lines` (one below the other, centred on the widest) at the first of `spots` where
  // their box, with kPlacementMargin, crosses no line drawn so far and lies inside an image of
  // `aspect` (width / height); with none clear, at the spot with the fewest crossings. Returns
  // the index of the spot used. So a figure draws its shapes first, then places its labels.
  size_t labelClear(std::span<const std::string> lines, unsigned kind, std::span<const Spot> spots,
                    double aspect);
  size_t labelClear(const std::string& text, unsigned kind, std::span<const Spot> spots,
                    double aspect);
  // Spots for a block `width` x `height` label heights about a shape of `radius` (world units)
  // at `centre`, as the observer sees it: below first, then above, right, left and the
  // diagonals and between, at five distances.
  std::vector<Spot> spotsAround(const glm::dvec3& centre, double radius, double width,
                                double height) const;
  // labelClear about a point: `text` near `at`, where no line is.
  size_t labelNear(const std::string& text, const glm::dvec3& at, unsigned kind, double aspect) {
    return labelClear(text, kind, spotsAround(at, 0.0, widthOf(text), 1.0), aspect);
  }
  // The height of a block of `n` lines, in label heights.
  static double blockHeight(size_t n) { return n == 0 ? 0 : 1.0 + kLineStep * double(n - 1); }
  static constexpr double kLineStep = 1.3;  // from one line of a block to the next

  // The lines and the labels' boxes, into the scene.
  void finish(FigureScene& f);

 private:
  double unitAt(const glm::dvec3& p) const;  // one glyph grid unit at p, in world units
  FigureLabel boxOf(std::string_view text, const glm::dvec3& at, double dx, double dy) const;
  Camera observer_;
  double tanHalfFov_;
  double labelHeight_;
  std::vector<glm::vec4> lines_;
  std::vector<FigureLabel> labels_;
};

}  // namespace lookout::scene
