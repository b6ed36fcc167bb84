// The worked example: Figure 10 (the eye, the target and Out from above) and Figure 11 (the
// verified point).
#include "math/move.h"
#include "scene/figure_families.h"
#include "scene/figure_parts.h"
#include "shared.h"

namespace lookout::scene::fig {

using namespace gpu;  // the kObserverLine* colours (shared.h)

namespace {
constexpr unsigned kDim = kObserverLineDim;
}

// Figure 10, the worked example from above: the XZ plane, the eye (-1,0,1), the target
// (-2,0,2), and Out = (-1/sqrt2, 0, 1/sqrt2) along the line of sight.
FigureScene example(double aspect, const Given& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : lookAtCamera();
  f.camera = cam;
  const glm::dvec3 e = cam.eye, o = out(cam.R);
  // From straight above: the look-at's fallback makes +Z up and +X right in the image.
  f.observer = observerOf(glm::dvec3(-1.0, 0, 1.15), glm::dvec3(0, 1, 0), fitted(1.75, aspect),
                          f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);
  for (int i = -3; i <= 1; ++i) b.line({i, 0, -0.2}, {i, 0, 2.5}, kObserverLineWorld | kDim);
  for (int z = 0; z <= 2; ++z) b.line({-3, 0, z}, {1, 0, z}, kObserverLineWorld | kDim);
  b.arrow({-3, 0, 0}, {1.1, 0, 0}, kObserverLineWorld, 0.06);
  b.label("X", {1.1, 0, 0}, kObserverLineText, 0.3, -0.5);
  b.arrow({0, 0, -0.2}, {0, 0, 2.5}, kObserverLineWorld, 0.06);
  b.label("Z", {0, 0, 2.5}, kObserverLineText, 0.3, -0.5);
  const glm::dvec3 target = e + glm::length(kTarget - kEye) * o;
  b.dashed(e, target, kObserverLineText | kDim);
  namedArrow(b, e, e + o, kObserverLineOut, 0.07, "OUT = (-0.71, 0, 0.71)", 0.5, -0.6);
  b.mark(e, kObserverLineText, 0.04);
  b.label(given ? "EYE" : "EYE (-1,0,1)", e, kObserverLineText, 0.4, -1.2);
  b.mark(target, kObserverLineText, 0.04);
  b.label(given ? "TARGET" : "TARGET (-2,0,2)", target, kObserverLineText, 0.4, 0.3);
  b.finish(f);
  f.caption =
      "The worked example from above: the XZ plane (X right, Z up the page), the eye, the "
      "target, and Out (green), the unit vector along the line of sight.";
  return f;
}

// Figure 11, "Verifying a point": after looking up 45 degrees from the eye, the point straight
// ahead at distance 2 is (-2, sqrt2, 2): sqrt2 along the ground, sqrt2 up, 2 along Out. (The
// article prints (2, sqrt2, 2), erratum 3.)
FigureScene verified(double aspect, const Given& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : articleCamera();
  f.camera = cam;
  const glm::dvec3 e = cam.eye, o = out(cam.R), r = right(cam.R);
  const glm::dvec3 p = e + 2.0 * o;
  const glm::dvec3 ground(p.x, e.y, p.z);
  f.observer = observerOf(0.5 * (e + p), r, fitted(1.35, aspect), f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);
  b.line(e - 0.3 * (ground - e), ground + 0.3 * (ground - e), kObserverLineWorld | kDim);
  b.dashed(e, ground, kObserverLineText | kDim);
  b.dashed(ground, p, kObserverLineText | kDim);
  b.labelCentred("1.41", 0.5 * (e + ground), kObserverLineText, -1.4);
  b.label("1.41", 0.5 * (ground + p), kObserverLineText, 0.4, -0.5);
  b.line(p, e, kObserverLineAccent);
  b.arrow(e, e + o, kObserverLineOut, 0.07);
  b.label("OUT", e + o, kObserverLineOut, -0.4 - b.widthOf("OUT"), 0.3);
  b.labelCentred("D = 2", 0.5 * (e + p) + 0.25 * up(cam.R), kObserverLineAccent, 0.3);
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
  b.finish(f);
  f.caption =
      "Verifying a point: looking up 45 degrees from the eye, the point 2 ahead is (-2, sqrt2, "
      "2), sqrt2 along the ground and sqrt2 up; Tr takes it to (0, 0, 2).";
  return f;
}

}  // namespace lookout::scene::fig
