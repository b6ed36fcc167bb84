// `lookout render` (and `lookout` with no arguments): a scene (an embedded one, a point file or
// an OBJ mesh) culled and drawn on the GPU from the camera, written as a PNG; with --path, a
// numbered sequence of PNGs along a camera path (scene/camera_path.h). Scenes with objects
// (objects, mix, FILE.obj) add an ObjectRenderer whose cull and draw PointRenderer records into
// the same frame: points and meshes in one image with one depth buffer.
//
// A sequence reuses one Context and one PointRenderer: the device, pipelines, buffers and
// command buffers are made once and the points uploaded once; each frame only rewrites the
// camera uniform and re-records the commands. PNG encoding runs on a writer thread
// (io/png_queue.h), so encoding frame k overlaps culling and drawing frame k+1.
#include "app/camera_options.h"
#include "app/commands.h"
#include "app/cull_options.h"
#include "app/gpu_session.h"
#include "app/report.h"
#include "gpu/context.h"
#include "gpu/object_renderer.h"
#include "gpu/observer_view.h"
#include "gpu/point_renderer.h"
#include "io/atomic_file.h"
#include "io/png_queue.h"
#include "io/png_write.h"
#include "scene/camera_path.h"
#include "scene/default_scene.h"
#include "scene/obj_mesh.h"
#include "scene/object_scenes.h"
#include "scene/point_file.h"
#include "scene/procedural.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace lookout::app {

namespace {

struct RenderArgs {
  std::string scene = "default";
  std::string size = "1280x720";
  double fovDegrees = 60.0;
  double nearPlane = 0.05, farPlane = 500.0;
  double tolerance = 0.0;
  CullMode mode = CullMode::Behind;
  float pointSize = 2.0f;
  std::string background;  // "" = ViewSettings' default
  std::string out = "lookout.png";
  std::string path;
  std::string stats;
  std::string observer;  // "" = none, "only" or "side-by-side"
  std::string mesh;      // --mesh FILE.obj: the mesh of every object of an object scene
  std::string drawPath = "auto";
  DeviceArgs device;
  CameraArgs camera;
};

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}
using Stages = std::vector<std::pair<const char*, double>>;

void parseSize(const std::string& text, uint32_t& w, uint32_t& h) {
  unsigned long pw = 0, ph = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%lu%c%lu%c", &pw, &x, &ph, &extra) != 3 ||
      (x != 'x' && x != 'X') || pw == 0 || ph == 0 || pw > 16384 || ph > 16384)
    throw std::invalid_argument("--size: expected WxH with 1..16384 each (e.g. 1280x720), got '" +
                                text + "'");
  w = uint32_t(pw);
  h = uint32_t(ph);
}

// --background takes the colour as it appears in the PNG (sRGB-encoded, 0..1, like a colour
// picker's value / 255); the clear colour of the sRGB attachment is linear, so decode it here.
const char* const kBackgroundProblem = "expected r,g,b, each 0..1 as it appears in the PNG";

CLI::Validator backgroundCheck() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          const glm::dvec3 c = parseVec3("--background", text);
          for (int i = 0; i < 3; ++i)
            if (!(c[i] >= 0.0 && c[i] <= 1.0)) throw CLI::ValidationError("range");
        } catch (const CLI::ValidationError&) {
          return std::string(kBackgroundProblem) + ", got '" + text + "'";
        }
        return "";
      },
      "", "R,G,B");
}

float srgbToLinear(double v) {
  return float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
}

gpu::ViewSettings viewSettings(const RenderArgs& args) {
  gpu::ViewSettings view;
  parseSize(args.size, view.width, view.height);
  if (!(args.fovDegrees > 0.0 && args.fovDegrees < 180.0))
    throw std::invalid_argument("--fov: expected degrees in (0, 180), got " +
                                std::to_string(args.fovDegrees));
  if (!(args.nearPlane > 0.0 && args.farPlane > args.nearPlane))
    throw std::invalid_argument("--near/--far: expected 0 < near < far, got near " +
                                std::to_string(args.nearPlane) + ", far " +
                                std::to_string(args.farPlane));
  if (!(args.pointSize >= 1.0f && args.pointSize <= 64.0f))
    throw std::invalid_argument("--point-size: expected 1..64 pixels, got " +
                                std::to_string(args.pointSize));
  view.fovYRadians = radians(args.fovDegrees);
  view.nearPlane = float(args.nearPlane);
  view.farPlane = float(args.farPlane);
  view.pointSize = args.pointSize;
  if (!args.background.empty()) {
    const glm::dvec3 c = parseVec3("--background", args.background);
    view.background = glm::vec4(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), 1.0f);
  }
  return view;
}

