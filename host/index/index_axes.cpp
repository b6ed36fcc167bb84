#include "index/index_axes.h"

#include <cmath>

namespace lookout::index {

scene::FileAxes indexAxes() {
  return scene::FileAxes{2, 1, true, "the index's"};
}

AxisMap axisMap(const scene::FileAxes& source) {
  AxisMap m;
  const scene::FileAxes target = indexAxes();
  for (int j = 0; j < 3; ++j) {
    glm::dvec3 e(0.0);
    e[j] = 1.0;
    const glm::dvec3 v = scene::fromWorld(target, scene::toWorld(source, e));
    for (int i = 0; i < 3; ++i) {
      if (v[i] == 0.0) continue;
      m.from[size_t(i)] = j;
      m.sign[size_t(i)] = v[i] > 0 ? 1.0 : -1.0;
    }
  }
  for (int i = 0; i < 3; ++i)
    m.identity = m.identity && m.from[size_t(i)] == i && m.sign[size_t(i)] > 0;
  return m;
}

std::string describe(const AxisMap& m) {
  std::string s;
  for (int i = 0; i < 3; ++i) {
    if (i) s += ", ";
    s += std::string("index ") + char('x' + i) + " = " + (m.sign[size_t(i)] < 0 ? "-" : "") +
         char('x' + m.from[size_t(i)]);
  }
  return s;
}

}  // namespace lookout::index
