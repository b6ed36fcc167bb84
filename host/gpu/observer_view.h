// The observer: a second camera behind, above and to the side of the main one, and the main
// camera's Out vector, axes, cull plane and view frustum as world-space lines for it to draw.
// The picture the article's "An Optimization" draws by hand (Figure 8: the Out vector and a
// point P; Figure 9: P behind the camera), from the real camera and the real scene.
#pragma once

#include "gpu/view_settings.h"
#include "math/camera.h"
#include "shared.h"

#include <glm/glm.hpp>

#include <vector>

namespace lookout::gpu {

struct ObserverView {
  Camera camera;                 // the observer (lookout's own lookAt)
  ViewSettings view;             // the main view's size, FOV and point size; near/far to fit
  std::vector<glm::vec4> lines;  // LINE_LIST vertices: world xyz, w = a kObserverLine* colour
  double reach = 1;              // the scene's size as seen from the main eye (the scale used)
};

// Places the observer from the main camera and the bounds of the scene: far enough back that
// the whole scene and the main camera are in view. `cull` is the main camera's decision
// (behind or frustum mode, its tolerance t), `mainView` its image: the frustum drawn is the one
// that view projects, cut at the far plane in frustum mode, else at a length scaled to the scene.
ObserverView makeObserverView(const Camera& main, const CullParams& cull,
                              const ViewSettings& mainView, glm::vec3 boundsMin,
                              glm::vec3 boundsMax);

}  // namespace lookout::gpu