// The points' and the objects' cull of a frame share mode, planes and tolerance; frustum mode's
// tolerance is at least --near.
CullSettings cullSettings(const RenderArgs& args, const gpu::ViewSettings& view) {
  CullSettings s;
  s.mode = args.mode;
  s.tolerance = float(args.tolerance);
  if (s.mode == CullMode::Frustum) {
    s.tolerance = float(std::max(args.tolerance, args.nearPlane));
    s.far = float(args.farPlane);
    s.fovY = view.fovYRadians;
    s.aspect = double(view.width) / view.height;
  }
  return s;
}

gpu::CullParams cullParams(const RenderArgs& args, const Camera& camera,
                           const gpu::ViewSettings& view) {
  return gpu::makeCullParams(camera, cullSettings(args, view));
}

gpu::ObjectFrameParams objectParams(const RenderArgs& args, const Camera& camera,
                                    const gpu::ViewSettings& view) {
  return gpu::makeObjectFrameParams(camera, cullSettings(args, view));
}

// --- the scene -------------------------------------------------------------------------------

struct SceneSource {
  scene::PointScene scene;  // the points (none for objects, FILE.obj); bounds include objects
  bool fromFile = false;
  bool hasObjects = false;
  scene::MeshLibrary meshes;
  scene::ObjectField objects;
  std::optional<scene::ObjMesh> objMesh;  // the mesh loaded from --mesh or --scene FILE.obj
  std::string objPath;
};

SceneSource fromObjectScene(scene::ObjectScene&& o) {
  SceneSource s;
  s.scene = std::move(o.points);
  s.scene.name = o.name;
  s.hasObjects = true;
  s.meshes = std::move(o.meshes);
  s.objects = std::move(o.objects);
  return s;
}

// An embedded scene by name (scene/procedural.h, scene/object_scenes.h), else an OBJ mesh
// (.obj), else a point file (the loaders `lookout cull` uses). A name wins over a file of the
// same name. `mesh` (--mesh) replaces the meshes of an object scene.
SceneSource loadScene(const std::string& name, const std::string& mesh) {
  SceneSource s;
  if (std::optional<scene::PointScene> named = scene::makeNamedScene(name)) {
    if (!mesh.empty())
      throw std::invalid_argument("--mesh: scene '" + name + "' has no objects; use it with " +
                                  scene::objectSceneNames());
    s.scene = std::move(*named);
    return s;
  }
  if (std::optional<scene::ObjectScene> objects = scene::makeNamedObjectScene(name)) {
    if (!mesh.empty()) {
      const scene::ObjMesh m = scene::addObjMesh(objects->meshes, mesh);
      scene::useMesh(*objects, m.meshId);
      s = fromObjectScene(std::move(*objects));
      s.objMesh = m;
      s.objPath = mesh;
      return s;
    }
    return fromObjectScene(std::move(*objects));
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(name, ec))
    throw std::invalid_argument("--scene: '" + name + "' is neither a scene name (" +
                                scene::sceneNames() + ", " + scene::objectSceneNames() +
                                ") nor a point file (.ply .xyz .csv .txt .f32) or mesh (.obj)");
  if (scene::isObjFile(name)) {
    if (!mesh.empty())
      throw std::invalid_argument("--mesh: --scene " + name +
                                  " is a mesh already; --mesh is for object scenes (" +
                                  scene::objectSceneNames() + ")");
    scene::ObjectScene o = scene::makeMeshFileScene(name);
    const uint32_t id = o.objects.meshIds.front();
    const size_t triangles = o.meshes.meshes[id].indexCount / 3;
    s = fromObjectScene(std::move(o));
    s.fromFile = true;
    s.objMesh =
        scene::ObjMesh{id, triangles, glm::vec3(s.objects.spheres[0]), s.objects.spheres[0].w};
    s.objPath = name;
    return s;
  }
  if (!mesh.empty())
    throw std::invalid_argument("--mesh: scene '" + name + "' has no objects; use it with " +
                                scene::objectSceneNames());
  s.fromFile = true;
  s.scene.name = name;
  s.scene.points = scene::loadPoints(name);
  // Bounds of the finite points: a NaN or Inf point is culled, and must not stretch the ramp.
  bool any = false;
  for (const glm::vec4& p : s.scene.points) {
    const glm::vec3 v(p);
    if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))) continue;
    s.scene.boundsMin = any ? glm::min(s.scene.boundsMin, v) : v;
    s.scene.boundsMax = any ? glm::max(s.scene.boundsMax, v) : v;
    any = true;
  }
  return s;
}

