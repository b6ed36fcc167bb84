#include "scene/figure_parts.h"

#include "math/angles.h"
#include "math/move.h"
#include "shared.h"

#include <cmath>
#include <cstdio>

namespace lookout::scene::fig {

Camera lookAtCamera() {
  return makeCamera(kEye, kTarget);
}

Camera articleCamera() {
  Camera c = lookAtCamera();
  applyMove(c, moveFrom(Move::Pitch, 45));
  return c;
}

std::string fixed2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

Camera observerOf(const glm::dvec3& centre, const glm::dvec3& direction, double radius,
                  double fovYDegrees) {
  const double distance = radius / std::tan(fovYDegrees * kPi / 360.0);
  return makeCamera(centre + distance * glm::normalize(direction), centre);
}

void rowArrows(FigureBuilder& b, const glm::dmat4& R, const glm::dvec3& at, double length,
               unsigned kindBits) {
  b.arrow(at, at + length * right(R), gpu::kObserverLineRight | kindBits);
  b.arrow(at, at + length * up(R), gpu::kObserverLineUp | kindBits);
  b.arrow(at, at + length * out(R), gpu::kObserverLineOut | kindBits);
}

void namedArrow(FigureBuilder& b, const glm::dvec3& a, const glm::dvec3& tip, unsigned kind,
                double head, const std::string& text, double dx, double dy) {
  b.arrow(a, tip, kind, head);
  b.label(text, tip, kind, dx, dy);
}

void namedMark(FigureBuilder& b, const glm::dvec3& p, unsigned kind, double size,
               const std::string& text, double dy) {
  b.mark(p, kind, size);
  b.label(text, p, kind, -0.4 - b.widthOf(text), dy);
}

void worldAxes(FigureBuilder& b, const glm::dvec3& origin, double length, double head,
               unsigned letterKind) {
  const char* names[3] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) {
    glm::dvec3 tip(0.0);
    tip[i] = length;
    b.arrow(origin, origin + tip, gpu::kObserverLineWorld, head);
    b.label(names[i], origin + tip, letterKind, 0.2, 0.1);
  }
}

void square(FigureBuilder& b, const glm::dvec3 (&c)[4], unsigned kind) {
  for (int i = 0; i < 4; ++i) b.line(c[i], c[(i + 1) % 4], kind);
}

}  // namespace lookout::scene::fig
