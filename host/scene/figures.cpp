#include "scene/figures.h"

#include "math/angles.h"
#include "math/move.h"
#include "scene/figure_builder.h"
#include "shared.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <stdexcept>

namespace lookout::scene {

namespace {

using namespace gpu;  // the kObserverLine* colours (shared.h)

// The article's example ("An Example"): standing at (-1,0,1), facing (-2,0,2), then looking up
// 45 degrees.
const glm::dvec3 kEye{-1, 0, 1}, kTarget{-2, 0, 2};

Camera lookAtCamera() {
  return makeCamera(kEye, kTarget);
}
Camera articleCamera() {
  Camera c = lookAtCamera();
  applyMove(c, moveFrom(Move::Pitch, 45));
  return c;
}

constexpr unsigned kDim = kObserverLineDim;

std::string fixed2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// An observer looking at `centre` from `direction` (from the centre toward the observer), far
// enough that a sphere of `radius` about the centre fills the view's height.
Camera observerOf(const glm::dvec3& centre, const glm::dvec3& direction, double radius,
                  double fovYDegrees) {
  const double distance = radius / std::tan(fovYDegrees * kPi / 360.0);
  return makeCamera(centre + distance * glm::normalize(direction), centre);
}

// The Right, Up and Out arrows of R at `at`, `length` long; `kindBits` added to each colour.
void frame(FigureBuilder& b, const glm::dmat4& R, const glm::dvec3& at, double length,
           unsigned kindBits = 0) {
  b.arrow(at, at + length * right(R), kObserverLineRight | kindBits);
  b.arrow(at, at + length * up(R), kObserverLineUp | kindBits);
  b.arrow(at, at + length * out(R), kObserverLineOut | kindBits);
}

// Figures 1, 2 and 5: the world's axes (left-handed: X right, Y up, Z away from the viewer), the
// camera at the eye and the three rows of R drawn from it, Out toward the target.
FigureScene axes(double aspect, const std::optional<Camera>& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : lookAtCamera();
  f.camera = cam;
  const glm::dvec3 centre(-0.75, 0.45, 1.0);
  f.observer = observerOf(centre, glm::dvec3(-0.35, 0.8, -1.2), 1.6 / std::min(1.0, aspect / 1.6),
                          f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);
  for (int i = -3; i <= 1; ++i) b.line({i, 0, -0.5}, {i, 0, 2.5}, kObserverLineWorld | kDim);
  for (double z = -0.5; z <= 2.5; z += 1) b.line({-3, 0, z}, {1, 0, z}, kObserverLineWorld | kDim);
  const char* names[3] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) {
    glm::dvec3 tip(0.0);
    tip[i] = 1.2;
    b.arrow(glm::dvec3(0.0), tip, kObserverLineWorld, 0.08);
    b.label(names[i], tip, kObserverLineText, 0.2, 0.1);
  }
  b.label("(0,0,0)", glm::dvec3(0.0), kObserverLineText | kDim, 0.2, -1.3);
  // A given camera's target is not known here: a point as far along its Out.
  const glm::dvec3 target = given ? cam.eye + glm::length(kTarget - kEye) * out(cam.R) : kTarget;
  const std::string targetText = given ? "TARGET" : "TARGET (-2,0,2)";
  b.dashed(cam.eye, target, kObserverLineText | kDim);
  b.mark(target, kObserverLineText);
  b.label(targetText, target, kObserverLineText, -0.5 * b.widthOf(targetText), 0.5);
  frame(b, cam.R, cam.eye, 1.0);
  b.label("RIGHT", cam.eye + right(cam.R), kObserverLineRight, 0.2, -0.2);
  b.label("UP", cam.eye + up(cam.R), kObserverLineUp, 0.3, 0.0);
  b.label("OUT", cam.eye + out(cam.R), kObserverLineOut, 0.3, -0.2);
  b.label(given ? "EYE" : "EYE (-1,0,1)", cam.eye, kObserverLineText, 0.3, -1.2);
  // Figure 1: Out's projections on the world's axes are row 3, R31 R32 R33 (yellow, from the
  // eye along X, then Z; R32 is 0 before the pitch).
  const glm::dvec3 o = out(cam.R);
  const glm::dvec3 px = cam.eye + glm::dvec3(o.x, 0, 0), pxy = px + glm::dvec3(0, o.y, 0);
  b.line(cam.eye, px, kObserverLineAccent);
  b.line(px, pxy, kObserverLineAccent);
  b.line(pxy, pxy + glm::dvec3(0, 0, o.z), kObserverLineAccent);
  b.label("R31", 0.5 * (cam.eye + px), kObserverLineAccent, -0.5 * b.widthOf("R31"), -1.3);
  b.label("R33", pxy + glm::dvec3(0, 0, 0.5 * o.z), kObserverLineAccent, -0.4 - b.widthOf("R33"),
          -0.4);
  // Figure 5: the circle about the origin through the eye in the plane perpendicular to World
  // Up, and its tangent at the eye, which is Right.
  const double radius = glm::length(glm::dvec3(cam.eye.x, 0, cam.eye.z));
  if (radius > 1e-9)
    b.circle({0, cam.eye.y, 0}, {1, 0, 0}, {0, 0, 1}, radius, kObserverLineText | kDim);
  b.dashed(cam.eye - 1.6 * right(cam.R), cam.eye + 1.6 * right(cam.R), kObserverLineRight | kDim);
  f.lines = b.take();
  f.caption =
      "The rows of R drawn at the eye: Right (red), Up (cyan), Out (green) toward the target; "
      "Out's projections R31 and R33 on X and Z (yellow); the circle through the eye about the "
      "origin and its tangent, Right (dim); the world's X, Y, Z in white. Left-handed: "
      "Right = Up x Out.";
  return f;
}

// "Relative Rotation": yaw about Up, pitch about Right, roll about Out, each by 45 degrees from
// the camera of Figure 5 (R before the pitch), drawn with lookout's applyMove. The frame before
// the move is dim, after it bright; yellow arcs follow the two rows that turn.
FigureScene rotations(double aspect, const std::optional<Camera>& given) {
  FigureScene f;
  f.fovYDegrees = 18;
  const Camera cam = given ? *given : lookAtCamera();
  f.camera = cam;
  const glm::dvec3 o = out(cam.R), u = up(cam.R), r = right(cam.R);
  // Seen from behind the camera, above and to its right: Out points into the picture, Right to
  // the right, Up up.
  const glm::dvec3 view = glm::normalize(-1.0 * o + 0.55 * u + 0.75 * r);
  const double spacing = 2.4;
  f.observer =
      observerOf(glm::dvec3(0, 0.2, 0), view, 1.7 * spacing / std::max(aspect, 1.0), f.fovYDegrees);
  const glm::dvec3 across = right(f.observer.R);
  FigureBuilder b(f.observer, f.fovYDegrees);
  const struct {
    Move::Kind kind;
    const char *title, *axis;
  } moves[3] = {{Move::Yaw, "YAW +45", "ABOUT UP"},
                {Move::Pitch, "PITCH +45", "ABOUT RIGHT"},
                {Move::Roll, "ROLL +45", "ABOUT OUT"}};
  for (int i = 0; i < 3; ++i) {
    const glm::dvec3 at = (i - 1) * spacing * across;
    Camera moved = cam;
    moved.eye = at;
    applyMove(moved, moveFrom(moves[i].kind, 45));
    const glm::dvec3 before[3] = {right(cam.R), up(cam.R), out(cam.R)};
    const glm::dvec3 after[3] = {right(moved.R), up(moved.R), out(moved.R)};
    const unsigned colours[3] = {kObserverLineRight, kObserverLineUp, kObserverLineOut};
    const char* names[3] = {"RIGHT", "UP", "OUT"};
    // Before: dashed and dim; after: solid arrows, each named at its tip.
    for (int row = 0; row < 3; ++row) {
      b.dashed(at, at + before[row], colours[row] | kDim, 0.06);
      b.arrow(at, at + after[row], colours[row]);
      b.label(names[row], at + 1.08 * after[row], colours[row], row == 1 ? -0.5 : 0.2,
              row == 1 ? 0.3 : -0.5);
      if (glm::dot(before[row], after[row]) < 1 - 1e-9)
        b.arc(at, before[row], after[row], 0.7, kObserverLineAccent);
    }
    b.label(moves[i].title, at - 0.9 * u, kObserverLineText, -0.5 * b.widthOf(moves[i].title),
            -1.2);
    b.label(moves[i].axis, at - 0.9 * u, kObserverLineText, -0.5 * b.widthOf(moves[i].axis), -2.6);
  }
  // The world's axes, for reference: the turns are about the camera's own axes, not these.
  const glm::dvec3 world = -1.55 * spacing * across - 0.6 * u;
  const char* axisNames[3] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) {
    glm::dvec3 tip(0.0);
    tip[i] = 0.6;
    b.arrow(world, world + tip, kObserverLineWorld, 0.06);
    b.label(axisNames[i], world + tip, kObserverLineWorld, 0.2, 0.1);
  }
  b.label("WORLD", world - 0.4 * u, kObserverLineWorld, -0.5 * b.widthOf("WORLD"), -1.2);
  f.lines = b.take();
  f.caption =
      "Yaw, pitch and roll by +45 degrees from the camera of Figure 5: dashed before, arrows "
      "after (Right red, Up cyan, Out green); yellow arcs follow the two rows that turn, the axis "
      "row stays; the world's axes (grey) for reference.";
  return f;
}