// The depth colour ramp spans the scene as seen from the eye. The default scene surrounds the
// camera and most of what is visible lies well inside the farthest corner of its bounds; a
// file is usually an object seen from outside, so its ramp runs from the nearest to the
// farthest corner of its bounds along Out.
void setDepthRamp(gpu::ViewSettings& view, const SceneSource& s, const Camera& camera) {
  const glm::vec3 eye(camera.eye), lo = s.scene.boundsMin, hi = s.scene.boundsMax;
  if (!s.fromFile) {
    view.depthNear = 0.0f;
    view.depthFar = 0.6f * glm::length(glm::max(glm::abs(lo - eye), glm::abs(hi - eye)));
    return;
  }
  const glm::vec3 o(out(camera.R));
  float zMin = INFINITY, zMax = -INFINITY;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    const float z = glm::dot(corner - eye, o);
    zMin = std::min(zMin, z);
    zMax = std::max(zMax, z);
  }
  view.depthNear = std::max(zMin, 0.0f);
  view.depthFar = std::max(zMax, view.depthNear + 1e-3f);  // never a zero-width ramp
}

// --- output ----------------------------------------------------------------------------------

void printCamera(const char* label, const Camera& c) {
  const glm::dvec3 o = lookout::out(c.R), u = lookout::up(c.R), r = lookout::right(c.R);
  std::printf(
      "%s  eye (%.4g, %.4g, %.4g)  Out (%.4f, %.4f, %.4f)  Up (%.4f, %.4f, %.4f)  "
      "Right (%.4f, %.4f, %.4f)\n",
      label, c.eye.x, c.eye.y, c.eye.z, o.x, o.y, o.z, u.x, u.y, u.z, r.x, r.y, r.z);
  if (c.fallbackAxis)
    std::printf("note    World Up was parallel to Out; used (%g, %g, %g) instead\n",
                c.fallbackAxis->x, c.fallbackAxis->y, c.fallbackAxis->z);
}

std::string jsonString(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      q += '\\';
      q += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      q += buf;
    } else {
      q += c;
    }
  }
  return q + "\"";
}

// "time    scene 52.1 ms  vulkan_init 94.0 ms  ...", two spaces between stages.
void printStages(const Stages& stages) {
  std::printf("time  ");
  for (const auto& [name, ms] : stages) std::printf("  %s %.1f ms", name, ms);
  std::printf("\n");
}

void printStagesJson(std::FILE* out, const Stages& stages) {
  std::fprintf(out, "{");
  for (size_t i = 0; i < stages.size(); ++i)
    std::fprintf(out, "%s\"%s\": %.3f", i ? ", " : "", stages[i].first, stages[i].second);
  std::fprintf(out, "}");
}

// The keys one frame shares between the single-frame file and each entry of a sequence's
// "frames" array: eye, out, stats, gpu_ms, compute_invocations.
std::string objectStatsJson(const gpu::ObjectFrame& o, gpu::DrawPath path) {
  char buf[128];
  std::snprintf(buf, sizeof buf, ", \"draw_path\": \"%s\", \"draw_calls\": %u}",
                gpu::drawPathName(path), o.drawCalls);
  return "{" + objectCountsJson(o.stats) + buf;
}

// A frame of any scene: the points' counts and times, and the objects' counts when it has some.
struct Frame {
  gpu::FrameResult points;
  std::optional<gpu::ObjectFrame> objects;
  gpu::DrawPath path = gpu::DrawPath::PerObjectFallback;
};

void printFrameJson(std::FILE* out, const char* indent, const Camera& camera, const Frame& frame) {
  const gpu::FrameResult& f = frame.points;
  const glm::dvec3 o = lookout::out(camera.R);
  std::fprintf(out, "%s\"eye\": [%.17g, %.17g, %.17g],\n", indent, camera.eye.x, camera.eye.y,
               camera.eye.z);
  std::fprintf(out, "%s\"out\": [%.17g, %.17g, %.17g],\n", indent, o.x, o.y, o.z);
  std::fprintf(out, "%s\"stats\": %s,\n", indent, cullStatsJson(f.stats).c_str());
  if (frame.objects)
    std::fprintf(out, "%s\"objects\": %s,\n", indent,
                 objectStatsJson(*frame.objects, frame.path).c_str());
  if (f.gpu.valid)
    std::fprintf(out, "%s\"gpu_ms\": {\"cull\": %.3f, \"draw\": %.3f, \"copy\": %.3f},\n", indent,
                 f.gpu.cullMs, f.gpu.drawMs, f.gpu.copyMs);
  std::fprintf(out, "%s\"compute_invocations\": %llu,\n", indent,
               (unsigned long long)f.computeInvocations);
}

