#include "app/render/scene_view.h"

#include "app/cli/axes_options.h"
#include "app/cli/usage_error.h"
#include "scene/fit.h"
#include "scene/mesh_color.h"
#include "vk/srgb.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace lookout::app {

namespace {

bool given(const CLI::Option* o) {
  return o != nullptr && o->count() > 0;
}

std::string attributes(const scene::PointScene& s) {
  std::string a;
  const auto add = [&](bool present, const char* name) {
    if (present) a += (a.empty() ? "" : ", ") + std::string(name);
  };
  add(!s.fileColors.empty(), "colours");
  add(!s.intensity.empty(), "intensity");
  add(!s.classification.empty(), "classification");
  return a.empty() ? "positions only" : a;
}

void printPointFile(const scene::SceneSource& s) {
  const scene::PointScene& p = s.scene;
  std::printf("points  %s: %s, %zu points (%s)\n", p.name.c_str(), s.fileFormat.c_str(),
              p.points.size(), attributes(p).c_str());
  const glm::dvec3 origin = scene::fromWorld(s.axes, p.origin);
  if (origin != glm::dvec3(0.0))
    std::printf(
        "origin  (%.17g, %.17g, %.17g): positions are kept relative to it in float; camera "
        "options and printed cameras are in the file's coordinates\n",
        origin.x, origin.y, origin.z);
}

const char* colorNote(scene::ColorKind kind, const scene::PointScene& s) {
  switch (kind) {
    case scene::ColorKind::File:
      return " (the file's colours, as stored)";
    case scene::ColorKind::Depth:
      return s.fileColors.empty() ? " (the GPU's depth ramp; the scene has no colours)"
                                  : " (the GPU's depth ramp)";
    case scene::ColorKind::Height:
      return " (viridis over the height along World Up, 1st to 99th percentile)";
    case scene::ColorKind::Intensity:
      return " (grey over the intensity, 1st to 99th percentile)";
    case scene::ColorKind::Class:
      return " (the ASPRS class colours)";
    default:
      return "";
  }
}

void widenPlanes(const SceneViewArgs& args, const scene::Fit& fit, gpu::ViewSettings& view) {
  const double reach = 1.05 * (fit.distance + fit.radius);
  // The draw keeps far in float: a scene it cannot reach is refused, not drawn empty.
  if (!given(args.farOption) && !(reach < 3.4e38))
    throw std::runtime_error(
        "the scene is too large to frame: its far plane would be past 3.4e38, where float ends; "
        "give --far");
  if (!given(args.farOption) && reach > view.farPlane) view.farPlane = float(reach);
  // Keep far/near under 1e6, where a float depth buffer still separates points.
  if (!given(args.nearOption) && view.farPlane * 1e-6 > view.nearPlane)
    view.nearPlane = float(view.farPlane * 1e-6);
}

void printFit(const scene::Fit& fit, const scene::FileAxes& axes, const gpu::ViewSettings& view,
              const char* what) {
  const glm::dvec3 eye = scene::fromWorld(axes, fit.camera.eye);
  const glm::dvec3 target = scene::fromWorld(axes, fit.target);
  char radius[96];
  std::snprintf(radius, sizeof radius, what, fit.radius);
  std::printf(
      "fit     eye (%.9g, %.9g, %.9g) target (%.9g, %.9g, %.9g): %s fills the fov; far %.4g\n",
      eye.x, eye.y, eye.z, target.x, target.y, target.z, radius, double(view.farPlane));
}

Camera fitted(const scene::SceneSource& source, const CameraSetup& cam, gpu::ViewSettings& view,
              const SceneViewArgs& args) {
  const double aspect = double(view.width) / double(view.height);
  const char* what = kFitWhatBox;
  scene::Fit fit;
  if (source.mesh && source.fromFile) {
    // A mesh file by its own vertices' sphere, not the box of the objects' spheres around it
    // (which is sqrt(3) times as wide).
    std::vector<glm::vec3> vertices;
    for (size_t i = 0; i < source.objects.meshIds.size(); ++i) {
      const uint32_t id = source.objects.meshIds[i];
      if (id < scene::kMeshCount) continue;
      const scene::Mesh& m = source.meshes.meshes[id];
      const glm::vec4 s = source.objects.spheres[i];
      // A file's meshes follow each other in the buffer: this one's vertices end where the
      // next one's begin.
      const size_t end = id + 1 < source.meshes.meshes.size()
                             ? size_t(source.meshes.meshes[id + 1].vertexOffset)
                             : source.meshes.vertices.size();
      for (size_t v = size_t(m.vertexOffset); v < end; ++v)
        vertices.push_back(glm::vec3(s) + s.w * glm::vec3(source.meshes.vertices[v]));
    }
    fit = scene::fitVertices(vertices, source.mesh->sphere, cam.final, view.fovYRadians, aspect);
    what = "the mesh (bounding sphere radius %.4g), by its vertices,";
  } else {
    const std::optional<scene::Bounds> b =
        scene::robustBounds(source.scene.points, source.objects.spheres);
    if (!b) {
      std::printf("fit     nothing finite to fit; the camera options' camera is kept\n");
      return cam.final;
    }
    fit = scene::fitCamera(*b, cam.final, view.fovYRadians, aspect);
  }
  const glm::dvec3 origin = source.scene.origin;
  fit.camera.eye += origin;
  fit.target += origin;
  return fitView(fit, args, source.axes, view, what);
}

// A scene that would come out nearly invisible: a handful of small points, or points coloured
// like the background. One line, a hint, not an error.
void hintIfFaint(const scene::PointScene& s, const gpu::ViewSettings& view) {
  const size_t n = s.points.size();
  if (n == 0) return;
  const double covered = double(n) * view.pointSize * view.pointSize;
  if (covered < 0.001 * double(view.width) * double(view.height)) {
    std::printf(
        "hint    %zu point%s at point size %g cover at most %.2g%% of the image; try "
        "--point-size %d\n",
        n, n == 1 ? "" : "s", double(view.pointSize),
        100.0 * covered / (double(view.width) * double(view.height)),
        std::max(4, int(view.pointSize) * 4));
    return;
  }
  if (s.colors.empty()) return;
  const uint32_t bg = gpu::packSrgb(view.background);
  size_t near = 0;
  for (const uint32_t c : s.colors) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d += std::abs(int(c >> (8 * k) & 255) - int(bg >> (8 * k) & 255));
    near += d < 30;
  }
  if (near * 10 > n * 9)
    std::printf(
        "hint    %.0f%% of the points are coloured close to the background; try "
        "--color height, --background 1,1,1 or a larger --point-size\n",
        100.0 * double(near) / double(n));
}

}  // namespace