// "An Optimization" (Figures 8 and 9) as a distance: d = Out.P, P the vector from the eye to the
// point. The plane through the eye spanned by Right and Up splits d > 0 (kept) from d < 0.
FigureScene distance(double aspect, const std::optional<Camera>& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : articleCamera();
  f.camera = cam;
  const glm::dvec3 e = cam.eye, o = out(cam.R), u = up(cam.R), r = right(cam.R);
  // From the side (along Right), a little behind: the plane is almost edge-on.
  const glm::dvec3 view = glm::normalize(1.0 * r - 0.35 * o + 0.2 * u);
  f.observer = observerOf(e + 0.4 * o, view, 2.3 / std::min(1.0, aspect / 1.6), f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);

  // The plane d = 0: a square about the eye, its diagonals.
  const double h = 1.7;
  const glm::dvec3 c[4] = {e + h * (r + u), e + h * (-r + u), e + h * (-r - u), e + h * (r - u)};
  for (int i = 0; i < 4; ++i) b.line(c[i], c[(i + 1) % 4], kObserverLinePlane | kDim);
  b.label("OUT.P = 0", c[3], kObserverLinePlane, -0.5 * b.widthOf("OUT.P = 0"), 0.6);
  b.dashed(e, e - 2.0 * o, kObserverLineOut | kDim);
  b.arrow(e, e + 2.6 * o, kObserverLineOut);
  b.label("OUT", e + 2.6 * o, kObserverLineOut, 0.3, -1.3);
  b.label("EYE", e, kObserverLineText, -0.4 - b.widthOf("EYE"), -1.0);

  // P in front, Q behind: each point, its vector from the eye, the foot of its perpendicular
  // on the Out line, and d.
  const struct {
    glm::dvec3 p;
    const char* name;
  } points[2] = {{e + 1.5 * o + 1.1 * u - 0.3 * r, "P"}, {e - 1.2 * o - 0.9 * u + 0.2 * r, "Q"}};
  for (const auto& q : points) {
    const double d = signedDistance(q.p, e, o);
    const unsigned kind = d > 0 ? kObserverLineKept : kObserverLineCulled;
    const glm::dvec3 foot = e + d * o;
    b.arrow(e, q.p, kind, 0.1);
    b.dashed(q.p, foot, kObserverLineAccent);
    b.line(e, foot, kObserverLineAccent);
    b.mark(q.p, kind);
    const std::string text = std::string(q.name) + ": OUT." + q.name + " = " + fixed2(d);
    const std::string verdict = d > 0 ? "> 0: KEPT" : "< 0: CULLED";
    b.label(text, q.p, kind, 0.5, d > 0 ? 1.6 : -0.6);
    b.label(verdict, q.p, kind, 0.5, d > 0 ? 0.3 : -2.0);
    b.label("D", 0.5 * (e + foot), kObserverLineAccent, 0.3, -1.2);
  }

  // Points around the eye, coloured by the real cull of the article's camera (the observer's
  // shader classifies them): kept orange, behind blue.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> a(-1.0, 1.0);
  for (int i = 0; i < 1500; ++i) {
    const glm::dvec3 p = e + 2.2 * a(rng) * o + 1.6 * a(rng) * u + 1.6 * a(rng) * r;
    f.points.emplace_back(glm::vec3(p), 1.0f);
  }
  // The legend, in the picture's bottom left corner (on the plane through the figure's centre that
  // faces the observer).
  const double half = 2.3 / std::min(1.0, aspect / 1.6);
  const glm::dvec3 corner =
      e + 0.4 * o - 0.95 * half * aspect * right(f.observer.R) - 0.92 * half * up(f.observer.R);
  b.label("POINTS: KEPT", corner, kObserverLineKept, 0.0, 1.5);
  b.label("POINTS: BEHIND", corner, kObserverLinePlane, 0.0, 0.0);
  f.lines = b.take();
  f.caption =
      "Out.P as a distance: d is the length of P's shadow on the Out line (yellow). P in front "
      "(d > 0) is kept (orange), Q behind (d < 0) culled (violet); the points around are "
      "coloured by the cull itself, kept orange, behind blue (the legend). Plane: light blue.";
  return f;
}

