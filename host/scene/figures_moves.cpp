// "Relative Rotation": yaw, pitch and roll about the camera's own axes.
#include "math/move.h"
#include "scene/figure_families.h"
#include "scene/figure_parts.h"
#include "shared.h"

namespace lookout::scene::fig {

using namespace gpu;  // the kObserverLine* colours (shared.h)

namespace {
constexpr unsigned kDim = kObserverLineDim;
}

// "Relative Rotation": yaw about Up, pitch about Right, roll about Out, each by 45 degrees from
// the article's camera before its pitch, drawn with lookout's applyMove. The frame before
// the move is dim, after it bright; yellow arcs follow the two rows that turn.
FigureScene rotations(double aspect, const Given& given) {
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
    b.labelCentred(moves[i].title, at - 0.9 * u, kObserverLineText, -1.2);
    b.labelCentred(moves[i].axis, at - 0.9 * u, kObserverLineText, -2.6);
  }
  // The world's axes, for reference: the turns are about the camera's own axes, not these.
  const glm::dvec3 world = -1.55 * spacing * across - 0.6 * u;
  worldAxes(b, world, 0.6, 0.06, kObserverLineWorld);
  b.labelCentred("WORLD", world - 0.4 * u, kObserverLineWorld, -1.2);
  b.finish(f);
  f.caption =
      "Yaw, pitch and roll by +45 degrees from the article's camera before its pitch: dashed "
      "before, arrows "
      "after (Right red, Up cyan, Out green); yellow arcs follow the two rows that turn, the axis "
      "row stays; the world's axes (grey) for reference.";
  return f;
}

}  // namespace lookout::scene::fig
