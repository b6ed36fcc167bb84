// Building R with World Up: Figure 3 (looking up about the tangent), Figure 4 (one line of
// sight, many rolls) and Figures 6 and 7 (Up from World Up).
#include "math/angles.h"
#include "math/move.h"
#include "scene/figure_families.h"
#include "scene/figure_parts.h"
#include "shared.h"

#include <cmath>

namespace lookout::scene::fig {

using namespace gpu;  // the kObserverLine* colours (shared.h)

namespace {
constexpr unsigned kDim = kObserverLineDim;
}

// Figure 3, "Looking up slowly": the eye P on a circle about the origin in the XZ plane, facing
// P' away from the centre; looking up by theta turns Out about L, the circle's tangent at P,
// which is Right (Figure 5: "Right is parallel to the tangent of the circle at point P").
FigureScene lookUp(double aspect, const Given& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera before = given ? *given : lookAtCamera();
  Camera after = before;
  applyMove(after, moveFrom(Move::Pitch, 45));
  f.camera = after;
  const glm::dvec3 e = before.eye, o = out(before.R), r = right(before.R);
  const double radius = glm::length(glm::dvec3(e.x, 0, e.z));
  f.observer = observerOf(glm::dvec3(-0.55, 0.3, 0.55), glm::dvec3(1.1, 0.9, -0.25),
                          fitted(1.95, aspect), f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);
  b.circle(glm::dvec3(0.0), {1, 0, 0}, {0, 0, 1}, radius, kObserverLineWorld);
  b.mark(glm::dvec3(0.0), kObserverLineWorld);
  b.label("O", glm::dvec3(0.0), kObserverLineText | kDim, 0.3, -1.2);
  b.dashed(glm::dvec3(0.0), e, kObserverLineWorld | kDim);
  b.line(e - 1.3 * r, e + 1.3 * r, kObserverLineRight);
  b.label("L (RIGHT)", e + 1.3 * r, kObserverLineRight, 0.3, -0.4);
  const glm::dvec3 facing = e + 0.9 * o;
  b.arrow(e, facing, kObserverLineOut | kDim, 0.07);
  b.mark(facing, kObserverLineText);
  b.label("P'", facing, kObserverLineText, 0.3, -1.0);
  namedArrow(b, e, e + 0.9 * out(after.R), kObserverLineOut, 0.07, "OUT AFTER", 0.3, 0.0);
  b.arc(e, o, out(after.R), 0.45, kObserverLineAccent);
  b.label("THETA = 45", e + 0.45 * glm::normalize(o + out(after.R)), kObserverLineAccent,
          -0.6 - b.widthOf("THETA = 45"), 0.2);
  namedMark(b, e, kObserverLineText, 0.03, "P", -1.0);
  b.finish(f);
  f.caption =
      "Looking up slowly: P on a circle about the origin in the XZ plane, facing P' (dim "
      "green); looking up by theta turns Out (green) about L, the tangent at P, which is Right "
      "(red).";
  return f;
}

// Figure 4, "Different views of the same plane": a line of sight from P0 to P1 fixes the plane
// normal to it at P1, but not how that plane is turned about the line: every roll has the same
// Out. World Up picks one (bright); a few of the others are dim.
FigureScene views(double aspect, const Given& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : lookAtCamera();
  f.camera = cam;
  const glm::dvec3 e = cam.eye, o = out(cam.R), u = up(cam.R), r = right(cam.R);
  const glm::dvec3 p1 = e + 1.6 * o;
  f.observer = observerOf(e + 0.9 * o + 0.1 * u, 1.0 * r + 0.45 * u - 0.35 * o,
                          fitted(1.35, aspect), f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);
  b.dashed(e, p1, kObserverLineOut | kDim);
  namedArrow(b, p1, p1 + 0.45 * o, kObserverLineOut, 0.05, "LOS", 0.3, -0.4);
  b.circle(p1, r, u, 0.75, kObserverLinePlane);
  for (int k = 1; k < 6; ++k) {
    const double a = k * kPi / 6;
    const glm::dvec3 uk = std::cos(a) * u + std::sin(a) * r, rk = std::cos(a) * r - std::sin(a) * u;
    b.arrow(p1, p1 + 0.55 * uk, kObserverLineUp | kDim, 0.04);
    b.line(p1, p1 + 0.55 * rk, kObserverLineRight | kDim);
  }
  b.arrow(p1, p1 + 0.6 * u, kObserverLineUp, 0.05);
  b.arrow(p1, p1 + 0.6 * r, kObserverLineRight, 0.05);
  b.labelCentred("UP FROM WORLD UP", p1 + 0.6 * u, kObserverLineUp, 0.5);
  namedMark(b, e, kObserverLineText, 0.03, "P0", -1.0);
  namedMark(b, p1, kObserverLineText, 0.03, "P1", -1.5);
  b.finish(f);
  f.caption =
      "Different views of the same plane: the line of sight P0 to P1 (green) is normal to the "
      "plane (blue) at P1, and every roll about it (dim Up and Right) has that Out; World Up "
      "picks one (bright).";
  return f;
}

// "Building a Rotation Matrix: Row 2" (Figures 6 and 7): Up = Up_w - (Up_w.Out) Out, for the
// article's camera after the pitch, drawn in the plane of Out and Up_w.
FigureScene upVector(double aspect, const Given& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : articleCamera();
  f.camera = cam;
  const glm::dvec3 e = cam.eye, o = out(cam.R), r = right(cam.R);
  const glm::dvec3 upW(0, 1, 0);
  const double d = glm::dot(upW, o);
  const glm::dvec3 upRaw = upW - d * o;
  // Looking along World Up (a given camera may) leaves no Up to draw: the look-at's fallback.
  const glm::dvec3 un = glm::length(upRaw) > 1e-9 ? glm::normalize(upRaw) : up(cam.R);
  f.observer = observerOf(e + glm::dvec3(0, 0.6, 0) + 0.2 * o, r - 0.15 * o, fitted(0.95, aspect),
                          f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);
  b.arrow(e, e + upW, kObserverLineText, 0.07);
  b.labelCentred("UP_W = (0,1,0)", e + upW, kObserverLineText, 0.4);
  namedArrow(b, e, e + 1.25 * o, kObserverLineOut, 0.07, "OUT", 0.3, -0.4);
  b.line(e, e + d * o, kObserverLineAccent);
  namedArrow(b, e, e + d * o, kObserverLineAccent, 0.05, "D OUT", 0.5, -0.9);
  const std::string formula = "D = UP_W.OUT = " + fixed2(d);
  b.labelCentred(formula, e + upW, kObserverLineAccent, 2.4);
  b.dashed(e + d * o, e + upW, kObserverLineAccent, 0.03);
  b.arrow(e, e + upRaw, kObserverLineUp | kDim, 0.05);
  b.arrow(e, e + un, kObserverLineUp, 0.07);
  b.label("UP", e + un, kObserverLineUp, -0.4 - b.widthOf("UP"), 0.2);
  b.label("UP_W - D OUT", e + 0.5 * upRaw, kObserverLineUp, -0.5 - b.widthOf("UP_W - D OUT"), -0.5);
  // The right angle between Up and Out.
  const double s = 0.09;
  b.line(e + s * o, e + s * (o + un), kObserverLineText | kDim);
  b.line(e + s * un, e + s * (o + un), kObserverLineText | kDim);
  namedMark(b, e, kObserverLineText, 0.03, "EYE", -1.0);
  b.finish(f);
  f.caption =
      "Up from World Up: subtract Up_w's shadow on Out, d Out (yellow), from Up_w (white); what "
      "is left (dim cyan) is perpendicular to Out; normalized, it is Up (cyan).";
  return f;
}

}  // namespace lookout::scene::fig