// The objects' test ("a tolerance equal to the radius"): a sphere is kept iff d > -r. One in
// front, one straddling the plane (its centre behind, kept), one wholly behind (culled).
FigureScene sphere(double aspect, const std::optional<Camera>& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : articleCamera();
  f.camera = cam;
  const glm::dvec3 e = cam.eye, o = out(cam.R), u = up(cam.R), r = right(cam.R);
  const glm::dvec3 view = glm::normalize(1.0 * r - 0.25 * o + 0.15 * u);
  f.observer = observerOf(e + 0.1 * o, view, 2.4 / std::min(1.0, aspect / 1.6), f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);

  const double h = 2.0;
  const glm::dvec3 c[4] = {e + h * (r + u), e + h * (-r + u), e + h * (-r - u), e + h * (r - u)};
  for (int i = 0; i < 4; ++i) b.line(c[i], c[(i + 1) % 4], kObserverLinePlane | kDim);
  b.label("D = 0", c[0], kObserverLinePlane, 0.2, -0.2);
  b.arrow(e, e + 2.4 * o, kObserverLineOut);
  b.label("OUT", e + 2.4 * o, kObserverLineOut, 0.3, -0.4);
  b.mark(e, kObserverLineText);
  b.label("EYE", e, kObserverLineText, -0.4 - b.widthOf("EYE"), -1.0);

  const struct {
    double d, across, radius;
  } spheres[3] = {{1.4, 1.25, 0.5}, {-0.3, -1.25, 0.65}, {-1.55, 1.1, 0.5}};
  for (const auto& s : spheres) {
    const glm::dvec3 centre = e + s.d * o + s.across * u;
    const bool kept = sphereInFront(centre, s.radius, e, o);
    const unsigned kind = kept ? kObserverLineKept : kObserverLineCulled;
    b.outline(centre, s.radius, kind);
    b.mark(centre, kind, 0.05);
    // d: from the plane to the centre, along Out; r: from the centre toward the plane.
    const glm::dvec3 onPlane = centre - s.d * o;
    b.line(onPlane, centre, kObserverLineAccent);
    b.dashed(centre, centre + (s.d > 0 ? -1.0 : 1.0) * s.radius * o, kObserverLineText, 0.04);
    const std::string text = "D = " + fixed2(s.d) + ", r = " + fixed2(s.radius);
    const std::string verdict = s.d > 0 ? "D > 0: KEPT" : kept ? "D > -r: KEPT" : "D < -r: CULLED";
    const glm::dvec3 below = centre - (s.radius + 0.05) * u;
    b.label(text, below, kind, -0.5 * b.widthOf(text), -1.3);
    b.label(verdict, below, kind, -0.5 * b.widthOf(verdict), -2.6);
  }
  f.lines = b.take();
  f.caption =
      "A sphere is kept unless its centre is more than its radius behind the plane: d > -r. Kept "
      "orange, culled violet; d (yellow) from the plane to the centre, r dashed.";
  return f;
}

