// `lookout render --fit` (and the camera of a file scene given no camera option): the camera
// that looks at the data's centre from a given direction, at the distance where the data's
// bounding sphere fills the field of view. The bounds are robust to a few stray points: per
// axis, the 1st to the 99th percentile of the finite points (from at most 2^20 of them, evenly
// spaced in file order), united with the objects' bounding spheres whole (docs/conventions.md,
// "The fitted camera").
#pragma once

#include "math/camera.h"
#include "scene/point_reader.h"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace lookout::scene {

inline constexpr double kFitPercentile = 0.01;  // the low one; the high one is 1 - this

// The percentile box of the finite points' positions, united with each sphere's box (xyz the
// centre, w the radius). nullopt if there is neither a finite point nor a sphere.
std::optional<Bounds> robustBounds(const std::vector<glm::vec4>& points,
                                   const std::vector<glm::vec4>& spheres);

// A first pass over a file too large to hold (for a streaming path): every chunk's positions
// read once, in the file's coordinates. `all` is the finite points' whole box (what
// chooseOrigin() takes), `robust` the percentile box of robustBounds() from an evenly spaced
// sample of at most 2^20 points (a stride where the header gives the count, else a
// deterministic reservoir). Call on a reader no chunk has been read from.
struct FileBounds {
  Bounds all, robust;
  uint64_t points = 0, finite = 0;
};
FileBounds scanBounds(PointReader& reader, size_t chunkPoints = size_t(1) << 20);

struct Fit {
  Camera camera;        // `direction`'s R and World Up, the eye moved back along Out
  glm::dvec3 target;    // the centre of the bounds
  double radius = 0.0;  // of the bounding sphere, half the box's diagonal
  double distance = 0.0;
};

// The eye at target - distance * Out, distance = radius / sin(half the smaller of the vertical
// and horizontal fov). A box of one point (radius 0) is fitted as a sphere of radius 1.
Fit fitCamera(const Bounds& bounds, const Camera& direction, double fovYRadians, double aspect);
// The same for a sphere known already.
Fit fitSphere(const glm::dvec3& centre, double radius, const Camera& direction, double fovYRadians,
              double aspect);
// A mesh file by its own vertices: the nearest eye along `direction` from which every vertex is
// inside the fov less a 3% margin, the target moved across the view so the vertices' image is
// centred. So a model fills the image side that limits it (the narrower one for a model about
// as wide as tall), whatever its shape. `sphere` (the vertices' bounding sphere) is the radius
// reported and the planes' reach.
Fit fitVertices(const std::vector<glm::vec3>& vertices, const glm::vec4& sphere,
                const Camera& direction, double fovYRadians, double aspect);

}  // namespace lookout::scene
