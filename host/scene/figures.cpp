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
  b.dashed(cam.eye, kTarget, kObserverLineText | kDim);
  b.mark(kTarget, kObserverLineText);
  b.label("TARGET (-2,0,2)", kTarget, kObserverLineText, -0.5 * b.widthOf("TARGET (-2,0,2)"), 0.5);
  frame(b, cam.R, cam.eye, 1.0);
  b.label("RIGHT", cam.eye + right(cam.R), kObserverLineRight, 0.2, -0.2);
  b.label("UP", cam.eye + up(cam.R), kObserverLineUp, 0.3, 0.0);
  b.label("OUT", cam.eye + out(cam.R), kObserverLineOut, 0.3, -0.2);
  b.label("EYE (-1,0,1)", cam.eye, kObserverLineText, 0.3, -1.2);
  f.lines = b.take();
  f.caption =
      "The rows of R drawn at the eye: Right (red), Up (cyan), Out (green) toward the target; "
      "the world's X, Y, Z in white, the XZ plane's grid in grey. Left-handed: Right = Up x Out.";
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
    frame(b, cam.R, at, 1.0, kDim);
    frame(b, moved.R, at, 1.0);
    const glm::dvec3 before[3] = {right(cam.R), up(cam.R), out(cam.R)};
    const glm::dvec3 after[3] = {right(moved.R), up(moved.R), out(moved.R)};
    for (int row = 0; row < 3; ++row)
      if (glm::dot(before[row], after[row]) < 1 - 1e-9)
        b.arc(at, before[row], after[row], 0.7, kObserverLineAccent);
    b.label(moves[i].title, at - 0.9 * u, kObserverLineText, -0.5 * b.widthOf(moves[i].title),
            -1.2);
    b.label(moves[i].axis, at - 0.9 * u, kObserverLineText, -0.5 * b.widthOf(moves[i].axis), -2.6);
  }
  f.lines = b.take();
  f.caption =
      "Yaw, pitch and roll by +45 degrees from the camera of Figure 5: dim before, bright after "
      "(Right red, Up cyan, Out green); yellow arcs follow the two rows that turn, the axis row "
      "stays.";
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
  // shader classifies them): kept orange, behind dim blue.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> a(-1.0, 1.0);
  for (int i = 0; i < 1500; ++i) {
    const glm::dvec3 p = e + 2.2 * a(rng) * o + 1.6 * a(rng) * u + 1.6 * a(rng) * r;
    f.points.emplace_back(glm::vec3(p), 1.0f);
  }
  f.lines = b.take();
  f.caption =
      "Out.P as a distance: d is the length of P's shadow on the Out line (yellow). P in front "
      "(d > 0) is kept (orange), Q behind (d < 0) culled (violet); the points around are "
      "coloured by the cull itself, kept orange, behind dark blue. Plane: light blue.";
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
    const std::string text = "D = " + fixed2(s.d) + ", R = " + fixed2(s.radius);
    const std::string verdict = s.d > 0 ? "D > 0: KEPT" : kept ? "D > -R: KEPT" : "D < -R: CULLED";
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

}  // namespace

const std::vector<std::string>& figureNames() {
  static const std::vector<std::string> names = {"axes", "up", "rotations", "distance", "sphere"};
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
  else {
    std::string list;
    for (const std::string& n : figureNames()) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("expected one of " + list + ", got '" + name + "'");
  }
  f.name = name;
  return f;
}

}  // namespace lookout::scene