void writeStatsJson(const std::string& path, const Camera& camera, const Frame& f,
                    const Stages& stages) {
  io::writeAtomically(path, [&](std::FILE* out) {
    std::fprintf(out, "{\n");
    printFrameJson(out, "  ", camera, f);
    std::fprintf(out, "  \"stages_ms\": ");
    printStagesJson(out, stages);
    std::fprintf(out, "\n}\n");
  });
}

// --- the observer (--observer) ---------------------------------------------------------------

std::optional<gpu::ObserverView> observerFor(const RenderArgs& args, const Camera& camera,
                                             const gpu::CullParams& cull,
                                             const gpu::ViewSettings& view, const SceneSource& s) {
  if (args.observer.empty()) return std::nullopt;
  return gpu::makeObserverView(camera, cull, view, s.scene.boundsMin, s.scene.boundsMax);
}

// What --out receives: the camera's view; with --observer the observer's; with
// --observer side-by-side both in one image of width 2W (left the camera's, right the observer's),
// composed in `scratch`.
struct OutImage {
  std::span<const uint8_t> pixels;
  uint32_t width, height;
};
OutImage outImage(const RenderArgs& args, const gpu::PointRenderer& renderer,
                  const gpu::ViewSettings& view, std::vector<uint8_t>& scratch) {
  if (args.observer.empty()) return {renderer.pixels(), view.width, view.height};
  if (args.observer == "only") return {renderer.observerPixels(), view.width, view.height};
  const size_t row = size_t(view.width) * 4;
  const std::span<const uint8_t> left = renderer.pixels(), right = renderer.observerPixels();
  scratch.resize(2 * row * view.height);
  for (size_t y = 0; y < view.height; ++y) {
    std::copy_n(left.data() + y * row, row, scratch.data() + 2 * y * row);
    std::copy_n(right.data() + y * row, row, scratch.data() + (2 * y + 1) * row);
  }
  return {scratch, 2 * view.width, view.height};
}

// --- one frame -------------------------------------------------------------------------------

struct Gpu {
  gpu::Context& ctx;
  gpu::PointRenderer& renderer;
  gpu::ObjectRenderer* objects;  // null for a scene of points only
  gpu::DrawPath path;
};

Frame renderFrame(const RenderArgs& args, Gpu g, const Camera& camera, const gpu::CullParams& cull,
                  const gpu::ViewSettings& view, const std::optional<gpu::ObserverView>& observer) {
  Frame f;
  f.path = g.path;
  gpu::FrameLayers layers;
  if (observer) layers.observer = &*observer;
  std::optional<gpu::ObjectLayer> objects;
  if (g.objects) {
    f.objects.emplace();
    objects.emplace(
        gpu::ObjectLayer{*g.objects, objectParams(args, camera, view), g.path, *f.objects});
    layers.objects = &*objects;
  }
  f.points = g.renderer.render(cull, view, layers);
  return f;
}

// "objects 10000 in, 5120 kept, 4880 culled (48.8%, ...): ..., 0 non-finite; draw path
// IndirectCount, 1 indirect call"
void printObjectStats(const gpu::ObjectFrame& o, gpu::DrawPath path) {
  printObjectCounts(stdout, o.stats);
  std::printf("; draw path %s, %u indirect call%s\n", gpu::drawPathName(path), o.drawCalls,
              o.drawCalls == 1 ? "" : "s");
}

void printFrameStats(const SceneSource& source, const Frame& f) {
  if (!source.hasObjects || !source.scene.points.empty()) printCullStats(stdout, f.points.stats);
  if (f.objects) printObjectStats(*f.objects, f.path);
}

void printSceneNote(const SceneSource& s) {
  if (s.objMesh)
    std::printf(
        "mesh    %s: %zu triangles, bounding sphere centre (%.4g, %.4g, %.4g) radius %.4g%s\n",
        s.objPath.c_str(), s.objMesh->triangles, s.objMesh->centre.x, s.objMesh->centre.y,
        s.objMesh->centre.z, s.objMesh->radius,
        s.fromFile ? "" : "; scaled to each object's radius");
}

