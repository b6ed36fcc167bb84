#include "arrays.h"

#include <pybind11/stl.h>

#include <cmath>
#include <span>

namespace lookout::py {

namespace {

std::string shapeText(const pb::array& a) {
  std::string s = "(";
  for (pb::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

[[noreturn]] void bad(const std::string& message) {
  throw Error(ErrorKind::Usage, message);
}

void checkLayout(const char* name, const pb::array& a, const char* shape) {
  if (a.ndim() != 2 || (std::string(name) == "points" && a.shape(1) != 3) ||
      (std::string(name) == "colors" && a.shape(1) != 3 && a.shape(1) != 4))
    bad(std::string(name) + ": expected an " + shape + " array, got shape " + shapeText(a));
  if (!(a.flags() & pb::array::c_style))
    bad(std::string(name) +
        ": expected a C-contiguous array (numpy.ascontiguousarray makes one), got a strided "
        "view of shape " +
        shapeText(a));
}

std::string dtypeText(const pb::array& a) {
  return pb::str(a.dtype()).cast<std::string>();
}

}  // namespace

Scene sceneOf(const pb::array& points, const pb::object& colors) {
  const bool f32 = points.dtype().is(pb::dtype::of<float>());
  const bool f64 = points.dtype().is(pb::dtype::of<double>());
  if (!f32 && !f64) bad("points: expected float32 or float64, got " + dtypeText(points));
  checkLayout("points", points, "(N, 3)");
  std::span<const uint8_t> rgb;
  int channels = 3;
  if (!colors.is_none()) {
    if (!pb::isinstance<pb::array>(colors)) bad("colors: expected a numpy array or None");
    const pb::array c = colors.cast<pb::array>();
    if (!c.dtype().is(pb::dtype::of<uint8_t>()))
      bad("colors: expected uint8 (0..255, sRGB as in a PNG), got " + dtypeText(c));
    checkLayout("colors", c, "(N, 3) or (N, 4)");
    if (c.shape(0) != points.shape(0))
      bad("colors: expected one row per point (" + std::to_string(points.shape(0)) + "), got " +
          std::to_string(c.shape(0)));
    channels = int(c.shape(1));
    rgb = {static_cast<const uint8_t*>(c.data()), size_t(c.size())};
  }
  const size_t n = size_t(points.size());
  pb::gil_scoped_release release;  // the arrays are held by the caller
  if (f32) return Scene::fromPoints({static_cast<const float*>(points.data()), n}, rgb, channels);
  return Scene::fromPoints({static_cast<const double*>(points.data()), n}, rgb, channels);
}

Scene sceneArg(const pb::object& points, const pb::object& colors) {
  if (pb::isinstance<Scene>(points)) {
    if (!colors.is_none()) bad("colors: a Scene has its colours already");
    return points.cast<Scene>();
  }
  if (!pb::isinstance<pb::array>(points))
    bad("points: expected an (N, 3) numpy array or a lookout.Scene, got " +
        pb::str(pb::type::of(points)).cast<std::string>());
  return sceneOf(points.cast<pb::array>(), colors);
}

Vec3 vec3Arg(const char* name, const pb::object& value) {
  try {
    const auto v = value.cast<std::array<double, 3>>();
    return {v[0], v[1], v[2]};
  } catch (const pb::cast_error&) {
    bad(std::string(name) + ": expected three numbers (x, y, z), got " +
        pb::repr(value).cast<std::string>());
  }
}

}  // namespace lookout::py