// "Building a Rotation Matrix: Row 2" (Figures 6 and 7): Up = Up_w - (Up_w.Out) Out, for the
// article's camera after the pitch, drawn in the plane of Out and Up_w.
FigureScene upVector(double aspect, const std::optional<Camera>& given) {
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
  f.observer = observerOf(e + glm::dvec3(0, 0.6, 0) + 0.2 * o, r - 0.15 * o,
                          0.95 / std::min(1.0, aspect / 1.6), f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);
  b.arrow(e, e + upW, kObserverLineText, 0.07);
  b.label("UP_W = (0,1,0)", e + upW, kObserverLineText, -0.5 * b.widthOf("UP_W = (0,1,0)"), 0.4);
  b.arrow(e, e + 1.25 * o, kObserverLineOut, 0.07);
  b.label("OUT", e + 1.25 * o, kObserverLineOut, 0.3, -0.4);
  b.line(e, e + d * o, kObserverLineAccent);
  b.arrow(e, e + d * o, kObserverLineAccent, 0.05);
  b.label("D OUT", e + d * o, kObserverLineAccent, 0.5, -0.9);
  const std::string formula = "D = UP_W.OUT = " + fixed2(d);
  b.label(formula, e + upW, kObserverLineAccent, -0.5 * b.widthOf(formula), 2.4);
  b.dashed(e + d * o, e + upW, kObserverLineAccent, 0.03);
  b.arrow(e, e + upRaw, kObserverLineUp | kDim, 0.05);
  b.arrow(e, e + un, kObserverLineUp, 0.07);
  b.label("UP", e + un, kObserverLineUp, -0.4 - b.widthOf("UP"), 0.2);
  b.label("UP_W - D OUT", e + 0.5 * upRaw, kObserverLineUp, -0.5 - b.widthOf("UP_W - D OUT"), -0.5);
  // The right angle between Up and Out.
  const double s = 0.09;
  b.line(e + s * o, e + s * (o + un), kObserverLineText | kDim);
  b.line(e + s * un, e + s * (o + un), kObserverLineText | kDim);
  b.mark(e, kObserverLineText, 0.03);
  b.label("EYE", e, kObserverLineText, -0.4 - b.widthOf("EYE"), -1.0);
  f.lines = b.take();
  f.caption =
      "Up from World Up: subtract Up_w's shadow on Out, d Out (yellow), from Up_w (white); what "
      "is left (dim cyan) is perpendicular to Out; normalized, it is Up (cyan).";
  return f;
}

