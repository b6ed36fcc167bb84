// Not geometry: a frame's buffers as boxes and arrows (walkthrough section 7).
#include "math/move.h"
#include "scene/figure_families.h"
#include "scene/figure_parts.h"
#include "shared.h"

#include <algorithm>
#include <cmath>

namespace lookout::scene::fig {

using namespace gpu;  // the kObserverLine* colours (shared.h)

namespace {
constexpr unsigned kDim = kObserverLineDim;
}

// Section 7 of the walkthrough: a frame's buffers, from the points to the PNG, as boxes and
// arrows in a plane facing the observer. Not an article figure and not geometry: makeFigure
// refuses a camera for it.
FigureScene buffers(double aspect) {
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
    b.labelCentred(x.text, c, x.kind, -0.5);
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
  b.labelCentred("--RASTER PIPELINE", glm::dvec3(-3.0, -1.6 - 1.1 * lh, 0), kObserverLineRight,
                 -1.3);
  b.labelCentred("THE DEFAULT ON LAVAPIPE", glm::dvec3(3.4, -1.6 - 1.1 * lh, 0), kObserverLineUp,
                 -1.3);
  b.finish(f);
  f.caption =
      "A frame's buffers: the cull reads the points and writes each segment's survivors (holes "
      "after them) and its DrawCmd; the indirect draw or the compute raster reads the DrawCmds "
      "and the survivors into one colour and depth image, copied out as the PNG.";
  return f;
}

}  // namespace lookout::scene::fig