void addSceneViewOptions(CLI::App& cmd, SceneViewArgs& args) {
  args.nearOption = cmd.get_option("--near");
  args.farOption = cmd.get_option("--far");
  cmd.add_option("--color", args.color,
                 "What colour the points are drawn in: file (the file's colours, sRGB as stored: "
                 "the default where the file has them), depth (the depth ramp: the default "
                 "otherwise), height (a ramp along World Up: the file's up by default), intensity "
                 "(grey), class (a colour "
                 "per LAS class), or solid:r,g,b (each 0..1, like --background)")
      ->transform(CLI::Validator(
          [](std::string& text) -> std::string {
            try {
              scene::parseColorMode(text);
            } catch (const std::invalid_argument& e) {
              return std::string(e.what()).substr(std::string("--color: ").size());
            }
            return "";
          },
          "", ""))
      ->type_name("MODE")
      ->default_str("file or depth");
  cmd.add_flag("--fit", args.fit,
               "Place the camera to look at the data's centre from the camera options' direction "
               "(the article's by default), where the bounding sphere of the 1st-99th percentile "
               "box fills the fov; prints the eye and target. The default for a point or mesh "
               "file given no camera option");
}

Camera prepareSceneView(scene::SceneSource& source, const SceneViewArgs& args,
                        const CameraSetup& cam, gpu::ViewSettings& view) {
  for (const std::string& w : source.warnings)
    std::fprintf(stderr, "lookout: warning: %s\n", w.c_str());
  if (source.fromFile && !source.mesh) printPointFile(source);
  if (source.fromFile) printAxes(source.axes, !source.axesFixed);
  // The colour line for a file's points, or when asked: an embedded scene's is the depth ramp.
  if (!source.scene.points.empty() && (source.fromFile || !args.color.empty())) {
    const scene::ColorMode mode =
        args.color.empty() ? scene::ColorMode{} : scene::parseColorMode(args.color);
    const scene::ColorKind kind = scene::applyColorMode(source.scene, mode, cam.worldUp);
    scene::ColorMode shown = mode;
    shown.kind = kind;
    std::printf("color   %s%s\n", scene::colorModeName(shown).c_str(),
                colorNote(kind, source.scene));
  }
  if (source.fromFile && !source.mesh) hintIfFaint(source.scene, view);
  if (source.mesh && source.fromFile) {
    const scene::ColorMode mode =
        args.color.empty() ? scene::ColorMode{} : scene::parseColorMode(args.color);
    const scene::ColorKind kind = asUsage("", [&] {
      return scene::applyMeshColorMode(source.meshes, source.objects, scene::kMeshCount,
                                       source.mesh->fileColors, mode, cam.worldUp,
                                       source.mesh->path);
    });
    scene::ColorMode shown = mode;
    shown.kind = kind;
    std::printf("color   %s\n", kind == scene::ColorKind::Depth
                                    ? "palette (the file has no colours), lit and faded with depth"
                                : kind == scene::ColorKind::File
                                    ? "file (the file's vertex or material colours)"
                                    : scene::colorModeName(shown).c_str());
  }
  if (fitsCamera(args, cam, source.fromFile)) return fitted(source, cam, view, args);
  return cam.final;
}

bool fitsCamera(const SceneViewArgs& args, const CameraSetup& cam, bool fromFile) {
  return args.fit || cam.fitView || (fromFile && cam.articleDefault);
}

Camera fitView(const scene::Fit& fit, const SceneViewArgs& args, const scene::FileAxes& axes,
               gpu::ViewSettings& view, const char* what) {
  widenPlanes(args, fit, view);
  printFit(fit, axes, view, what);
  return fit.camera;
}

}  // namespace lookout::app