// Figure 3, "Looking up slowly": the eye P on a circle about the origin in the XZ plane, facing
// P' away from the centre; looking up by theta turns Out about L, the circle's tangent at P,
// which is Right (Figure 5: "Right is parallel to the tangent of the circle at point P").
FigureScene lookUp(double aspect, const std::optional<Camera>& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera before = given ? *given : lookAtCamera();
  Camera after = before;
  applyMove(after, moveFrom(Move::Pitch, 45));
  f.camera = after;
  const glm::dvec3 e = before.eye, o = out(before.R), r = right(before.R);
  const double radius = glm::length(glm::dvec3(e.x, 0, e.z));
  f.observer = observerOf(glm::dvec3(-0.55, 0.3, 0.55), glm::dvec3(1.1, 0.9, -0.25),
                          1.95 / std::min(1.0, aspect / 1.6), f.fovYDegrees);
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
  b.arrow(e, e + 0.9 * out(after.R), kObserverLineOut, 0.07);
  b.label("OUT AFTER", e + 0.9 * out(after.R), kObserverLineOut, 0.3, 0.0);
  b.arc(e, o, out(after.R), 0.45, kObserverLineAccent);
  b.label("THETA = 45", e + 0.45 * glm::normalize(o + out(after.R)), kObserverLineAccent,
          -0.6 - b.widthOf("THETA = 45"), 0.2);
  b.mark(e, kObserverLineText, 0.03);
  b.label("P", e, kObserverLineText, -0.4 - b.widthOf("P"), -1.0);
  f.lines = b.take();
  f.caption =
      "Looking up slowly: P on a circle about the origin in the XZ plane, facing P' (dim "
      "green); looking up by theta turns Out (green) about L, the tangent at P, which is Right "
      "(red).";
  return f;
}