int renderOne(const RenderArgs& args, const CameraSetup& cam, gpu::ViewSettings view,
              const SceneSource& source, Gpu g, Stages& stages, Clock::time_point start) {
  setDepthRamp(view, source, cam.final);
  const gpu::CullParams cull = cullParams(args, cam.final, view);
  const std::optional<gpu::ObserverView> observer =
      observerFor(args, cam.final, cull, view, source);
  auto t = Clock::now();
  const Frame frame = renderFrame(args, g, cam.final, cull, view, observer);
  stages.emplace_back("gpu_frame", msSince(t));

  t = Clock::now();
  std::vector<uint8_t> scratch;
  const OutImage image = outImage(args, g.renderer, view, scratch);
  io::writePng(args.out, image.pixels, image.width, image.height);
  stages.emplace_back("png", msSince(t));

  printCamera("camera", cam.final);
  if (observer) printCamera("observer", observer->camera);
  std::printf("device  %s%s\n", g.ctx.info().name.c_str(),
              g.ctx.validationEnabled() ? " (validation: core + synchronization)" : "");
  printSceneNote(source);
  printFrameStats(source, frame);
  printStages(stages);
  printGpuTimes(stdout, frame.points, true);
  stages.emplace_back("total", msSince(start));
  if (!args.stats.empty()) writeStatsJson(args.stats, cam.final, frame, stages);
  std::printf("wrote   %s (%ux%u%s) in %.0f ms\n", args.out.c_str(), image.width, image.height,
              observer ? (args.observer == "only" ? ", the observer's view"
                                                  : ", the camera's view | the observer's")
                       : "",
              msSince(start));
  return validationExitCode(g.ctx, 0);
}

// --- a sequence along a path -----------------------------------------------------------------

// "walk.png" -> "walk_0001.png": the number has at least 4 digits, more when the sequence needs
// them, so the names sort in frame order.
std::string frameName(const std::string& out, uint64_t number, int digits) {
  std::string stem = out;
  if (stem.size() >= 4) {
    std::string ext = stem.substr(stem.size() - 4);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](char c) { return char(std::tolower(c)); });
    if (ext == ".png") stem.resize(stem.size() - 4);
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "_%0*llu.png", digits, (unsigned long long)number);
  return stem + buf;
}

int digitsFor(uint64_t frames) {
  int d = 1;
  for (uint64_t n = frames; n >= 10; n /= 10) ++d;
  return std::max(d, 4);
}

// Walks the whole path on the CPU before any GPU work, so a camera the math refuses (a lookat
// with no line of sight, a move that overflows the eye, Tr overflowing) fails at once, naming
// the line, instead of after some frames were written.
void checkPath(const std::string& file, const std::vector<scene::PathStep>& steps, Camera c) {
  for (const scene::PathStep& step : steps) {
    for (uint32_t i = 0; i < step.frames; ++i) {
      try {
        scene::applyStep(c, step);
      } catch (const MathError& e) {
        throw scene::CameraPathError(file + ":" + std::to_string(step.line) + ": " + e.what());
      }
      const glm::dvec4 t = transformOf(c) * glm::dvec4(0, 0, 0, 1);
      if (!(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z)))
        throw scene::CameraPathError(file + ":" + std::to_string(step.line) +
                                     ": the eye goes too far out: Tr overflows");
    }
  }
}

struct FrameRecord {
  std::string file;
  size_t line = 0;
  Camera camera;
  Frame result;
  double renderMs = 0;   // host wall time of PointRenderer::render (cull, draw, readback)
  double pngWaitMs = 0;  // blocked on the writer queue (the writer was behind)
};

// A progress bar when stdout is a terminal (redrawn in place), else one plain line per frame
// (for logs and pipes).
class Progress {
 public:
  explicit Progress(uint64_t total) : total_(total), tty_(::isatty(STDOUT_FILENO) == 1) {}
  void frame(uint64_t done, const FrameRecord& f, double msPerFrame) {
    if (!tty_) {
      std::printf("frame   %llu/%llu  %s  %llu kept", (unsigned long long)done,
                  (unsigned long long)total_, f.file.c_str(),
                  (unsigned long long)f.result.points.stats.kept);
      if (f.result.objects) std::printf(", %u objects kept", f.result.objects->stats.kept);
      std::printf("  %.1f ms\n", f.renderMs + f.pngWaitMs);
      return;
    }
    const int width = 30, filled = int(width * done / std::max<uint64_t>(total_, 1));
    std::printf("\r[%s%s] %llu/%llu  %.1f ms/frame  ", std::string(filled, '#').c_str(),
                std::string(width - filled, '.').c_str(), (unsigned long long)done,
                (unsigned long long)total_, msPerFrame);
    std::fflush(stdout);
  }
  void end() {
    if (tty_) std::printf("\n");
  }

