// What the figures (scene/figures.h) share: the article's cameras, an observer that frames a
// figure, and the parts several figures draw the same way (R's rows as arrows, a named arrow, a
// marked and named point, the world's axes, a square). Each family of figures is a file
// (figures_*.cpp); figures.cpp picks one by name.
#pragma once

#include "scene/figure_builder.h"
#include "scene/figures.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>

namespace lookout::scene::fig {

// The article's example ("An Example"): standing at (-1,0,1), facing (-2,0,2).
inline const glm::dvec3 kEye{-1, 0, 1}, kTarget{-2, 0, 2};
Camera lookAtCamera();   // before the pitch
Camera articleCamera();  // after looking up 45 degrees

std::string fixed2(double v);  // "%.2f"

// An observer looking at `centre` from `direction` (from the centre toward the observer), far
// enough that a sphere of `radius` about the centre fills the view's height.
Camera observerOf(const glm::dvec3& centre, const glm::dvec3& direction, double radius,
                  double fovYDegrees);
// A figure `size` high in an image of `aspect`: wider than 1.6 keeps it, narrower widens it.
inline double fitted(double size, double aspect) {
  return size / std::min(1.0, aspect / 1.6);
}

// The Right, Up and Out arrows of R at `at`, `length` long; `kindBits` added to each colour.
void rowArrows(FigureBuilder& b, const glm::dmat4& R, const glm::dvec3& at, double length,
               unsigned kindBits = 0);
// An arrow from a to b, and `text` at its tip moved by (dx, dy) label heights.
void namedArrow(FigureBuilder& b, const glm::dvec3& a, const glm::dvec3& tip, unsigned kind,
                double head, const std::string& text, double dx, double dy);
// A mark at p of `size`, and `text` to its left, `dy` label heights up.
void namedMark(FigureBuilder& b, const glm::dvec3& p, unsigned kind, double size,
               const std::string& text, double dy = -1.0);
// The world's X, Y and Z from `origin`, `length` long, each lettered at its tip.
void worldAxes(FigureBuilder& b, const glm::dvec3& origin, double length, double head,
               unsigned letterKind);
// The four sides of c[0] c[1] c[2] c[3].
void square(FigureBuilder& b, const glm::dvec3 (&c)[4], unsigned kind);

}  // namespace lookout::scene::fig
