// `import lookout`: the C++ API (include/lookout/) for Python and numpy. A render releases the
// GIL; each Renderer serializes its own calls, so one renderer per thread runs in parallel.
#include "arrays.h"

#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace lookout::py {

namespace {

// The Python Renderer: the C++ one and the lock that keeps two threads out of it at once.
struct PyRenderer {
  Renderer renderer;
  std::mutex mutex;
  explicit PyRenderer(const RendererOptions& o) : renderer(o) {}
};

ViewConvention conventionArg(const std::string& name) {
  if (name == "article") return ViewConvention::Article;
  if (name == "opengl") return ViewConvention::OpenGL;
  if (name == "opencv") return ViewConvention::OpenCV;
  throw Error(ErrorKind::Usage,
              "convention: expected article, opengl or opencv, got '" + name + "'");
}

CullMode modeArg(const std::string& name) {
  if (name == "behind") return CullMode::Behind;
  if (name == "frustum") return CullMode::Frustum;
  throw Error(ErrorKind::Usage, "mode: expected behind or frustum, got '" + name + "'");
}

pb::tuple vecTuple(const Vec3& v) {
  return pb::make_tuple(v.x, v.y, v.z);
}

// The camera of a call: `camera`, else a look-at from eye and target, else the article's.
Camera cameraArg(const pb::object& camera, const pb::object& eye, const pb::object& target,
                 const pb::object& worldUp, const pb::object& fov, const pb::object& ortho) {
  Camera c;
  if (!camera.is_none()) {
    c = camera.cast<Camera>();
  } else if (!eye.is_none() || !target.is_none()) {
    if (eye.is_none() || target.is_none())
      throw Error(ErrorKind::Usage, "eye, target: give both (or a camera)");
    c = Camera::lookAt(vec3Arg("eye", eye), vec3Arg("target", target),
                       vec3Arg("world_up", worldUp));
  } else {
    c = Camera::article();
  }
  if (!fov.is_none()) c.fovY = fov.cast<double>();
  if (!ortho.is_none()) c.orthoWidth = ortho.cast<double>();
  return c;
}

template <class T>
pb::array_t<T> vectorArray(std::vector<T> v, std::vector<pb::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(v));
  pb::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return pb::array_t<T>(shape, owned->data(), free);
}

pb::object cullResult(CullResult r, bool stats) {
  const auto k = pb::ssize_t(r.indices.size());
  pb::array_t<uint32_t> indices = vectorArray(std::move(r.indices), {k});
  pb::array_t<float> positions = vectorArray(std::move(r.positions), {k, 3});
  if (!stats) return pb::make_tuple(indices, positions);
  pb::dict s;
  s["points_in"] = r.stats.pointsIn;
  s["kept"] = r.stats.kept;
  s["culled"] = r.stats.culled;
  s["non_finite"] = r.stats.nonFinite;
  s["behind"] = r.stats.behind;
  s["beyond_far"] = r.stats.beyondFar;
  s["outside_sides"] = r.stats.outsideSides;
  return pb::make_tuple(indices, positions, s);
}

CullOptions cullOptions(float tolerance, const std::string& mode, float far, double aspect) {
  CullOptions o;
  o.mode = modeArg(mode);
  o.tolerance = tolerance;
  o.farPlane = far;
  o.aspect = aspect;
  return o;
}

// The body of the three cull bindings (a renderer's, the default renderer's, the CPU's): `cull`
// runs on the scene with the options, without the GIL.
template <class Cull>
pb::object cullWith(const pb::object& points, float tolerance, const std::string& mode, float far,
                    double aspect, bool stats, Cull cull) {
  const Scene scene = sceneArg(points);
  const CullOptions o = cullOptions(tolerance, mode, far, aspect);
  CullResult r;
  {
    pb::gil_scoped_release release;
    r = cull(scene, o);
  }
  return cullResult(std::move(r), stats);
}