 private:
  uint64_t total_;
  bool tty_;
};

void writePathStatsJson(const std::string& path, const std::string& pathFile,
                        const std::vector<FrameRecord>& frames, const std::vector<double>& pngMs,
                        const Stages& stages) {
  io::writeAtomically(path, [&](std::FILE* out) {
    std::fprintf(out, "{\n  \"path\": %s,\n  \"frame_count\": %zu,\n  \"stages_ms\": ",
                 jsonString(pathFile).c_str(), frames.size());
    printStagesJson(out, stages);
    std::fprintf(out, ",\n  \"frames\": [\n");
    for (size_t i = 0; i < frames.size(); ++i) {
      const FrameRecord& f = frames[i];
      std::fprintf(out, "    {\n      \"frame\": %zu,\n      \"file\": %s,\n      \"line\": %zu,\n",
                   i + 1, jsonString(f.file).c_str(), f.line);
      printFrameJson(out, "      ", f.camera, f.result);
      std::fprintf(out,
                   "      \"stages_ms\": {\"gpu_frame\": %.3f, \"png_wait\": %.3f, \"png\": %.3f}\n"
                   "    }%s\n",
                   f.renderMs, f.pngWaitMs, i < pngMs.size() ? pngMs[i] : 0.0,
                   i + 1 < frames.size() ? "," : "");
    }
    std::fprintf(out, "  ]\n}\n");
  });
}

int renderPath(const RenderArgs& args, const CameraSetup& cam,
               const std::vector<scene::PathStep>& steps, gpu::ViewSettings view,
               const SceneSource& source, Gpu g, Stages& stages, Clock::time_point start) {
  const uint64_t total = scene::frameCount(steps);
  const int digits = digitsFor(total);
  printCamera("start ", cam.final);
  std::printf("device  %s%s\n", g.ctx.info().name.c_str(),
              g.ctx.validationEnabled() ? " (validation: core + synchronization)" : "");
  std::printf("path    %s: %zu commands, %llu frames -> %s .. %s\n", args.path.c_str(),
              steps.size(), (unsigned long long)total, frameName(args.out, 1, digits).c_str(),
              frameName(args.out, total, digits).c_str());

  // Every frame's record is kept only for --stats (a long path would otherwise hold them all);
  // the summary needs the sums and the last one.
  const bool keep = !args.stats.empty();
  std::vector<FrameRecord> frames;
  if (keep) frames.reserve(size_t(total));
  FrameRecord last;
  uint64_t done = 0;
  double renderSum = 0, waitSum = 0;
  io::PngQueue writer(2);  // two frames in flight: one being encoded, one waiting
  Progress progress(total);
  Camera camera = cam.final;
  const auto loopStart = Clock::now();
  bool writerFailed = false;
  std::vector<uint8_t> scratch;  // --observer side-by-side: the composed frame
  for (const scene::PathStep& step : steps) {
    for (uint32_t i = 0; i < step.frames && !writerFailed; ++i) {
      scene::applyStep(camera, step);  // checked by checkPath: cannot throw here
      setDepthRamp(view, source, camera);
      FrameRecord f;
      f.file = frameName(args.out, ++done, digits);
      f.line = step.line;
      f.camera = camera;
      const gpu::CullParams cull = cullParams(args, camera, view);
      const std::optional<gpu::ObserverView> observer =
          observerFor(args, camera, cull, view, source);
      const auto t = Clock::now();
      f.result = renderFrame(args, g, camera, cull, view, observer);
      f.renderMs = msSince(t);
      // pixels() is overwritten by the next render: the queue takes a copy.
      const OutImage image = outImage(args, g.renderer, view, scratch);
      writerFailed = !writer.push(f.file, image.pixels, image.width, image.height, &f.pngWaitMs);
      renderSum += f.renderMs;
      waitSum += f.pngWaitMs;
      progress.frame(done, f, msSince(loopStart) / double(done));
      if (keep) frames.push_back(f);
      last = std::move(f);
    }
  }
  const double loopMs = msSince(loopStart);
  progress.end();
  auto t = Clock::now();
  writer.finish();  // throws the writer's first error: one line, exit 2 (main)
  const double drainMs = msSince(t);
  stages.emplace_back("frames", loopMs);
  stages.emplace_back("png_drain", drainMs);
  stages.emplace_back("total", msSince(start));

  double pngSum = 0;
  const std::vector<double> pngMs = writer.writeMs();
  for (const double ms : pngMs) pngSum += ms;
  const double n = double(std::max<uint64_t>(done, 1));
  printCamera("end   ", camera);
  printSceneNote(source);
  printFrameStats(source, last.result);  // the last frame
  printStages(stages);
  std::printf(
      "frame   %.1f ms each: gpu frame %.1f ms + waiting for the PNG writer %.1f ms; PNG encode "
      "%.1f ms on the writer thread, overlapped\n",
      loopMs / n, renderSum / n, waitSum / n, pngSum / n);
  if (keep) writePathStatsJson(args.stats, args.path, frames, pngMs, stages);
  std::printf("wrote   %llu frames %s .. %s (%ux%u) in %.0f ms\n", (unsigned long long)done,
              frameName(args.out, 1, digits).c_str(), last.file.c_str(),
              args.observer == "side-by-side" ? 2 * view.width : view.width, view.height,
              msSince(start));
  return validationExitCode(g.ctx, 0);
}

