// numpy arrays in, spans out: the checks that turn a wrong shape, dtype or layout into a
// lookout.Error naming the argument, and the views the C++ API reads without a copy.
#pragma once

#include "lookout/lookout.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

namespace lookout::py {

namespace pb = pybind11;

// What may come with the points: colours (None, or (N, 3) or (N, 4) uint8), intensity (None or
// (N,) float32), classification (None or (N,) uint8) and how they are drawn ("auto", "colors",
// "depth", "intensity", "class").
struct PointArgs {
  pb::object colors = pb::none(), intensity = pb::none(), classification = pb::none();
  std::string colorBy = "auto";
};

// The caller's points (an (N, 3) float32 or float64 C-contiguous array) and their attributes as
// a Scene that reads the arrays where they are (Scene::viewPoints: checked once here, converted
// straight into each renderer's upload) and holds references to them while it lives.
Scene sceneOf(const pb::array& points, const PointArgs& args);
// A Scene, or arrays made into one.
Scene sceneArg(const pb::object& points, const PointArgs& args = {});

Vec3 vec3Arg(const char* name, const pb::object& value);

}  // namespace lookout::py