pb::object render(PyRenderer& self, const pb::object& points, const pb::object& colors,
                  const pb::object& intensity, const pb::object& classification,
                  const std::string& colorBy, const pb::object& camera, const pb::object& eye,
                  const pb::object& target, const pb::object& worldUp, const pb::object& fov,
                  const pb::object& ortho, float pointSize, float nearPlane, float farPlane,
                  const pb::object& background, bool depth, bool index, const std::string& cullMode,
                  float tolerance) {
  const Scene scene = sceneArg(points, {colors, intensity, classification, colorBy});
  const Camera cam = cameraArg(camera, eye, target, worldUp, fov, ortho);
  RenderOptions o;
  o.pointSize = pointSize;
  o.nearPlane = nearPlane;
  o.farPlane = farPlane;
  if (!background.is_none()) {
    const Vec3 b = vec3Arg("background", background);
    o.background = std::array<double, 3>{b.x, b.y, b.z};
  }
  o.depth = depth;
  o.index = index;
  o.cullMode = modeArg(cullMode);
  o.tolerance = tolerance;
  const auto h = pb::ssize_t(self.renderer.height()), w = pb::ssize_t(self.renderer.width());
  pb::array_t<uint8_t> rgba({h, w, pb::ssize_t(4)});
  pb::array_t<float> z(depth ? std::vector<pb::ssize_t>{h, w} : std::vector<pb::ssize_t>{0});
  pb::array_t<uint32_t> ids(index ? std::vector<pb::ssize_t>{h, w} : std::vector<pb::ssize_t>{0});
  const ImageOut out{{rgba.mutable_data(), size_t(rgba.size())},
                     {z.mutable_data(), size_t(z.size())},
                     {ids.mutable_data(), size_t(ids.size())}};
  {
    pb::gil_scoped_release release;
    const std::lock_guard lock(self.mutex);
    self.renderer.render(scene, cam, o, out);
  }
  if (!depth && !index) return rgba;
  if (depth && index) return pb::make_tuple(rgba, z, ids);
  return depth ? pb::make_tuple(rgba, z) : pb::make_tuple(rgba, ids);
}

// lookout.cull's renderer, made on first use (a 1x1 image: the cull draws nothing).
PyRenderer& defaultRenderer() {
  static std::unique_ptr<PyRenderer> r;
  static std::mutex made;
  const std::lock_guard lock(made);
  if (!r) r = std::make_unique<PyRenderer>(RendererOptions{1, 1});
  return *r;
}

const char* const kRenderDoc = R"(Cull and draw points (or a Scene) into an image.

points: an (N, 3) float32 or float64 array (C-contiguous: read in place, with no numpy copy,
    straight into the GPU's layout), or a lookout.Scene (uploaded once, then reused by later
    frames: the way to draw one cloud from many cameras).
colors: None (a colour ramp over depth) or an (N, 3) / (N, 4) uint8 array, sRGB as in a PNG.
intensity: None or an (N,) float32 array; classification: None or an (N,) uint8 array (ASPRS
    LAS classes); color_by: "auto" (the colours if given, else the depth ramp), "colors",
    "depth", "intensity" (grey from the 1st to the 99th percentile) or "class" (a colour per
    class), as the command line's --color file|depth|intensity|class.
camera: a lookout.Camera; else eye and target (and world_up) make a look-at; else the
    article's camera. fov (radians) and ortho_width override the camera's lens.
point_size, near, far, background (r, g, b in 0..1 as in the image): as the command line's
    --point-size, --near, --far, --background.
depth=True adds an (H, W) float32 image of view z (NaN where nothing was drawn); index=True an
    (H, W) uint32 image of each pixel's point index (0xFFFFFFFF where none).
Returns the (H, W, 4) uint8 RGBA image, or a tuple (image, depth, index) of what was asked.
Raises lookout.Error with the command line's message.)";

const char* const kCullDoc = R"(Which points a camera keeps, on the GPU.

Returns (indices, positions): the kept points' input indices (uint32, in input order) and their
view-space positions (K, 3) float32 (x Right, y Up, z Out); with stats=True also a dict of the
counts (points_in, kept, culled and why). mode "behind" is the article's test (keep iff
(p - eye).Out > tolerance); "frustum" also culls beyond far and outside the camera's view at
this aspect (width / height). lookout.cpu.cull is the CPU reference: the same points in the same
order (the keep decisions are bit-identical; positions agree to a few float ulps, as the GPU may
fuse Tr p's multiply-adds).)";

}  // namespace

}  // namespace lookout::py