// --- the command -----------------------------------------------------------------------------

int render(const RenderArgs& args, const CameraSetup& cam) {
  const auto start = Clock::now();
  const gpu::ViewSettings view = viewSettings(args);
  std::vector<scene::PathStep> steps;
  if (!args.path.empty()) {
    steps = scene::loadCameraPath(args.path);  // a parse error names file:line
    checkPath(args.path, steps, cam.final);
  }
  // Fail on an unwritable output before any GPU work. The frames of a sequence share one
  // directory: checking the first name checks them all.
  io::checkWritable(steps.empty() ? args.out : frameName(args.out, 1, 4));
  if (!args.stats.empty()) io::checkWritable(args.stats);

  Stages stages;
  if (args.drawPath != "auto" && args.drawPath != "count" && args.drawPath != "per-object")
    throw std::invalid_argument("--draw-path: expected auto, count or per-object, got '" +
                                args.drawPath + "'");
  auto t = Clock::now();
  const SceneSource source = loadScene(args.scene, args.mesh);
  stages.emplace_back("scene", msSince(t));

  t = Clock::now();
  gpu::Context ctx(contextOptions(args.device));
  gpu::PointRenderer renderer(ctx);
  std::optional<gpu::ObjectRenderer> objects;
  gpu::DrawPath path = gpu::DrawPath::PerObjectFallback;
  if (source.hasObjects) {
    objects.emplace(ctx, source.meshes);
    path = args.drawPath == "count" ||
                   (args.drawPath == "auto" && objects->supports(gpu::DrawPath::IndirectCount))
               ? gpu::DrawPath::IndirectCount
               : gpu::DrawPath::PerObjectFallback;
    try {
      objects->checkPath(path);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(std::string("--draw-path count: ") + e.what() +
                               " (--draw-path per-object)");
    }
  }
  stages.emplace_back("vulkan_init", msSince(t));

  t = Clock::now();
  renderer.setPoints(source.scene.points);  // once, also for a sequence: the scene is static
  if (objects) objects->setObjects(source.objects.spheres, source.objects.meshIds);
  stages.emplace_back("upload", msSince(t));

  const Gpu g{ctx, renderer, objects ? &*objects : nullptr, path};
  if (steps.empty()) return renderOne(args, cam, view, source, g, stages, start);
  return renderPath(args, cam, steps, view, source, g, stages, start);
}

const char* const kPathFooter =
    "Path (--path FILE): one command per line, '#' starts a comment:\n"
    "  lookat ex,ey,ez tx,ty,tz       a new camera at e looking at t (World Up as given)\n"
    "  yaw D | pitch D | roll D       rotate by D degrees, as --yaw/--pitch/--roll\n"
    "  forward N | strafe N | rise N  move by N units, as --forward/--strafe/--rise\n"
    "  frames N                       the previous command N more times (1..100000)\n"
    "The camera starts as the camera options above make it (with none: the article's\n"
    "camera, pitched 45). Every command except frames applies once and renders one frame;\n"
    "frames N renders N more (after a lookat: the same view held). The starting camera\n"
    "itself is not rendered: begin with 'forward 0' to include it. Frames go to --out with\n"
    "a number: --out walk.png writes walk_0001.png, walk_0002.png, ... (each atomically;\n"
    "existing files are replaced). --stats then holds one entry per frame.";

