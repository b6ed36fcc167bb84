// The figures by family, one file each (scene/figures.cpp picks one by name). Each takes the
// image's aspect (width / height) and, when given, a camera that replaces the article's.
#pragma once

#include "scene/figures.h"

#include <optional>

namespace lookout::scene::fig {

using Given = std::optional<Camera>;

// figures_rows.cpp: R's rows at the eye (Figures 1 and 2; Figure 5).
FigureScene axes(double aspect, const Given& camera);
FigureScene newAxes(double aspect, const Given& camera);
// figures_world_up.cpp: building R with World Up (Figures 3, 4, 6 and 7).
FigureScene lookUp(double aspect, const Given& camera);
FigureScene views(double aspect, const Given& camera);
FigureScene upVector(double aspect, const Given& camera);
// figures_example.cpp: the worked example (Figures 10 and 11).
FigureScene example(double aspect, const Given& camera);
FigureScene verified(double aspect, const Given& camera);
// figures_cull.cpp: "An Optimization" (Figures 8 and 9) and the objects' test.
FigureScene distance(double aspect, const Given& camera);
FigureScene sphere(double aspect, const Given& camera);
// figures_moves.cpp: relative rotation.
FigureScene rotations(double aspect, const Given& camera);
// figures_diagram.cpp: a frame's buffers (not geometry: no camera).
FigureScene buffers(double aspect);

}  // namespace lookout::scene::fig