PYBIND11_MODULE(lookout, m) {
  using namespace lookout;
  using namespace lookout::py;
  namespace pb = pybind11;
#ifdef __GLIBC__
  // As the command line's main does (host/app/main.cpp, docs/performance.md "glibc's trim and
  // mmap thresholds"): llvmpipe allocates and frees large blocks every frame, and with glibc's
  // defaults each frame faults them in again. A renderer in Python would pay that per frame.
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
  m.doc() =
      "lookout: point clouds and meshes drawn headlessly on a Vulkan device (a CPU one is fine),\n"
      "with the camera of the article \"The Mathematics of the 3D Rotation Matrix\".";

  static pb::exception<Error> error(m, "Error", PyExc_RuntimeError);
  error.doc() = "What lookout refuses or fails at, with the command line's message.";
  pb::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      error(e.what());
    }
  });

  pb::class_<Camera>(m, "Camera",
                     "A camera as the article keeps it: R (rows right, up, out) and the eye, in "
                     "lookout's world (left-handed, y up). Angles are radians.")
      .def(pb::init([](const pb::object& eye, const pb::object& target, const pb::object& worldUp) {
             return Camera::lookAt(vec3Arg("eye", eye), vec3Arg("target", target),
                                   vec3Arg("world_up", worldUp));
           }),
           pb::arg("eye"), pb::arg("target"), pb::arg("world_up") = pb::make_tuple(0, 1, 0),
           "Look from eye at target, World Up up (the article's look-at).")
      .def_static("article", &Camera::article,
                  "The article's example: eye (-1, 0, 1), target (-2, 0, 2), pitched up 45 "
                  "degrees (the command line's default).")
      .def_static(
          "from_view_matrix",
          [](const pb::array_t<double, pb::array::c_style | pb::array::forcecast>& matrix,
             const std::string& convention) {
            if (matrix.ndim() != 2 || matrix.shape(0) != 4 || matrix.shape(1) != 4)
              throw Error(ErrorKind::Usage, "matrix: expected a 4x4 array");
            std::array<double, 16> v{};
            std::copy(matrix.data(), matrix.data() + 16, v.begin());
            return Camera::fromViewMatrix(v, conventionArg(convention));
          },
          pb::arg("matrix"), pb::arg("convention") = "article",
          "A camera from its 4x4 world-to-view matrix; convention article (rows right, up, out), "
          "opengl (looks down -z) or opencv (looks down +z, y down).")
      .def(
          "view_matrix",
          [](const Camera& c, const std::string& convention) {
            const std::array<double, 16> v = c.viewMatrix(conventionArg(convention));
            pb::array_t<double> a({4, 4});
            std::copy(v.begin(), v.end(), a.mutable_data());
            return a;
          },
          pb::arg("convention") = "article", "The 4x4 world-to-view matrix Tr = R T(-eye).")
      .def("yaw", &Camera::yaw, pb::arg("radians"), "Turn about Up (positive: left).",
           pb::return_value_policy::reference_internal)
      .def("pitch", &Camera::pitch, pb::arg("radians"), "Turn about Right (positive: up).",
           pb::return_value_policy::reference_internal)
      .def("roll", &Camera::roll, pb::arg("radians"), "Turn about Out (positive: Up toward Right).",
           pb::return_value_policy::reference_internal)
      .def("forward", &Camera::forward, pb::arg("n"), "Move the eye n along Out.",
           pb::return_value_policy::reference_internal)
      .def("strafe", &Camera::strafe, pb::arg("n"), "Move the eye n along Right.",
           pb::return_value_policy::reference_internal)
      .def("rise", &Camera::rise, pb::arg("n"), "Move the eye n along Up.",
           pb::return_value_policy::reference_internal)
      .def_property_readonly("eye", [](const Camera& c) { return vecTuple(c.eye); })
      .def_property_readonly("right", [](const Camera& c) { return vecTuple(c.right); })
      .def_property_readonly("up", [](const Camera& c) { return vecTuple(c.up); })
      .def_property_readonly("out", [](const Camera& c) { return vecTuple(c.out); })
      .def_property_readonly("world_up", [](const Camera& c) { return vecTuple(c.worldUp); })
      .def_readwrite("fov", &Camera::fovY, "Vertical field of view, radians (default pi/3).")
      .def_readwrite("ortho_width", &Camera::orthoWidth,
                     "> 0: an orthographic view this many units wide (0: perspective).");

  pb::class_<Scene>(m, "Scene",
                    "Points (and a file's meshes) ready to draw: uploaded once by a Renderer, "
                    "then drawn from any camera.")
      .def(pb::init([](const pb::array& points, const pb::object& colors,
                       const pb::object& intensity, const pb::object& classification,
                       const std::string& colorBy) {
             return sceneOf(points, {colors, intensity, classification, colorBy});
           }),
           pb::arg("points"), pb::arg("colors") = pb::none(), pb::kw_only(),
           pb::arg("intensity") = pb::none(), pb::arg("classification") = pb::none(),
           pb::arg("color_by") = "auto",
           "points: (N, 3) float32/float64; colors: None or (N, 3)/(N, 4) uint8; intensity: None "
           "or (N,) float32; classification: None or (N,) uint8 (ASPRS LAS classes); color_by: "
           "'auto' (the colours if given, else the depth ramp), 'colors', 'depth', 'intensity' "
           "(grey, 1st to 99th percentile) or 'class', as the command line's --color. The Scene "
           "reads the arrays where they are (no copy) and keeps them alive; do not change them "
           "while it lives.")
      .def_property_readonly(
          "positions",
          [](const Scene& s) {
            return vectorArray(s.positions(), {pb::ssize_t(s.pointCount()), 3});
          },
          "(N, 3) float32, relative to origin.")
      .def_property_readonly(
          "colors",
          [](const Scene& s) -> pb::object {
            std::vector<uint8_t> c = s.colors();
            if (c.empty()) return pb::none();
            return vectorArray(std::move(c), {pb::ssize_t(s.pointCount()), 4});
          },
          "(N, 4) uint8 RGBA, or None (drawn with the depth ramp).")
      .def_property_readonly("intensity",
                             [](const Scene& s) -> pb::object {
                               std::vector<float> v = s.intensity();
                               if (v.empty()) return pb::none();
                               const auto n = pb::ssize_t(v.size());
                               return vectorArray(std::move(v), {n});
                             })
      .def_property_readonly("classification",
                             [](const Scene& s) -> pb::object {
                               std::vector<uint8_t> v = s.classification();
                               if (v.empty()) return pb::none();
                               const auto n = pb::ssize_t(v.size());
                               return vectorArray(std::move(v), {n});
                             })
      .def_property_readonly("origin", [](const Scene& s) { return vecTuple(s.origin()); })
      .def_property_readonly("format", &Scene::format)
      .def_property_readonly("object_count", &Scene::objectCount)
      .def("__len__", &Scene::pointCount);

  m.def(
      "read",
      [](const std::string& path, const std::string& up, const std::string& handedness) {
        pb::gil_scoped_release release;
        return Scene::read(path, {up, handedness});
      },
      pb::arg("path"), pb::kw_only(), pb::arg("up") = "", pb::arg("handedness") = "",
      "Read a point or mesh file (every format the command line reads) as a Scene: its arrays "
      "are .positions, .colors, .intensity, .classification (in lookout's world, the file's axes "
      "mapped as the command line does: up ('x', 'y', 'z', '-x', '-y', '-z') and handedness "
      "('left', 'right') as its --up and --handedness, else the file's own).");

  pb::class_<PyRenderer>(m, "Renderer",
                         "A Vulkan device and its pipelines, made once and kept for every frame.")
      .def(pb::init([](uint32_t width, uint32_t height, bool validate, const std::string& device) {
             RendererOptions o;
             o.width = width;
             o.height = height;
             o.validate = validate;
             o.device = device;
             pb::gil_scoped_release release;
             return std::make_unique<PyRenderer>(o);
           }),
           pb::arg("width") = 1280, pb::arg("height") = 720, pb::arg("validate") = false,
           pb::arg("device") = "",
           "validate=True (or LOOKOUT_VALIDATION=1): the Khronos validation layer is on, and "
           "any message it reports makes the call raise lookout.Error.")
      .def("render", &render, pb::arg("points"), pb::arg("colors") = pb::none(), pb::kw_only(),
           pb::arg("intensity") = pb::none(), pb::arg("classification") = pb::none(),
           pb::arg("color_by") = "auto", pb::arg("camera") = pb::none(),
           pb::arg("eye") = pb::none(), pb::arg("target") = pb::none(),
           pb::arg("world_up") = pb::make_tuple(0, 1, 0), pb::arg("fov") = pb::none(),
           pb::arg("ortho_width") = pb::none(), pb::arg("point_size") = 2.0f,
           pb::arg("near") = 0.05f, pb::arg("far") = 500.0f, pb::arg("background") = pb::none(),
           pb::arg("depth") = false, pb::arg("index") = false, pb::arg("cull_mode") = "behind",
           pb::arg("tolerance") = 0.0f, kRenderDoc)
      .def(
          "cull",
          [](PyRenderer& self, const pb::object& points, const Camera& camera, float tolerance,
             const std::string& mode, float far, double aspect, bool stats) {
            return cullWith(points, tolerance, mode, far, aspect, stats,
                            [&](const Scene& scene, const CullOptions& o) {
                              const std::lock_guard lock(self.mutex);
                              return self.renderer.cull(scene, camera, o);
                            });
          },
          pb::arg("points"), pb::arg("camera"), pb::kw_only(), pb::arg("tolerance") = 0.0f,
          pb::arg("mode") = "behind", pb::arg("far") = 500.0f, pb::arg("aspect") = 16.0 / 9.0,
          pb::arg("stats") = false, kCullDoc)
      .def_property_readonly("width", [](PyRenderer& r) { return r.renderer.width(); })
      .def_property_readonly("height", [](PyRenderer& r) { return r.renderer.height(); })
      .def_property_readonly("device", [](PyRenderer& r) { return r.renderer.deviceName(); })
      .def_property_readonly(
          "validation_messages", [](PyRenderer& r) { return r.renderer.validationMessages(); },
          "Messages the validation layer reported since the renderer was made.");

  m.def(
      "cull",
      [](const pb::object& points, const Camera& camera, float tolerance, const std::string& mode,
         float far, double aspect, bool stats) {
        return cullWith(points, tolerance, mode, far, aspect, stats,
                        [&](const Scene& scene, const CullOptions& o) {
                          PyRenderer& self = defaultRenderer();
                          const std::lock_guard lock(self.mutex);
                          return self.renderer.cull(scene, camera, o);
                        });
      },
      pb::arg("points"), pb::arg("camera"), pb::kw_only(), pb::arg("tolerance") = 0.0f,
      pb::arg("mode") = "behind", pb::arg("far") = 500.0f, pb::arg("aspect") = 16.0 / 9.0,
      pb::arg("stats") = false, kCullDoc);

  m.def(
      "write_png",
      [](const std::string& path, const pb::array& image) {
        if (!image.dtype().is(pb::dtype::of<uint8_t>()) || image.ndim() != 3 ||
            image.shape(2) != 4 || !(image.flags() & pb::array::c_style))
          throw Error(ErrorKind::Usage,
                      "image: expected an (H, W, 4) uint8 C-contiguous array (as render returns)");
        Image copy;
        copy.height = uint32_t(image.shape(0));
        copy.width = uint32_t(image.shape(1));
        const auto* bytes = static_cast<const uint8_t*>(image.data());
        copy.rgba.assign(bytes, bytes + image.size());
        pb::gil_scoped_release release;
        writePng(path, copy);
      },
      pb::arg("path"), pb::arg("image"),
      "Write an (H, W, 4) uint8 RGBA image as a PNG (the command line's encoder), whole or not at "
      "all.");

  pb::module_ cpu = m.def_submodule("cpu", "The CPU reference of the GPU's cull.");
  cpu.def(
      "cull",
      [](const pb::object& points, const Camera& camera, float tolerance, const std::string& mode,
         float far, double aspect, bool stats) {
        return cullWith(
            points, tolerance, mode, far, aspect, stats,
            [&](const Scene& scene, const CullOptions& o) { return cpu::cull(scene, camera, o); });
      },
      pb::arg("points"), pb::arg("camera"), pb::kw_only(), pb::arg("tolerance") = 0.0f,
      pb::arg("mode") = "behind", pb::arg("far") = 500.0f, pb::arg("aspect") = 16.0 / 9.0,
      pb::arg("stats") = false,
      "The CPU reference of lookout.cull: the same arguments, the same points kept in the same "
      "order, the positions to a few float ulps.");
  pb::module_::import("sys").attr("modules")["lookout.cpu"] = cpu;
}