void addRenderOptions(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("--scene", a.scene,
                  "Scene to draw: default (a lattice of point spheres around the article's "
                  "camera with meshes at its empty corners), lattice (its points alone), grid (a "
                  "ground grid; try --pitch -20), cloud or cloud:N (N points in a "
                  "ball, 1M by default), objects or objects:N (an object field of instanced "
                  "meshes culled by their bounding spheres, 10000 by default), mix (the grid, a "
                  "point cloud and 1500 objects in one image and one depth buffer; try --pitch "
                  "-10), a point file read as `lookout cull --points` reads it (.ply .xyz .csv "
                  ".txt .f32), or an OBJ mesh (.obj) drawn once where the file puts it")
      ->type_name("NAME|FILE")
      ->capture_default_str();
  cmd->add_option("--mesh", a.mesh,
                  "With --scene objects, objects:N or mix: draw every object as this OBJ mesh "
                  "(tinyobjloader; polygons triangulated), scaled so its bounding sphere is the "
                  "object's")
      ->type_name("FILE.obj");
  cmd->add_option("--draw-path", a.drawPath,
                  "How objects are drawn: count (vkCmdDrawIndexedIndirectCount with a GPU-written "
                  "draw count; needs drawIndirectCount), per-object (one command per object, "
                  "instanceCount 0 or 1; every device), or auto (count when the device has it)")
      ->type_name("auto|count|per-object")
      ->capture_default_str();
  cmd->add_option("--size", a.size, "Image size WxH in pixels")->capture_default_str();
  cmd->add_option("--fov", a.fovDegrees, "Vertical field of view, degrees")->capture_default_str();
  cmd->add_option("--near", a.nearPlane, "Near clip distance for drawing")->capture_default_str();
  cmd->add_option("--far", a.farPlane, "Far clip distance for drawing")->capture_default_str();
  cmd->add_option("--tolerance", a.tolerance,
                  "Cull tolerance t: keep a point iff (p - eye).Out > t (the article's 0 = behind "
                  "the camera)")
      ->capture_default_str();
  addCullModeOption(*cmd, a.mode,
                    "Cull mode: behind (the article's test) or frustum (also the far plane and "
                    "the four sides of the view; t is at least --near)");
  cmd->add_option("--point-size", a.pointSize,
                  "Point size in pixels (clamped to the device's range)")
      ->capture_default_str();
  cmd->add_option("--background", a.background,
                  "Background colour r,g,b, each 0..1 as it appears in the PNG (sRGB): 1,1,1 is "
                  "white, 0.5,0.5,0.5 mid grey (default: near-black, 0.05,0.05,0.11)")
      ->type_name("r,g,b")
      ->check(backgroundCheck());
  cmd->add_option("--out", a.out,
                  "Output PNG (written atomically); with --path the frames' names: NAME_0001.png")
      ->capture_default_str();
  cmd->add_option("--path", a.path, "Render a numbered sequence along a camera path (see below)")
      ->type_name("FILE");
  cmd->add_option("--observer", a.observer,
                  "Write what a second camera, behind, above and beside this one, sees: every "
                  "point coloured by this camera's cull (kept orange, behind blue, other reasons "
                  "purple), every object's mesh likewise (kept orange, culled blue), and this "
                  "camera's Out vector (green), Right/Up axes, cull plane (blue) "
                  "and frustum (white) as lines: the article's Figures 8 and 9. Alone: the "
                  "observer's view only; side-by-side: the camera's view left and the observer's "
                  "right, in one image twice as wide")
      ->expected(0, 1)
      ->default_str("only")
      ->check(CLI::IsMember({"only", "side-by-side"}))
      ->type_name("[only|side-by-side]");
  cmd->add_option("--stats", a.stats,
                  "Also write counts and per-stage times as JSON (with --path: per frame)")
      ->type_name("F.json");
  addDeviceOptions(*cmd, a.device);
  addCameraOptions(*cmd, a.camera);
  cmd->footer(cmd->get_footer() + "\n\n" + kPathFooter);
}

}  // namespace

void addRenderCommand(CLI::App& app, int& exitCode) {
  static RenderArgs args;
  auto* cmd = app.add_subcommand(
      "render",
      "Cull and draw the scene on the GPU from the camera and write a PNG (or, with --path, a\n"
      "numbered sequence). The host builds R and Tr as the article does; cull_points.comp\n"
      "keeps points with (p - eye).Out > t and writes a VkDrawIndirectCommand; the draw reads\n"
      "it directly.");
  addRenderOptions(cmd, args);
  cmd->callback([cmd, &exitCode] { exitCode = render(args, buildCamera(*cmd, args.camera)); });
}

int runDefaultRender() {
  // The same path as `lookout render` with every option at its default.
  CLI::App app;
  RenderArgs args;
  addRenderOptions(&app, args);
  app.parse(std::vector<std::string>{});
  try {
    return render(args, buildCamera(app, args.camera));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lookout: %s\n", e.what());
    return 2;
  }
}

}  // namespace lookout::app
