// The axes of an index: always right-handed with z up, as Potree's viewers (and LAS, and every
// PotreeConverter index) have them, so an index shows upright there whatever its source. A
// source with other axes (lookout's .f32 is the article's world: left-handed, y up; PLY is
// right-handed, y up) is taken into the index's by the signed permutation of scene/file_axes.h
// (into lookout's world, then out of it as a right-handed z-up file): each index coordinate one
// source coordinate, maybe negated, so exact. A right-handed z-up source keeps its coordinates.
#pragma once

#include "index/octree.h"
#include "scene/file_axes.h"

#include <array>

namespace lookout::index {

// Right-handed, z up.
scene::FileAxes indexAxes();

struct AxisMap {
  std::array<int, 3> from{0, 1, 2};     // index axis i is the source's axis from[i] ...
  std::array<double, 3> sign{1, 1, 1};  // ... times sign[i]
  bool identity = true;
};

AxisMap axisMap(const scene::FileAxes& source);

inline glm::dvec3 toIndex(const AxisMap& m, const glm::dvec3& p) {
  return {m.sign[0] * p[m.from[0]] + 0.0, m.sign[1] * p[m.from[1]] + 0.0,
          m.sign[2] * p[m.from[2]] + 0.0};  // + 0: no -0 where an axis was negated
}

// "index x = x, index y = z, index z = y" (what docs and metadata.json say).
std::string describe(const AxisMap& m);

}  // namespace lookout::index
