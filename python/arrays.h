// numpy arrays in, spans out: the checks that turn a wrong shape, dtype or layout into a
// lookout.Error naming the argument, and the views the C++ API reads without a copy.
#pragma once

#include "lookout/lookout.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

namespace lookout::py {

namespace pb = pybind11;

// The caller's points (an (N, 3) float32 or float64 C-contiguous array) and colours (None, or
// (N, 3) or (N, 4) uint8) as a Scene: the arrays' memory is read once, where the points are
// converted to the GPU's layout. Call without the GIL only while `points` and `colors` are held.
Scene sceneOf(const pb::array& points, const pb::object& colors);
// A Scene, or arrays made into one.
Scene sceneArg(const pb::object& points, const pb::object& colors);

Vec3 vec3Arg(const char* name, const pb::object& value);

}  // namespace lookout::py
