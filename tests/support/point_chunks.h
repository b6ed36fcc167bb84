// A point file read to its end in small chunks, the chunks joined: what the reader tests compare,
// with every chunk seam crossed.
#pragma once

#include "scene/point_reader.h"

#include <cstddef>

namespace lookout::test {

// Every chunk `reader` gives, at most `maxPoints` at a time, appended into one (the points and the
// colours, intensities and classes; not the file positions).
scene::PointChunk readEveryChunk(scene::PointReader& reader, size_t maxPoints);

}  // namespace lookout::test
