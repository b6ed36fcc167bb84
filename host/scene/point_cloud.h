// A point file loaded whole as a scene (`lookout render --scene FILE`, `lookout cull --points`):
// positions relative to an origin chosen from the file's bounds where its coordinates are large,
// the attributes it has, and its bounds. Built on PointReader (point_reader.h).
#pragma once

#include "scene/default_scene.h"
#include "scene/point_reader.h"

#include <string>
#include <vector>

namespace lookout::scene {

// Coordinates from this magnitude on are "large": float32's step there is 1/128 (8 mm) and
// grows with them (half a metre at 4e6).
inline constexpr double kLargeCoordinate = 65536.0;

// 0 if every coordinate of `b` is below kLargeCoordinate in magnitude, else the centre of `b`
// rounded to whole units (so the printed origin reads plainly).
glm::dvec3 chooseOrigin(const Bounds& b);

struct LoadedPoints {
  PointScene scene;  // points, origin, bounds, fileColors, intensity, classification
  PointFileInfo info;
  std::vector<std::string> warnings;  // one line each, for the caller to print
};

// Reads the whole file (Auto: by extension, then by magic). The bounds are those of the finite
// points (a NaN or Inf point is culled and must not stretch them), relative to the origin.
LoadedPoints loadPointScene(const std::string& path,
                            PointFileFormat format = PointFileFormat::Auto);

}  // namespace lookout::scene
