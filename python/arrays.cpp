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

namespace {

// What the Scene holds of the caller's arrays: references, dropped with the GIL taken (the last
// copy of a Scene may go in a call that released it), never after the interpreter has ended.
std::shared_ptr<const void> holdArrays(std::vector<pb::object> arrays) {
  auto* held = new std::vector<pb::object>(std::move(arrays));
  return std::shared_ptr<const void>(held, [](const void* p) {
    auto* v = static_cast<const std::vector<pb::object>*>(p);
    if (!Py_IsInitialized()) return;  // at exit: the arrays went with the interpreter
    pb::gil_scoped_acquire gil;
    delete v;
  });
}

// A 1-D array of `T`, C-contiguous, one per point; None: empty.
template <class T>
std::span<const T> column(const char* name, const pb::object& value, pb::ssize_t n,
                          const char* dtype, std::vector<pb::object>& held) {
  if (value.is_none()) return {};
  if (!pb::isinstance<pb::array>(value))
    bad(std::string(name) + ": expected a numpy array or None");
  const pb::array a = value.cast<pb::array>();
  if (!a.dtype().is(pb::dtype::of<T>()))
    bad(std::string(name) + ": expected " + dtype + ", got " + dtypeText(a));
  if (a.ndim() != 1 || a.shape(0) != n)
    bad(std::string(name) + ": expected an (N,) array, one per point (" + std::to_string(n) +
        "), got shape " + shapeText(a));
  if (!(a.flags() & pb::array::c_style))
    bad(std::string(name) +
        ": expected a C-contiguous array (numpy.ascontiguousarray makes one), got a strided view");
  held.push_back(a);
  return {static_cast<const T*>(a.data()), size_t(n)};
}

ColorBy colorByArg(const std::string& name) {
  if (name == "auto") return ColorBy::Auto;
  if (name == "colors") return ColorBy::Colors;
  if (name == "depth") return ColorBy::Depth;
  if (name == "intensity") return ColorBy::Intensity;
  if (name == "class") return ColorBy::Class;
  bad("color_by: expected auto, colors, depth, intensity or class, got '" + name + "'");
}

}  // namespace

Scene sceneOf(const pb::array& points, const PointArgs& args) {
  const bool f32 = points.dtype().is(pb::dtype::of<float>());
  const bool f64 = points.dtype().is(pb::dtype::of<double>());
  if (!f32 && !f64) bad("points: expected float32 or float64, got " + dtypeText(points));
  checkLayout("points", points, "(N, 3)");
  std::vector<pb::object> held{points};
  PointAttributes a;
  if (!args.colors.is_none()) {
    if (!pb::isinstance<pb::array>(args.colors)) bad("colors: expected a numpy array or None");
    const pb::array c = args.colors.cast<pb::array>();
    if (!c.dtype().is(pb::dtype::of<uint8_t>()))
      bad("colors: expected uint8 (0..255, sRGB as in a PNG), got " + dtypeText(c));
    checkLayout("colors", c, "(N, 3) or (N, 4)");
    if (c.shape(0) != points.shape(0))
      bad("colors: expected one row per point (" + std::to_string(points.shape(0)) + "), got " +
          std::to_string(c.shape(0)));
    a.channels = int(c.shape(1));
    a.colors = {static_cast<const uint8_t*>(c.data()), size_t(c.size())};
    held.push_back(c);
  }
  a.intensity = column<float>("intensity", args.intensity, points.shape(0), "float32", held);
  a.classification =
      column<uint8_t>("classification", args.classification, points.shape(0), "uint8", held);
  a.colorBy = colorByArg(args.colorBy);
  const size_t n = size_t(points.size());
  std::shared_ptr<const void> keep = holdArrays(std::move(held));
  pb::gil_scoped_release release;  // the Scene holds the arrays (keep)
  if (f32)
    return Scene::viewPoints({static_cast<const float*>(points.data()), n}, a, std::move(keep));
  return Scene::viewPoints({static_cast<const double*>(points.data()), n}, a, std::move(keep));
}

Scene sceneArg(const pb::object& points, const PointArgs& args) {
  if (pb::isinstance<Scene>(points)) {
    if (!args.colors.is_none() || !args.intensity.is_none() || !args.classification.is_none() ||
        args.colorBy != "auto")
      bad("colors, intensity, classification, color_by: a Scene has its colours already");
    return points.cast<Scene>();
  }
  if (!pb::isinstance<pb::array>(points))
    bad("points: expected an (N, 3) numpy array or a lookout.Scene, got " +
        pb::str(pb::type::of(points)).cast<std::string>());
  return sceneOf(points.cast<pb::array>(), args);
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
