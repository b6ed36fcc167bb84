// "An Optimization": Figures 8 and 9 as a distance, d = Out.P, and the objects' test with "a
// tolerance equal to the radius".
#include "math/move.h"
#include "scene/figure_families.h"
#include "scene/figure_parts.h"
#include "shared.h"

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace lookout::scene::fig {

using namespace gpu;  // the kObserverLine* colours (shared.h)

namespace {
constexpr unsigned kDim = kObserverLineDim;
}

// "An Optimization" (Figures 8 and 9) as a distance: d = Out.P, P the vector from the eye to the
// point. The plane through the eye spanned by Right and Up splits d > 0 (kept) from d < 0.
FigureScene distance(double aspect, const Given& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : articleCamera();
  f.camera = cam;
  const glm::dvec3 e = cam.eye, o = out(cam.R), u = up(cam.R), r = right(cam.R);
  // From the side (along Right), a little behind: the plane is almost edge-on.
  const glm::dvec3 view = glm::normalize(1.0 * r - 0.35 * o + 0.2 * u);
  f.observer = observerOf(e + 0.4 * o, view, fitted(2.3, aspect), f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);

  // The plane d = 0: a square about the eye, its diagonals.
  const double h = 1.7;
  const glm::dvec3 c[4] = {e + h * (r + u), e + h * (-r + u), e + h * (-r - u), e + h * (r - u)};
  square(b, c, kObserverLinePlane | kDim);
  b.labelCentred("OUT.P = 0", c[3], kObserverLinePlane, 0.6);
  b.dashed(e, e - 2.0 * o, kObserverLineOut | kDim);
  namedArrow(b, e, e + 2.6 * o, kObserverLineOut, 0.12, "OUT", 0.3, -1.3);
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
  const double half = fitted(2.3, aspect);
  const glm::dvec3 corner =
      e + 0.4 * o - 0.95 * half * aspect * right(f.observer.R) - 0.92 * half * up(f.observer.R);
  b.label("POINTS: KEPT", corner, kObserverLineKept, 0.0, 1.5);
  b.label("POINTS: BEHIND", corner, kObserverLinePlane, 0.0, 0.0);
  b.finish(f);
  f.caption =
      "Out.P as a distance: d is the length of P's shadow on the Out line (yellow). P in front "
      "(d > 0) is kept (orange), Q behind (d < 0) culled (violet); the points around are "
      "coloured by the cull itself, kept orange, behind blue (the legend). Plane: light blue.";
  return f;
}

// The objects' test ("a tolerance equal to the radius"): a sphere is kept iff d > -r. One in
// front, one straddling the plane (its centre behind, kept), one wholly behind (culled).
FigureScene sphere(double aspect, const Given& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : articleCamera();
  f.camera = cam;
  const glm::dvec3 e = cam.eye, o = out(cam.R), u = up(cam.R), r = right(cam.R);
  const glm::dvec3 view = glm::normalize(1.0 * r - 0.25 * o + 0.15 * u);
  f.observer = observerOf(e + 0.1 * o, view, fitted(2.7, aspect), f.fovYDegrees);
  // Labels a little smaller than the other figures': three blocks of three lines find room.
  FigureBuilder b(f.observer, f.fovYDegrees, 0.032);

  const double h = 2.0;
  const glm::dvec3 c[4] = {e + h * (r + u), e + h * (-r + u), e + h * (-r - u), e + h * (r - u)};
  square(b, c, kObserverLinePlane | kDim);
  b.arrow(e, e + 2.4 * o, kObserverLineOut);
  b.mark(e, kObserverLineText);

  const struct {
    double d, across, radius;
  } spheres[3] = {{1.4, 1.25, 0.5}, {-0.3, -1.25, 0.65}, {-1.55, 1.1, 0.5}};
  struct Named {
    glm::dvec3 centre;
    double radius;
    unsigned kind;
    std::string lines[3];
  };
  std::vector<Named> named;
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
    const std::string verdict = s.d > 0 ? "D > 0: KEPT" : kept ? "D > -r: KEPT" : "D < -r: CULLED";
    named.push_back(
        {centre, s.radius, kind, {"D = " + fixed2(s.d), "r = " + fixed2(s.radius), verdict}});
  }
  // The labels after every shape, each at the nearest spot about what it names where it crosses
  // no line (figure_layout.h; the figures test checks it).
  for (const Named& n : named) {
    double width = 0;
    for (const std::string& l : n.lines) width = std::max(width, b.widthOf(l));
    b.labelClear(n.lines, n.kind, b.spotsAround(n.centre, n.radius, width, b.blockHeight(3)),
                 aspect);
  }
  b.labelNear("OUT", e + 2.4 * o, kObserverLineOut, aspect);
  b.labelNear("EYE", e, kObserverLineText, aspect);
  b.labelNear("D = 0", c[0], kObserverLinePlane, aspect);
  b.finish(f);
  f.caption =
      "A sphere is kept unless its centre is more than its radius behind the plane: d > -r. Kept "
      "orange, culled violet; d (yellow) from the plane to the centre, r dashed.";
  return f;
}

}  // namespace lookout::scene::fig
