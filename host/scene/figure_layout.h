// Where a figure's labels fall on the observer's image, so no label is placed over a line and a
// test can say which ones are: a label's box and the figure's segments projected on the
// observer's image plane (view space x/z, y/z; the image's edges at +-tan(fov/2) vertically).
#pragma once

#include "math/camera.h"
#include "scene/figures.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace lookout::scene {

struct ImageRect {
  glm::dvec2 lo, hi;
};

// Margins around a label's box, in label heights: the lines are two pixels wide, and a label
// placed against a line reads as crossing it.
inline constexpr double kPlacementMargin = 0.25;  // FigureBuilder::labelClear keeps this free
inline constexpr double kCheckMargin = 0.1;       // labelCrossings reports a line inside this

ImageRect onImagePlane(const Camera& observer, const FigureLabel& box, double margin);
// Whether `rect` lies inside the image of an observer with that field of view and aspect.
bool insideView(const ImageRect& rect, double tanHalfFovY, double aspect);
// Whether the segment a-b (world xyz; w, the colour, unused) crosses `rect`; the part of it
// behind the observer is not seen.
bool segmentCrossesRect(const Camera& observer, const glm::vec4& a, const glm::vec4& b,
                        const ImageRect& rect);

// One line per label of `f` that a segment not its own crosses (another label's strokes
// included), naming the label and what crosses it; empty when every label is clear.
std::vector<std::string> labelCrossings(const FigureScene& f);
// One line per label of `f` not wholly inside an image of `aspect`.
std::vector<std::string> labelsOutside(const FigureScene& f, double aspect);

}  // namespace lookout::scene