// Figure 4, "Different views of the same plane": a line of sight from P0 to P1 fixes the plane
// normal to it at P1, but not how that plane is turned about the line: every roll has the same
// Out. World Up picks one (bright); a few of the others are dim.
FigureScene views(double aspect, const std::optional<Camera>& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : lookAtCamera();
  f.camera = cam;
  const glm::dvec3 e = cam.eye, o = out(cam.R), u = up(cam.R), r = right(cam.R);
  const glm::dvec3 p1 = e + 1.6 * o;
  f.observer = observerOf(e + 0.9 * o + 0.1 * u, 1.0 * r + 0.45 * u - 0.35 * o,
                          1.35 / std::min(1.0, aspect / 1.6), f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);
  b.dashed(e, p1, kObserverLineOut | kDim);
  b.arrow(p1, p1 + 0.45 * o, kObserverLineOut, 0.05);
  b.label("LOS", p1 + 0.45 * o, kObserverLineOut, 0.3, -0.4);
  b.circle(p1, r, u, 0.75, kObserverLinePlane);
  for (int k = 1; k < 6; ++k) {
    const double a = k * kPi / 6;
    const glm::dvec3 uk = std::cos(a) * u + std::sin(a) * r, rk = std::cos(a) * r - std::sin(a) * u;
    b.arrow(p1, p1 + 0.55 * uk, kObserverLineUp | kDim, 0.04);
    b.line(p1, p1 + 0.55 * rk, kObserverLineRight | kDim);
  }
  b.arrow(p1, p1 + 0.6 * u, kObserverLineUp, 0.05);
  b.arrow(p1, p1 + 0.6 * r, kObserverLineRight, 0.05);
  b.label("UP FROM WORLD UP", p1 + 0.6 * u, kObserverLineUp, -0.5 * b.widthOf("UP FROM WORLD UP"),
          0.5);
  b.mark(e, kObserverLineText, 0.03);
  b.label("P0", e, kObserverLineText, -0.4 - b.widthOf("P0"), -1.0);
  b.mark(p1, kObserverLineText, 0.03);
  b.label("P1", p1, kObserverLineText, -0.4 - b.widthOf("P1"), -1.5);
  f.lines = b.take();
  f.caption =
      "Different views of the same plane: the line of sight P0 to P1 (green) is normal to the "
      "plane (blue) at P1, and every roll about it (dim Up and Right) has that Out; World Up "
      "picks one (bright).";
  return f;
}

// Figure 10, the worked example from above: the XZ plane, the eye (-1,0,1), the target
// (-2,0,2), and Out = (-1/sqrt2, 0, 1/sqrt2) along the line of sight.
FigureScene example(double aspect, const std::optional<Camera>& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : lookAtCamera();
  f.camera = cam;
  const glm::dvec3 e = cam.eye, o = out(cam.R);
  // From straight above: the look-at's fallback makes +Z up and +X right in the image.
  f.observer = observerOf(glm::dvec3(-1.0, 0, 1.15), glm::dvec3(0, 1, 0),
                          1.75 / std::min(1.0, aspect / 1.6), f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);
  for (int i = -3; i <= 1; ++i) b.line({i, 0, -0.2}, {i, 0, 2.5}, kObserverLineWorld | kDim);
  for (int z = 0; z <= 2; ++z) b.line({-3, 0, z}, {1, 0, z}, kObserverLineWorld | kDim);
  b.arrow({-3, 0, 0}, {1.1, 0, 0}, kObserverLineWorld, 0.06);
  b.label("X", {1.1, 0, 0}, kObserverLineText, 0.3, -0.5);
  b.arrow({0, 0, -0.2}, {0, 0, 2.5}, kObserverLineWorld, 0.06);
  b.label("Z", {0, 0, 2.5}, kObserverLineText, 0.3, -0.5);
  const glm::dvec3 target = e + glm::length(kTarget - kEye) * o;
  b.dashed(e, target, kObserverLineText | kDim);
  b.arrow(e, e + o, kObserverLineOut, 0.07);
  b.label("OUT = (-0.71, 0, 0.71)", e + o, kObserverLineOut, 0.5, -0.6);
  b.mark(e, kObserverLineText, 0.04);
  b.label(given ? "EYE" : "EYE (-1,0,1)", e, kObserverLineText, 0.4, -1.2);
  b.mark(target, kObserverLineText, 0.04);
  b.label(given ? "TARGET" : "TARGET (-2,0,2)", target, kObserverLineText, 0.4, 0.3);
  f.lines = b.take();
  f.caption =
      "The worked example from above: the XZ plane (X right, Z up the page), the eye, the "
      "target, and Out (green), the unit vector along the line of sight.";
  return f;
}

