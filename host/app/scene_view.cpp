#include "app/scene_view.h"

#include "scene/fit.h"

#include <cmath>
#include <cstdio>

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
  if (p.origin != glm::dvec3(0.0))
    std::printf(
        "origin  (%.17g, %.17g, %.17g): positions are kept relative to it in float; camera "
        "options and printed cameras are in the file's coordinates\n",
        p.origin.x, p.origin.y, p.origin.z);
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

Camera fitted(const scene::SceneSource& source, const CameraSetup& cam, gpu::ViewSettings& view,
              const SceneViewArgs& args) {
  const std::optional<scene::Bounds> b =
      scene::robustBounds(source.scene.points, source.objects.spheres);
  if (!b) {
    std::printf("fit     nothing finite to fit; the camera options' camera is kept\n");
    return cam.final;
  }
  scene::Fit fit =
      scene::fitCamera(*b, cam.final, view.fovYRadians, double(view.width) / double(view.height));
  const glm::dvec3 origin = source.scene.origin;
  fit.camera.eye += origin;
  fit.target += origin;
  widenPlanes(args, fit, view);
  std::printf(
      "fit     eye (%.9g, %.9g, %.9g) target (%.9g, %.9g, %.9g): the bounding sphere (radius "
      "%.4g) of the 1st-99th percentile box fills the fov; far %.4g\n",
      fit.camera.eye.x, fit.camera.eye.y, fit.camera.eye.z, fit.target.x, fit.target.y,
      fit.target.z, fit.radius, double(view.farPlane));
  return fit.camera;
}

}  // namespace

void addSceneViewOptions(CLI::App& cmd, SceneViewArgs& args) {
  args.nearOption = cmd.get_option("--near");
  args.farOption = cmd.get_option("--far");
  cmd.add_option("--color", args.color,
                 "What colour the points are drawn in: file (the file's colours, sRGB as stored: "
                 "the default where the file has them), depth (the depth ramp: the default "
                 "otherwise), height (a ramp along World Up), intensity (grey), class (a colour "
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
  if (source.fromFile && !source.objMesh) printPointFile(source);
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
  if (args.fit || (source.fromFile && cam.articleDefault)) return fitted(source, cam, view, args);
  return cam.final;
}

}  // namespace lookout::app
