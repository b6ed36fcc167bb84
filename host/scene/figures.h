// The article's figures (and two of lookout's own, rotations and sphere), as scenes: lines
// (vectors, planes, circles, labels) and points in world space, built on the CPU from the
// article's example camera (eye (-1,0,1), target (-2,0,2), before or after its pitch 45) with
// lookout's own math (lookAt, yaw/pitch/roll, the plane and sphere tests), and a world-fixed
// observer to see them. `lookout figure NAME` draws one with the
// observer's pass (gpu/observer_pass.h); docs/walkthrough.md shows them beside the text.
#pragma once

#include "math/camera.h"

#include <glm/glm.hpp>

#include <optional>

#include <string>
#include <vector>

namespace lookout::scene {

// A label's box: the rectangle facing the observer at `corner`, spanned by `across` (the text's
// width) and `upward` (a capital's height); its strokes are lines[first, first + count).
struct FigureLabel {
  std::string text;
  glm::dvec3 corner, across, upward;
  size_t first = 0, count = 0;
};

struct FigureScene {
  std::string name;
  std::string caption;              // one line: what is drawn, and the colours
  Camera observer;                  // world-fixed, looks at the figure
  double fovYDegrees = 30;          // the observer's
  Camera camera;                    // the article's camera: its cull colours the points
  std::vector<glm::vec4> points;    // world xyz, w = 1
  std::vector<glm::vec4> lines;     // LINE_LIST vertices: world xyz, w = a kObserverLine* colour
  std::vector<FigureLabel> labels;  // every label's box, in the order drawn
};

// The names `makeFigure` knows, in the article's order.
const std::vector<std::string>& figureNames();

// Throws std::invalid_argument naming the figures for an unknown name. `aspect` (width /
// height of the image) sizes the labels and places the observer so the figure fills the view.
// `camera`, when given, replaces the article's (before or after its pitch, as the figure uses
// it), so a learner can turn a figure around with the camera options.
FigureScene makeFigure(const std::string& name, double aspect,
                       const std::optional<Camera>& camera = std::nullopt);

}  // namespace lookout::scene