// Figure 11, "Verifying a point": after looking up 45 degrees from the eye, the point straight
// ahead at distance 2 is (-2, sqrt2, 2): sqrt2 along the ground, sqrt2 up, 2 along Out. (The
// article prints (2, sqrt2, 2), erratum 3.)
FigureScene verified(double aspect, const std::optional<Camera>& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : articleCamera();
  f.camera = cam;
  const glm::dvec3 e = cam.eye, o = out(cam.R), r = right(cam.R);
  const glm::dvec3 p = e + 2.0 * o;
  const glm::dvec3 ground(p.x, e.y, p.z);
  f.observer = observerOf(0.5 * (e + p), r, 1.35 / std::min(1.0, aspect / 1.6), f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);
  b.line(e - 0.3 * (ground - e), ground + 0.3 * (ground - e), kObserverLineWorld | kDim);
  b.dashed(e, ground, kObserverLineText | kDim);
  b.dashed(ground, p, kObserverLineText | kDim);
  b.label("1.41", 0.5 * (e + ground), kObserverLineText, -0.5 * b.widthOf("1.41"), -1.4);
  b.label("1.41", 0.5 * (ground + p), kObserverLineText, 0.4, -0.5);
  b.line(p, e, kObserverLineAccent);
  b.arrow(e, e + o, kObserverLineOut, 0.07);
  b.label("OUT", e + o, kObserverLineOut, -0.4 - b.widthOf("OUT"), 0.3);
  b.label("D = 2", 0.5 * (e + p) + 0.25 * up(cam.R), kObserverLineAccent, -0.5 * b.widthOf("D = 2"),
          0.3);
  if (glm::length(ground - e) > 1e-9)
    b.arc(e, glm::normalize(ground - e), o, 0.5, kObserverLineAccent);
  b.label("45", e + 0.5 * glm::normalize(glm::normalize(ground - e) + o), kObserverLineAccent, 0.4,
          -0.6);
  b.mark(e, kObserverLineText, 0.04);
  b.label(given ? "EYE" : "EYE (-1,0,1)", e, kObserverLineText, -0.4 - b.widthOf("EYE (-1,0,1)"),
          -1.2);
  b.mark(p, kObserverLineKept, 0.05);
  b.label(given ? "P" : "P (-2,1.41,2)", p, kObserverLineKept, 0.4, 0.2);
  b.label("VIEW (0,0,2)", p, kObserverLineKept, 0.4, -1.1);
  f.lines = b.take();
  f.caption =
      "Verifying a point: looking up 45 degrees from the eye, the point 2 ahead is (-2, sqrt2, "
      "2), sqrt2 along the ground and sqrt2 up; Tr takes it to (0, 0, 2).";
  return f;
}

