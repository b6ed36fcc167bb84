#include "support/point_chunks.h"

namespace lookout::test {

scene::PointChunk readEveryChunk(scene::PointReader& reader, size_t maxPoints) {
  scene::PointChunk all, c;
  while (reader.next(c, maxPoints)) {
    all.points.insert(all.points.end(), c.points.begin(), c.points.end());
    all.colors.insert(all.colors.end(), c.colors.begin(), c.colors.end());
    all.intensity.insert(all.intensity.end(), c.intensity.begin(), c.intensity.end());
    all.classification.insert(all.classification.end(), c.classification.begin(),
                              c.classification.end());
  }
  return all;
}

}  // namespace lookout::test
