#include "app/cli/cull_options.h"
#include "app/cli/usage_error.h"

#include "app/cli/report.h"
#include "gpu/cull_params.h"

#include <cmath>
#include <stdexcept>

namespace lookout::app {

CLI::Option* addCullModeOption(CLI::App& cmd, CullMode& mode, const std::string& help) {
  // The transform turns the word into the enum's number, which CLI11 then assigns.
  const CLI::Validator word(
      [](std::string& text) -> std::string {
        try {
          text = std::to_string(int(parseCullMode(text)));
        } catch (const std::invalid_argument&) {
          return "expected behind or frustum, got '" + text + "'";
        }
        return "";
      },
      "", "");
  return cmd.add_option("--mode", mode, help)
      ->transform(word)
      ->type_name("behind|frustum")
      ->default_str(cullModeName(mode));
}

void addCullOptions(CLI::App& cmd, CullArgs& a) {
  cmd.add_option("--tolerance", a.tolerance,
                 "t: keep a point iff (p - eye).Out > t (the article's tolerance; 0 = behind the "
                 "camera, a near distance otherwise)")
      ->capture_default_str();
  addCullModeOption(cmd, a.mode,
                    "behind: the article's test only; frustum: also nearer than --far and inside "
                    "the four side planes of a --fov x --aspect view");
  cmd.add_option("--fov", a.fovDegrees, "Frustum mode: vertical field of view, degrees")
      ->capture_default_str();
  cmd.add_option("--aspect", a.aspect, "Frustum mode: width / height")->capture_default_str();
  cmd.add_option("--far", a.far, "Frustum mode: far distance along Out")->capture_default_str();
}

CullSettings cullSettings(const CullArgs& a) {
  if (!std::isfinite(a.tolerance))
    throw UsageError("--tolerance: expected a finite number, got " + std::to_string(a.tolerance));
  CullSettings s;
  s.mode = a.mode;
  s.tolerance = float(a.tolerance);
  if (s.mode == CullMode::Behind) return s;
  if (!(a.fovDegrees > 0 && a.fovDegrees < 180))
    throw UsageError("--fov: expected degrees in (0, 180), got " + std::to_string(a.fovDegrees));
  if (!(a.aspect > 0 && std::isfinite(a.aspect)))
    throw UsageError("--aspect: expected a positive number, got " + std::to_string(a.aspect));
  if (!(a.far > a.tolerance && std::isfinite(a.far)))
    throw UsageError("--far: expected a finite distance beyond --tolerance, got " +
                     std::to_string(a.far));
  s.far = float(a.far);
  s.fovY = radians(a.fovDegrees);
  s.aspect = a.aspect;
  return s;
}

gpu::CullParams makeParams(const Camera& camera, const CullArgs& a) {
  return gpu::makeCullParams(camera, cullSettings(a));
}

gpu::ObjectCameraParams makeObjectParams(const Camera& camera, const CullArgs& a) {
  return gpu::makeObjectCameraParams(camera, cullSettings(a));
}

}  // namespace lookout::app