// Section 7 of the walkthrough: a frame's buffers, from the points to the PNG, as boxes and
// arrows in a plane facing the observer. Not an article figure and not geometry: makeFigure
// refuses a camera for it.
FigureScene buffers(double aspect, const std::optional<Camera>&) {
  FigureScene f;
  f.fovYDegrees = 30;
  f.camera = articleCamera();
  const double radius = 4.0 / std::min(1.0, aspect / 2.0);
  f.observer = observerOf(glm::dvec3(0, 0, 0), glm::dvec3(0, 0, -1), radius, f.fovYDegrees);
  constexpr double kLabel = 0.028;  // of the image's height: small, to leave room for arrows
  FigureBuilder b(f.observer, f.fovYDegrees, kLabel);
  const double lh = 2 * radius * kLabel;  // one label height at the plane, in world units
  struct Box {
    double x, y;  // centre
    const char* text;
    unsigned kind;
    double w = 0, h = 0;
  };
  Box boxes[] = {{-4.6, 2.9, "POINTS (VEC4)", kObserverLineText},
                 {-4.6, 0.7, "CULL (SECTION 6)", kObserverLineOut},
                 {2.2, 2.9, "SURVIVORS AND HOLES", kObserverLineKept},
                 {2.2, 0.7, "DRAWCMD PER SEGMENT", kObserverLineAccent},
                 {-3.0, -1.6, "DRAW INDIRECT", kObserverLineRight},
                 {3.4, -1.6, "COMPUTE RASTER", kObserverLineUp},
                 {0.2, -3.6, "COLOUR + DEPTH", kObserverLineText},
                 {5.2, -3.6, "PNG", kObserverLineText}};
  for (Box& x : boxes) {
    x.w = (b.widthOf(x.text) + 1.0) * lh;
    x.h = 2.2 * lh;
    const glm::dvec3 c(x.x, x.y, 0), dx(0.5 * x.w, 0, 0), dy(0, 0.5 * x.h, 0);
    b.line(c - dx - dy, c + dx - dy, x.kind);
    b.line(c + dx - dy, c + dx + dy, x.kind);
    b.line(c + dx + dy, c - dx + dy, x.kind);
    b.line(c - dx + dy, c - dx - dy, x.kind);
    b.label(x.text, c, x.kind, -0.5 * b.widthOf(x.text), -0.5);
  }
  // From the edge of one box to the edge of another, along the line between their centres.
  const auto link = [&](int from, int to, unsigned kind) {
    const Box &a = boxes[from], &z = boxes[to];
    const glm::dvec3 p(a.x, a.y, 0), q(z.x, z.y, 0), d = glm::normalize(q - p);
    const auto exitAt = [&](const Box& x, const glm::dvec3& dir) {
      const double tx = std::abs(dir.x) > 1e-9 ? 0.5 * x.w / std::abs(dir.x) : 1e9;
      const double ty = std::abs(dir.y) > 1e-9 ? 0.5 * x.h / std::abs(dir.y) : 1e9;
      return std::min(tx, ty) + 0.1;
    };
    b.arrow(p + exitAt(a, d) * d, q - exitAt(z, -d) * d, kind, 0.12);
  };
  link(0, 1, kObserverLineText);
  link(1, 2, kObserverLineKept);
  link(1, 3, kObserverLineAccent);
  link(3, 4, kObserverLineRight);
  link(3, 5, kObserverLineUp);
  link(2, 4, kObserverLineKept | kDim);
  link(2, 5, kObserverLineKept | kDim);
  link(4, 6, kObserverLineRight);
  link(5, 6, kObserverLineUp);
  link(6, 7, kObserverLineText);
  b.label("--RASTER PIPELINE", glm::dvec3(-3.0, -1.6 - 1.1 * lh, 0), kObserverLineRight,
          -0.5 * b.widthOf("--RASTER PIPELINE"), -1.3);
  b.label("THE DEFAULT ON LAVAPIPE", glm::dvec3(3.4, -1.6 - 1.1 * lh, 0), kObserverLineUp,
          -0.5 * b.widthOf("THE DEFAULT ON LAVAPIPE"), -1.3);
  f.lines = b.take();
  f.caption =
      "A frame's buffers: the cull reads the points and writes each segment's survivors (holes "
      "after them) and its DrawCmd; the indirect draw or the compute raster reads the DrawCmds "
      "and the survivors into one colour and depth image, copied out as the PNG.";
  return f;
}

}  // namespace

const std::vector<std::string>& figureNames() {
  static const std::vector<std::string> names = {"axes",      "look-up",  "views",  "up",
                                                 "rotations", "distance", "sphere", "example",
                                                 "verified",  "buffers"};
  return names;
}

FigureScene makeFigure(const std::string& name, double aspect,
                       const std::optional<Camera>& camera) {
  FigureScene f;
  if (name == "axes")
    f = axes(aspect, camera);
  else if (name == "up")
    f = upVector(aspect, camera);
  else if (name == "rotations")
    f = rotations(aspect, camera);
  else if (name == "distance")
    f = distance(aspect, camera);
  else if (name == "sphere")
    f = sphere(aspect, camera);
  else if (name == "look-up")
    f = lookUp(aspect, camera);
  else if (name == "views")
    f = views(aspect, camera);
  else if (name == "example")
    f = example(aspect, camera);
  else if (name == "verified")
    f = verified(aspect, camera);
  else if (name == "buffers") {
    if (camera)
      throw std::invalid_argument(
          "buffers is a diagram of a frame, not geometry: it takes no "
          "camera option");
    f = buffers(aspect, camera);
  } else {
    std::string list;
    for (const std::string& n : figureNames()) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("expected one of " + list + ", got '" + name + "'");
  }
  f.name = name;
  return f;
}

}  // namespace lookout::scene
