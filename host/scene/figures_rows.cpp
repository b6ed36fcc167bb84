// R's rows drawn at the eye: Figures 1 and 2 (the rows and Out's projections on the world's
// axes) and Figure 5 (the new axes: Right along the tangent of the circle about the origin).
#include "math/move.h"
#include "scene/figure_families.h"
#include "scene/figure_parts.h"
#include "shared.h"

namespace lookout::scene::fig {

using namespace gpu;  // the kObserverLine* colours (shared.h)

namespace {
constexpr unsigned kDim = kObserverLineDim;
}

// Figures 1 and 2: the world's axes (left-handed: X right, Y up, Z away from the viewer), the
// camera at the eye and the three rows of R drawn from it, Out toward the target.
FigureScene axes(double aspect, const Given& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : lookAtCamera();
  f.camera = cam;
  const glm::dvec3 centre(-0.75, 0.45, 1.0);
  f.observer = observerOf(centre, glm::dvec3(-0.35, 0.8, -1.2), fitted(1.6, aspect), f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);
  for (int i = -3; i <= 1; ++i) b.line({i, 0, -0.5}, {i, 0, 2.5}, kObserverLineWorld | kDim);
  for (double z = -0.5; z <= 2.5; z += 1) b.line({-3, 0, z}, {1, 0, z}, kObserverLineWorld | kDim);
  worldAxes(b, glm::dvec3(0.0), 1.2, 0.08, kObserverLineText);
  b.label("(0,0,0)", glm::dvec3(0.0), kObserverLineText | kDim, 0.2, -1.3);
  // A given camera's target is not known here: a point as far along its Out.
  const glm::dvec3 target = given ? cam.eye + glm::length(kTarget - kEye) * out(cam.R) : kTarget;
  const std::string targetText = given ? "TARGET" : "TARGET (-2,0,2)";
  b.dashed(cam.eye, target, kObserverLineText | kDim);
  b.mark(target, kObserverLineText);
  b.labelCentred(targetText, target, kObserverLineText, 0.5);
  rowArrows(b, cam.R, cam.eye, 1.0);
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
  b.labelCentred("R31", 0.5 * (cam.eye + px), kObserverLineAccent, -1.3);
  b.label("R33", pxy + glm::dvec3(0, 0, 0.5 * o.z), kObserverLineAccent, -0.4 - b.widthOf("R33"),
          -0.4);
  b.finish(f);
  f.caption =
      "The rows of R drawn at the eye: Right (red), Up (cyan), Out (green) toward the target; "
      "Out's projections R31 and R33 on X and Z (yellow); the world's X, Y, Z in white. "
      "Left-handed: Right = Up x Out.";
  return f;
}

// Figure 5, "The new coordinate axes": at P, after looking up, Out along the line of sight;
// Right parallel to the tangent at P of the circle about the origin that lies in the plane
// perpendicular to World Up; Up perpendicular to both, in the plane of Out and Up_w.
FigureScene newAxes(double aspect, const Given& given) {
  FigureScene f;
  f.fovYDegrees = 30;
  const Camera cam = given ? *given : articleCamera();
  f.camera = cam;
  const glm::dvec3 e = cam.eye, o = out(cam.R), u = up(cam.R), r = right(cam.R);
  const glm::dvec3 upW = cam.worldUp, centre(0, e.y, 0);
  const double radius = glm::length(e - centre);
  // From above, in front and to the right of P: Right, Up, Out and World Up all at an angle to
  // the line of sight, none seen end-on, and the circle from above.
  f.observer =
      observerOf(0.5 * (centre + e) + 0.45 * upW, 1.0 * r + 0.35 * u + 0.25 * o + 0.6 * upW,
                 fitted(0.5 * radius + 1.3, aspect), f.fovYDegrees);
  FigureBuilder b(f.observer, f.fovYDegrees);
  // The circle through P about the origin, in the plane perpendicular to World Up (the XZ
  // plane at P's height), and its tangent at P. An eye on the Y axis has no circle.
  if (radius > 1e-9) {
    b.circle(centre, {1, 0, 0}, {0, 0, 1}, radius, kObserverLineWorld);
    b.mark(centre, kObserverLineWorld);
    b.dashed(centre, e, kObserverLineWorld | kDim);
  }
  b.dashed(e - 1.4 * r, e + 1.4 * r, kObserverLineRight | kDim);
  // The plane of Out and Up_w, through P: Up lies in it.
  const glm::dvec3 side = glm::length(glm::cross(o, upW)) > 1e-9 ? glm::normalize(upW) : u;
  const glm::dvec3 along = glm::normalize(o - glm::dot(o, side) * side);
  const glm::dvec3 c[4] = {e - 0.9 * along, e + 1.2 * along, e + 1.2 * along + 1.2 * side,
                           e - 0.9 * along + 1.2 * side};
  square(b, c, kObserverLinePlane | kDim);
  b.arrow(e, e + upW, kObserverLineText, 0.07);
  rowArrows(b, cam.R, e, 1.0);
  b.mark(e, kObserverLineText, 0.04);
  // The labels last, each where no line is.
  b.labelNear("OUT", e + o, kObserverLineOut, aspect);
  b.labelNear("UP", e + u, kObserverLineUp, aspect);
  b.labelNear("RIGHT", e + r, kObserverLineRight, aspect);
  b.labelNear("UP_W", e + upW, kObserverLineText, aspect);
  b.labelNear("L", e + 1.4 * r, kObserverLineRight | kDim, aspect);
  b.labelNear("P", e, kObserverLineText, aspect);
  if (radius > 1e-9) b.labelNear("O", centre, kObserverLineWorld, aspect);
  b.finish(f);
  f.caption =
      "The new axes at P: Out (green) along the line of sight, Right (red) parallel to L, the "
      "tangent at P of the circle about the origin (grey) in the plane perpendicular to World "
      "Up; Up (cyan) perpendicular to both, in the plane of Out and Up_w (white; the plane dim "
      "blue).";
  return f;
}

}  // namespace lookout::scene::fig
